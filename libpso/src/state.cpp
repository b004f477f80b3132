// Saving and restoring the whole swarm (issue 2: "a run resumed from it continues
// bit-identically"). Doubles round-trip exactly through nlohmann::json's shortest repr;
// non-finite values are written as strings because JSON has no inf or NaN.

#include <cmath>
#include <limits>
#include <string>

#include "psfc/pso/swarm.hpp"

namespace psfc::pso {
namespace {

using nlohmann::json;

constexpr std::string_view kFormat = "psfc-pso-state";
constexpr int kVersion = 2;  // 2: coefficient_random, exemplars, learning_stall

json number(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

template <class Matrix>
json matrix(const Matrix& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index d = 0; d < m.cols(); ++d) row.push_back(number(m(i, d)));
    rows.push_back(std::move(row));
  }
  return rows;
}

json vector(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(number(v(i)));
  return out;
}

// --- reading, each function names the JSON pointer of what it reads ---

const json& member(const json& object, const std::string& path, const char* key) {
  if (!object.is_object()) throw StateError(path, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) throw StateError(path + "/" + key, "missing (expected a value here)");
  return *it;
}

double read_number(const json& j, const std::string& path) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  throw StateError(path, "expected a number (or \"inf\", \"-inf\", \"nan\")");
}

std::uint64_t read_count(const json& j, const std::string& path) {
  if (j.is_number_unsigned()) return j.get<std::uint64_t>();
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0) return j.get<std::uint64_t>();
  throw StateError(path, "expected a non-negative integer");
}

const json& read_array(const json& j, const std::string& path, std::size_t size) {
  if (!j.is_array()) throw StateError(path, "expected an array of " + std::to_string(size) + " values");
  if (j.size() != size)
    throw StateError(path, "expected an array of " + std::to_string(size) + " values, found " +
                               std::to_string(j.size()));
  return j;
}

void read_vector(const json& j, const std::string& path, Eigen::VectorXd& out) {
  read_array(j, path, static_cast<std::size_t>(out.size()));
  for (Eigen::Index i = 0; i < out.size(); ++i)
    out(i) = read_number(j[static_cast<std::size_t>(i)], path + "/" + std::to_string(i));
}

template <class Matrix>
void read_matrix(const json& j, const std::string& path, Matrix& out) {
  read_array(j, path, static_cast<std::size_t>(out.rows()));
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    const std::string row_path = path + "/" + std::to_string(i);
    const json& row = read_array(j[static_cast<std::size_t>(i)], row_path, static_cast<std::size_t>(out.cols()));
    for (Eigen::Index d = 0; d < out.cols(); ++d)
      out(i, d) = read_number(row[static_cast<std::size_t>(d)], row_path + "/" + std::to_string(d));
  }
}

void expect_string(const json& j, const std::string& path, std::string_view expected) {
  if (!j.is_string() || j.get_ref<const std::string&>() != expected)
    throw StateError(path, "expected \"" + std::string(expected) + "\"");
}

StopReason read_stop_reason(const json& j, const std::string& path) {
  for (auto r : {StopReason::running, StopReason::max_iterations, StopReason::max_evaluations,
                 StopReason::target_fitness, StopReason::stall, StopReason::wall_time,
                 StopReason::callback, StopReason::space_exhausted})
    if (j.is_string() && j.get_ref<const std::string&>() == to_string(r)) return r;
  throw StateError(path, "expected a stop reason (\"running\", \"max_iterations\", ...)");
}

}  // namespace

