// Saving and restoring the whole swarm (issue 2: "a run resumed from it continues
// bit-identically"). Doubles round-trip exactly through nlohmann::json's shortest repr;
// non-finite values are written as strings because JSON has no inf or NaN.

#include <string>

#include "psfc/pso/swarm.hpp"
#include "state_json.hpp"

namespace psfc::pso {
namespace {

using detail::matrix_json;
using detail::number_json;
using detail::vector_json;
using nlohmann::json;

constexpr std::string_view kFormat = "psfc-pso-state";
constexpr int kVersion = 2;  // 2: coefficient_random, exemplars, learning_stall

StopReason read_stop_reason(const detail::StateReader& in, const json& j, const std::string& path) {
  if (const auto reason = j.is_string() ? from_string<StopReason>(j.get_ref<const std::string&>()) : std::nullopt)
    return *reason;
  in.fail(path, "expected a stop reason (\"running\", \"max_iterations\", ...)");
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
  s["elapsed_s"] = number_json(elapsed_s());
  const auto& words = random_.state().words;
  s["random"] = {{"words", json(words)},
                 {"has_spare_normal", random_.state().has_spare_normal},
                 {"spare_normal", number_json(random_.state().spare_normal)}};
  s["coefficient_random"] = {{"words", json(coefficient_words_)}};
  s["positions"] = matrix_json(positions_);
  s["velocities"] = matrix_json(velocities_);
  s["personal_best_positions"] = matrix_json(personal_best_);
  s["personal_best_fitness"] = vector_json(personal_best_fitness_);
  s["best"] = {{"position", vector_json(best_.position)},
               {"internal_position", vector_json(best_internal_)},
               {"fitness", number_json(best_.fitness)}};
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
  for (const auto& [key, fitness] : cache_) cache.push_back({{"position", key}, {"fitness", number_json(fitness)}});
  s["cache"] = std::move(cache);
  json records = json::array();
  for (const auto& r : records_)
    records.push_back({{"iteration", r.iteration},
                       {"evaluations", r.evaluations},
                       {"cache_hits", r.cache_hits},
                       {"best", number_json(r.best)},
                       {"mean", number_json(r.mean)},
                       {"diversity", number_json(r.diversity)},
                       {"inertia", number_json(r.inertia)},
                       {"elapsed_s", number_json(r.elapsed_s)}});
  s["records"] = std::move(records);
  return s;
}

Swarm Swarm::from_state(Problem problem, Options options, const nlohmann::json& s, const std::string& file,
                        const std::string& pointer) {
  Swarm swarm(std::move(problem), std::move(options));
  const detail::StateReader in(file, pointer);
  if (!s.is_object()) in.fail("", "expected a swarm state object");
  in.expect_string(in.member(s, "", "format"), "/format", kFormat);
  if (in.count(in.member(s, "", "version"), "/version") != kVersion)
    in.fail("/version", "expected " + std::to_string(kVersion));
  if (in.count(in.member(s, "", "dimension"), "/dimension") != swarm.dimension_)
    in.fail("/dimension", "expected " + std::to_string(swarm.dimension_) + " (the problem's)");
  if (in.count(in.member(s, "", "swarm_size"), "/swarm_size") != swarm.size_)
    in.fail("/swarm_size", "expected " + std::to_string(swarm.size_) + " (the options')");
  in.expect_string(in.member(s, "", "velocity"), "/velocity", to_string(swarm.options_.velocity));
  in.expect_string(in.member(s, "", "topology"), "/topology", to_string(swarm.options_.topology));

  swarm.iteration_ = in.count(in.member(s, "", "iteration"), "/iteration");
  swarm.evaluations_ = in.count(in.member(s, "", "evaluations"), "/evaluations");
  swarm.cache_hits_ = in.count(in.member(s, "", "cache_hits"), "/cache_hits");
  swarm.stall_ = in.count(in.member(s, "", "stall_iterations"), "/stall_iterations");
  swarm.inertia_horizon_ = in.count(in.member(s, "", "inertia_horizon"), "/inertia_horizon");
  swarm.stop_reason_ = read_stop_reason(in, in.member(s, "", "stop_reason"), "/stop_reason");
  swarm.elapsed_before_s_ = in.number(in.member(s, "", "elapsed_s"), "/elapsed_s");

  const json& random = in.member(s, "", "random");
  RandomState rs;
  const json& words = in.array(in.member(random, "/random", "words"), "/random/words", rs.words.size());
  for (std::size_t k = 0; k < rs.words.size(); ++k) rs.words[k] = in.count(words[k], "/random/words/" + std::to_string(k));
  if ((rs.words[0] | rs.words[1] | rs.words[2] | rs.words[3]) == 0)
    in.fail("/random/words", "expected a generator state that is not all zero");
  rs.has_spare_normal = in.boolean(in.member(random, "/random", "has_spare_normal"), "/random/has_spare_normal");
  rs.spare_normal = in.number(in.member(random, "/random", "spare_normal"), "/random/spare_normal");
  swarm.random_ = Random(rs);

  const json& lanes = in.member(s, "", "coefficient_random");
  const json& lane_words = in.array(in.member(lanes, "/coefficient_random", "words"), "/coefficient_random/words",
                                    swarm.coefficient_words_.size());
  for (std::size_t k = 0; k < swarm.coefficient_words_.size(); ++k)
    swarm.coefficient_words_[k] = in.count(lane_words[k], "/coefficient_random/words/" + std::to_string(k));
  for (std::size_t lane = 0; lane < 2; ++lane) {
    const auto* w = swarm.coefficient_words_.data() + 4 * lane;
    if ((w[0] | w[1] | w[2] | w[3]) == 0)
      in.fail("/coefficient_random/words", "expected no lane (words 4k to 4k + 3) all zero");
  }

  in.matrix(in.member(s, "", "positions"), "/positions", swarm.positions_);
  in.matrix(in.member(s, "", "velocities"), "/velocities", swarm.velocities_);
  in.matrix(in.member(s, "", "personal_best_positions"), "/personal_best_positions", swarm.personal_best_);
  in.vector(in.member(s, "", "personal_best_fitness"), "/personal_best_fitness", swarm.personal_best_fitness_);
  const json& best = in.member(s, "", "best");
  in.vector(in.member(best, "/best", "position"), "/best/position", swarm.best_.position);
  in.vector(in.member(best, "/best", "internal_position"), "/best/internal_position", swarm.best_internal_);
  swarm.best_.fitness = in.number(in.member(best, "/best", "fitness"), "/best/fitness");
  for (std::size_t i = 0; i < swarm.size_; ++i)
    for (std::size_t d = 0; d < swarm.dimension_; ++d) {
      const double x = swarm.positions_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
      if (!(x >= swarm.lower_(static_cast<Eigen::Index>(d)) && x <= swarm.upper_(static_cast<Eigen::Index>(d))))
        in.fail("/positions/" + std::to_string(i) + "/" + std::to_string(d),
                "expected a coordinate inside the box [" + std::to_string(swarm.lower_(static_cast<Eigen::Index>(d))) +
                    ", " + std::to_string(swarm.upper_(static_cast<Eigen::Index>(d))) + "]");
    }

  const json& links = in.array(in.member(s, "", "links"), "/links", swarm.size_);
  std::fill(swarm.link_count_.begin(), swarm.link_count_.end(), std::size_t{0});
  for (std::size_t j = 0; j < swarm.size_; ++j) {
    const std::string path = "/links/" + std::to_string(j);
    if (!links[j].is_array() || links[j].size() > swarm.link_capacity_)
      in.fail(path, "expected an array of at most " + std::to_string(swarm.link_capacity_) +
                        " particle indices (the topology's)");
    for (std::size_t k = 0; k < links[j].size(); ++k)
      swarm.links_[j * swarm.link_capacity_ + swarm.link_count_[j]++] =
          in.particle(links[j][k], path + "/" + std::to_string(k), swarm.size_);
  }

  if (!swarm.exemplar_.empty()) {  // comprehensive_learning
    const json& exemplars = in.array(in.member(s, "", "exemplars"), "/exemplars", swarm.size_);
    for (std::size_t i = 0; i < swarm.size_; ++i) {
      const std::string path = "/exemplars/" + std::to_string(i);
      const json& row = in.array(exemplars[i], path, swarm.dimension_);
      for (std::size_t d = 0; d < swarm.dimension_; ++d)
        swarm.exemplar_[i * swarm.dimension_ + d] =
            static_cast<std::uint32_t>(in.particle(row[d], path + "/" + std::to_string(d), swarm.size_));
    }
    swarm.update_exemplar_offsets();
    const json& stall = in.array(in.member(s, "", "learning_stall"), "/learning_stall", swarm.size_);
    for (std::size_t i = 0; i < swarm.size_; ++i)
      swarm.learning_stall_[i] = in.count(stall[i], "/learning_stall/" + std::to_string(i));
  }

  if (swarm.options_.local_search_stall > 0) {
    const json& local = in.member(s, "", "local_search");
    swarm.descending_ = in.boolean(in.member(local, "/local_search", "descending"), "/local_search/descending");
    swarm.best_polished_ = in.boolean(in.member(local, "/local_search", "best_polished"), "/local_search/best_polished");
  }

  const json& cache = in.member(s, "", "cache");
  if (!cache.is_array()) in.fail("/cache", "expected an array of {position, fitness}");
  swarm.cache_.clear();
  for (std::size_t e = 0; e < cache.size(); ++e) {
    const std::string path = "/cache/" + std::to_string(e);
    const json& key = in.array(in.member(cache[e], path, "position"), path + "/position", swarm.dimension_);
    std::vector<std::int64_t> k(swarm.dimension_);
    for (std::size_t d = 0; d < swarm.dimension_; ++d) {
      if (!key[d].is_number_integer()) in.fail(path + "/position/" + std::to_string(d), "expected an integer");
      k[d] = key[d].get<std::int64_t>();
    }
    swarm.cache_.emplace(std::move(k), in.number(in.member(cache[e], path, "fitness"), path + "/fitness"));
  }
  if (!swarm.use_cache_ && !swarm.cache_.empty()) in.fail("/cache", "expected an empty cache (the problem is not cached)");

  const json& records = in.member(s, "", "records");
  if (!records.is_array()) in.fail("/records", "expected an array of iteration records");
  swarm.records_.clear();
  swarm.records_.reserve(std::max(records.size(), swarm.options_.stopping.max_iterations));
  for (std::size_t k = 0; k < records.size(); ++k) {
    const std::string path = "/records/" + std::to_string(k);
    const json& r = records[k];
    IterationRecord rec;
    rec.iteration = in.count(in.member(r, path, "iteration"), path + "/iteration");
    rec.evaluations = in.count(in.member(r, path, "evaluations"), path + "/evaluations");
    rec.cache_hits = in.count(in.member(r, path, "cache_hits"), path + "/cache_hits");
    rec.best = in.number(in.member(r, path, "best"), path + "/best");
    rec.mean = in.number(in.member(r, path, "mean"), path + "/mean");
    rec.diversity = in.number(in.member(r, path, "diversity"), path + "/diversity");
    rec.inertia = in.number(in.member(r, path, "inertia"), path + "/inertia");
    rec.elapsed_s = in.number(in.member(r, path, "elapsed_s"), path + "/elapsed_s");
    swarm.records_.push_back(rec);
  }
  if (swarm.records_.size() != swarm.iteration_)
    in.fail("/records", "expected " + std::to_string(swarm.iteration_) + " records (one per iteration)");
  swarm.started_ = std::chrono::steady_clock::now();
  return swarm;
}

}  // namespace psfc::pso
