#include "learning.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace psfc::pso::detail {

Exemplars::Exemplars(std::size_t size, std::size_t dimension, double probability_min, double probability_max,
                     std::size_t refresh_gap)
    : size_(size),
      dimension_(dimension),
      refresh_gap_(refresh_gap),
      exemplar_(size * dimension),
      offset_(size * dimension),
      stall_(size, 0),
      probability_(size) {
  for (std::size_t i = 0; i < size; ++i)
    std::fill_n(exemplar_.begin() + static_cast<std::ptrdiff_t>(i * dimension), dimension, static_cast<std::uint32_t>(i));
  update_offsets();
  // Low for the first particles (mostly their own best), high for the last (mostly others'),
  // so the swarm holds both kinds of learners.
  for (std::size_t i = 0; i < size; ++i) {
    const double t = size > 1 ? static_cast<double>(i) / static_cast<double>(size - 1) : 0.0;
    probability_[i] = probability_min + (probability_max - probability_min) * std::expm1(10.0 * t) / std::expm1(10.0);
  }
}

void Exemplars::update_offsets() noexcept {
  for (std::size_t k = 0; k < exemplar_.size(); ++k) offset_[k] = exemplar_[k] * dimension_ + k % dimension_;
}

void Exemplars::write_state(nlohmann::json& state) const {
  nlohmann::json exemplars = nlohmann::json::array();
  for (std::size_t i = 0; i < size_; ++i)
    exemplars.push_back(std::vector<std::uint32_t>(exemplar_.begin() + static_cast<std::ptrdiff_t>(i * dimension_),
                                                   exemplar_.begin() + static_cast<std::ptrdiff_t>((i + 1) * dimension_)));
  state["exemplars"] = std::move(exemplars);
  state["learning_stall"] = stall_;
}

void Exemplars::read_state(const StateReader& in, const nlohmann::json& state) {
  const nlohmann::json& exemplars = in.array(in.member(state, "", "exemplars"), "/exemplars", size_);
  for (std::size_t i = 0; i < size_; ++i) {
    const std::string path = "/exemplars/" + std::to_string(i);
    const nlohmann::json& row = in.array(exemplars[i], path, dimension_);
    for (std::size_t d = 0; d < dimension_; ++d)
      exemplar_[i * dimension_ + d] = static_cast<std::uint32_t>(in.particle(row[d], path + "/" + std::to_string(d), size_));
  }
  update_offsets();
  const nlohmann::json& stall = in.array(in.member(state, "", "learning_stall"), "/learning_stall", size_);
  for (std::size_t i = 0; i < size_; ++i) stall_[i] = in.count(stall[i], "/learning_stall/" + std::to_string(i));
}

}  // namespace psfc::pso::detail