nlohmann::json Swarm::state_json() const {
  json s;
  s["format"] = kFormat;
  s["version"] = kVersion;
  s["dimension"] = dimension_;
  s["swarm_size"] = size_;
  s["velocity"] = to_string(options_.velocity);
  s["topology"] = to_string(options_.topology);
  s["iteration"] = iteration_;
  s["evaluations"] = evaluations_;
  s["cache_hits"] = cache_hits_;
  s["stall_iterations"] = stall_;
  s["inertia_horizon"] = inertia_horizon_;
  s["stop_reason"] = to_string(stop_reason_);
  s["elapsed_s"] = number(elapsed_s());
  const auto& words = random_.state().words;
  s["random"] = {{"words", json(words)},
                 {"has_spare_normal", random_.state().has_spare_normal},
                 {"spare_normal", number(random_.state().spare_normal)}};
  s["coefficient_random"] = {{"words", json(coefficient_words_)}};
  s["positions"] = matrix(positions_);
  s["velocities"] = matrix(velocities_);
  s["personal_best_positions"] = matrix(personal_best_);
  s["personal_best_fitness"] = vector(personal_best_fitness_);
  s["best"] = {{"position", vector(best_.position)},
               {"internal_position", vector(best_internal_)},
               {"fitness", number(best_.fitness)}};
  json links = json::array();  // links[j]: the particles that j informs
  for (std::size_t j = 0; j < size_; ++j) {
    json list = json::array();
    for (std::size_t k = 0; k < link_count_[j]; ++k) list.push_back(links_[j * link_capacity_ + k]);
    links.push_back(std::move(list));
  }
  s["links"] = std::move(links);
  if (!exemplar_.empty()) {  // comprehensive_learning
    json exemplars = json::array();  // exemplars[i][d]: whose personal best dimension d of i learns from
    for (std::size_t i = 0; i < size_; ++i)
      exemplars.push_back(std::vector<std::uint32_t>(exemplar_.begin() + static_cast<std::ptrdiff_t>(i * dimension_),
                                                     exemplar_.begin() + static_cast<std::ptrdiff_t>((i + 1) * dimension_)));
    s["exemplars"] = std::move(exemplars);
    s["learning_stall"] = learning_stall_;
  }
  if (options_.local_search_stall > 0)
    s["local_search"] = {{"descending", descending_}, {"best_polished", best_polished_}};
  json cache = json::array();
  for (const auto& [key, fitness] : cache_) cache.push_back({{"position", key}, {"fitness", number(fitness)}});
  s["cache"] = std::move(cache);
  json records = json::array();
  for (const auto& r : records_)
    records.push_back({{"iteration", r.iteration},
                       {"evaluations", r.evaluations},
                       {"cache_hits", r.cache_hits},
                       {"best", number(r.best)},
                       {"mean", number(r.mean)},
                       {"diversity", number(r.diversity)},
                       {"inertia", number(r.inertia)},
                       {"elapsed_s", number(r.elapsed_s)}});
  s["records"] = std::move(records);
  return s;
}

