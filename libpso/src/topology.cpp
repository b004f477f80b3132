#include "topology.hpp"

#include <algorithm>
#include <string>

namespace psfc::pso::detail {

InformantLinks::InformantLinks(Topology topology, std::size_t informants, std::size_t size, Random& random)
    : topology_(topology), informants_(informants), size_(size), local_best_(size, 0) {
  switch (topology) {
    case Topology::global_best: capacity_ = 0; break;
    case Topology::ring: capacity_ = 3; break;
    case Topology::von_neumann: capacity_ = 5; break;
    case Topology::adaptive_random: capacity_ = informants + 1; break;
  }
  links_.assign(size * capacity_, 0);
  count_.assign(size, 0);
  const std::size_t n = size;
  switch (topology) {
    case Topology::global_best:
      break;
    case Topology::ring:
      for (std::size_t i = 0; i < n; ++i) {
        add(i, i);
        add(i, (i + n - 1) % n);
        add(i, (i + 1) % n);
      }
      break;
    case Topology::von_neumann: {
      std::size_t rows = 1;  // the largest divisor of n up to √n
      for (std::size_t r = 1; r * r <= n; ++r)
        if (n % r == 0) rows = r;
      const std::size_t cols = n / rows;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t r = i / cols, c = i % cols;
        add(i, i);
        add(i, ((r + rows - 1) % rows) * cols + c);
        add(i, ((r + 1) % rows) * cols + c);
        add(i, r * cols + (c + cols - 1) % cols);
        add(i, r * cols + (c + 1) % cols);
      }
      break;
    }
    case Topology::adaptive_random:
      draw_adaptive(random);
      break;
  }
}

void InformantLinks::add(std::size_t from, std::size_t to) noexcept {
  std::size_t* list = links_.data() + from * capacity_;
  std::size_t& count = count_[from];
  for (std::size_t k = 0; k < count; ++k)
    if (list[k] == to) return;  // duplicates carry no information
  if (count < capacity_) list[count++] = to;
}

void InformantLinks::draw_adaptive(Random& random) {
  // SPSO-2011: each particle informs itself and `informants` particles drawn with replacement.
  std::fill(count_.begin(), count_.end(), std::size_t{0});
  for (std::size_t j = 0; j < size_; ++j) {
    add(j, j);
    for (std::size_t k = 0; k < informants_; ++k) add(j, random.below(size_));
  }
}

void InformantLinks::after_iteration(bool best_improved, Random& random) {
  if (topology_ == Topology::adaptive_random && !best_improved) draw_adaptive(random);
}

void InformantLinks::compute_local_bests(const Eigen::VectorXd& personal_best_fitness) {
  const std::size_t n = size_;
  if (topology_ == Topology::global_best) {
    std::size_t g = 0;
    for (std::size_t j = 1; j < n; ++j)
      if (personal_best_fitness(j) < personal_best_fitness(g)) g = j;
    std::fill(local_best_.begin(), local_best_.end(), g);
    return;
  }
  // Scanning the informers in increasing index with a strict < keeps the lowest index on ties.
  for (std::size_t i = 0; i < n; ++i) local_best_[i] = i;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t* list = links_.data() + j * capacity_;
    for (std::size_t k = 0; k < count_[j]; ++k) {
      const std::size_t i = list[k];
      if (personal_best_fitness(j) < personal_best_fitness(local_best_[i])) local_best_[i] = j;
    }
  }
}

void InformantLinks::write_state(nlohmann::json& state) const {
  nlohmann::json links = nlohmann::json::array();
  for (std::size_t j = 0; j < size_; ++j) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < count_[j]; ++k) list.push_back(links_[j * capacity_ + k]);
    links.push_back(std::move(list));
  }
  state["links"] = std::move(links);
}

void InformantLinks::read_state(const StateReader& in, const nlohmann::json& state) {
  const nlohmann::json& links = in.array(in.member(state, "", "links"), "/links", size_);
  std::fill(count_.begin(), count_.end(), std::size_t{0});
  for (std::size_t j = 0; j < size_; ++j) {
    const std::string path = "/links/" + std::to_string(j);
    if (!links[j].is_array() || links[j].size() > capacity_)
      in.fail(path, "expected an array of at most " + std::to_string(capacity_) + " particle indices (the topology's)");
    for (std::size_t k = 0; k < links[j].size(); ++k)
      links_[j * capacity_ + count_[j]++] = in.particle(links[j][k], path + "/" + std::to_string(k), size_);
  }
}

}  // namespace psfc::pso::detail