Swarm Swarm::from_state(Problem problem, Options options, const nlohmann::json& s) {
  Swarm swarm(std::move(problem), std::move(options));
  if (!s.is_object()) throw StateError("", "expected a swarm state object");
  expect_string(member(s, "", "format"), "/format", kFormat);
  if (read_count(member(s, "", "version"), "/version") != kVersion)
    throw StateError("/version", "expected " + std::to_string(kVersion));
  if (read_count(member(s, "", "dimension"), "/dimension") != swarm.dimension_)
    throw StateError("/dimension", "expected " + std::to_string(swarm.dimension_) + " (the problem's)");
  if (read_count(member(s, "", "swarm_size"), "/swarm_size") != swarm.size_)
    throw StateError("/swarm_size", "expected " + std::to_string(swarm.size_) + " (the options')");
  expect_string(member(s, "", "velocity"), "/velocity", to_string(swarm.options_.velocity));
  expect_string(member(s, "", "topology"), "/topology", to_string(swarm.options_.topology));

  swarm.iteration_ = read_count(member(s, "", "iteration"), "/iteration");
  swarm.evaluations_ = read_count(member(s, "", "evaluations"), "/evaluations");
  swarm.cache_hits_ = read_count(member(s, "", "cache_hits"), "/cache_hits");
  swarm.stall_ = read_count(member(s, "", "stall_iterations"), "/stall_iterations");
  swarm.inertia_horizon_ = read_count(member(s, "", "inertia_horizon"), "/inertia_horizon");
  swarm.stop_reason_ = read_stop_reason(member(s, "", "stop_reason"), "/stop_reason");
  swarm.elapsed_before_s_ = read_number(member(s, "", "elapsed_s"), "/elapsed_s");

  const json& random = member(s, "", "random");
  RandomState rs;
  const json& words = read_array(member(random, "/random", "words"), "/random/words", rs.words.size());
  for (std::size_t k = 0; k < rs.words.size(); ++k)
    rs.words[k] = read_count(words[k], "/random/words/" + std::to_string(k));
  if ((rs.words[0] | rs.words[1] | rs.words[2] | rs.words[3]) == 0)
    throw StateError("/random/words", "expected a generator state that is not all zero");
  const json& spare = member(random, "/random", "has_spare_normal");
  if (!spare.is_boolean()) throw StateError("/random/has_spare_normal", "expected true or false");
  rs.has_spare_normal = spare.get<bool>();
  rs.spare_normal = read_number(member(random, "/random", "spare_normal"), "/random/spare_normal");
  swarm.random_ = Random(rs);

  const json& lanes = member(s, "", "coefficient_random");
  const json& lane_words = read_array(member(lanes, "/coefficient_random", "words"), "/coefficient_random/words",
                                      swarm.coefficient_words_.size());
  for (std::size_t k = 0; k < swarm.coefficient_words_.size(); ++k)
    swarm.coefficient_words_[k] = read_count(lane_words[k], "/coefficient_random/words/" + std::to_string(k));
  for (std::size_t lane = 0; lane < 2; ++lane) {
    const auto* w = swarm.coefficient_words_.data() + 4 * lane;
    if ((w[0] | w[1] | w[2] | w[3]) == 0)
      throw StateError("/coefficient_random/words", "expected no lane (words 4k to 4k + 3) all zero");
  }

  read_matrix(member(s, "", "positions"), "/positions", swarm.positions_);
  read_matrix(member(s, "", "velocities"), "/velocities", swarm.velocities_);
  read_matrix(member(s, "", "personal_best_positions"), "/personal_best_positions", swarm.personal_best_);
  read_vector(member(s, "", "personal_best_fitness"), "/personal_best_fitness", swarm.personal_best_fitness_);
  const json& best = member(s, "", "best");
  read_vector(member(best, "/best", "position"), "/best/position", swarm.best_.position);
  read_vector(member(best, "/best", "internal_position"), "/best/internal_position", swarm.best_internal_);
  swarm.best_.fitness = read_number(member(best, "/best", "fitness"), "/best/fitness");
  for (std::size_t i = 0; i < swarm.size_; ++i)
    for (std::size_t d = 0; d < swarm.dimension_; ++d) {
      const double x = swarm.positions_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
      if (!(x >= swarm.lower_(static_cast<Eigen::Index>(d)) && x <= swarm.upper_(static_cast<Eigen::Index>(d))))
        throw StateError("/positions/" + std::to_string(i) + "/" + std::to_string(d),
                         "expected a coordinate inside the box [" +
                             std::to_string(swarm.lower_(static_cast<Eigen::Index>(d))) + ", " +
                             std::to_string(swarm.upper_(static_cast<Eigen::Index>(d))) + "]");
    }

  const json& links = read_array(member(s, "", "links"), "/links", swarm.size_);
  std::fill(swarm.link_count_.begin(), swarm.link_count_.end(), std::size_t{0});
  for (std::size_t j = 0; j < swarm.size_; ++j) {
    const std::string path = "/links/" + std::to_string(j);
    if (!links[j].is_array() || links[j].size() > swarm.link_capacity_)
      throw StateError(path, "expected an array of at most " + std::to_string(swarm.link_capacity_) +
                                 " particle indices (the topology's)");
    for (std::size_t k = 0; k < links[j].size(); ++k) {
      const std::string p = path + "/" + std::to_string(k);
      const auto i = read_count(links[j][k], p);
      if (i >= swarm.size_) throw StateError(p, "expected a particle index below " + std::to_string(swarm.size_));
      swarm.links_[j * swarm.link_capacity_ + swarm.link_count_[j]++] = i;
    }
  }

  if (!swarm.exemplar_.empty()) {  // comprehensive_learning
    const json& exemplars = read_array(member(s, "", "exemplars"), "/exemplars", swarm.size_);
    for (std::size_t i = 0; i < swarm.size_; ++i) {
      const std::string path = "/exemplars/" + std::to_string(i);
      const json& row = read_array(exemplars[i], path, swarm.dimension_);
      for (std::size_t d = 0; d < swarm.dimension_; ++d) {
        const std::string p = path + "/" + std::to_string(d);
        const auto e = read_count(row[d], p);
        if (e >= swarm.size_) throw StateError(p, "expected a particle index below " + std::to_string(swarm.size_));
        swarm.exemplar_[i * swarm.dimension_ + d] = static_cast<std::uint32_t>(e);
      }
    }
    swarm.update_exemplar_offsets();
    const json& stall = read_array(member(s, "", "learning_stall"), "/learning_stall", swarm.size_);
    for (std::size_t i = 0; i < swarm.size_; ++i)
      swarm.learning_stall_[i] = read_count(stall[i], "/learning_stall/" + std::to_string(i));
  }

  if (swarm.options_.local_search_stall > 0) {
    const json& local = member(s, "", "local_search");
    for (const auto& [key, flag] : {std::pair<const char*, bool*>{"descending", &swarm.descending_},
                                    std::pair<const char*, bool*>{"best_polished", &swarm.best_polished_}}) {
      const json& value = member(local, "/local_search", key);
      if (!value.is_boolean()) throw StateError(std::string("/local_search/") + key, "expected true or false");
      *flag = value.get<bool>();
    }
  }

  const json& cache = member(s, "", "cache");
  if (!cache.is_array()) throw StateError("/cache", "expected an array of {position, fitness}");
  swarm.cache_.clear();
  for (std::size_t e = 0; e < cache.size(); ++e) {
    const std::string path = "/cache/" + std::to_string(e);
    const json& key = read_array(member(cache[e], path, "position"), path + "/position", swarm.dimension_);
    std::vector<std::int64_t> k(swarm.dimension_);
    for (std::size_t d = 0; d < swarm.dimension_; ++d) {
      if (!key[d].is_number_integer()) throw StateError(path + "/position/" + std::to_string(d), "expected an integer");
      k[d] = key[d].get<std::int64_t>();
    }
    swarm.cache_.emplace(std::move(k), read_number(member(cache[e], path, "fitness"), path + "/fitness"));
  }
  if (!swarm.use_cache_ && !swarm.cache_.empty())
    throw StateError("/cache", "expected an empty cache (the problem is not cached)");

  const json& records = member(s, "", "records");
  if (!records.is_array()) throw StateError("/records", "expected an array of iteration records");
  swarm.records_.clear();
  swarm.records_.reserve(std::max(records.size(), swarm.options_.stopping.max_iterations));
  for (std::size_t k = 0; k < records.size(); ++k) {
    const std::string path = "/records/" + std::to_string(k);
    const json& r = records[k];
    IterationRecord rec;
    rec.iteration = read_count(member(r, path, "iteration"), path + "/iteration");
    rec.evaluations = read_count(member(r, path, "evaluations"), path + "/evaluations");
    rec.cache_hits = read_count(member(r, path, "cache_hits"), path + "/cache_hits");
    rec.best = read_number(member(r, path, "best"), path + "/best");
    rec.mean = read_number(member(r, path, "mean"), path + "/mean");
    rec.diversity = read_number(member(r, path, "diversity"), path + "/diversity");
    rec.inertia = read_number(member(r, path, "inertia"), path + "/inertia");
    rec.elapsed_s = read_number(member(r, path, "elapsed_s"), path + "/elapsed_s");
    swarm.records_.push_back(rec);
  }
  if (swarm.records_.size() != swarm.iteration_)
    throw StateError("/records", "expected " + std::to_string(swarm.iteration_) + " records (one per iteration)");
  swarm.started_ = std::chrono::steady_clock::now();
  return swarm;
}

}  // namespace psfc::pso
