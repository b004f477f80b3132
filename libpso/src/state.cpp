// Saving and restoring the whole swarm: a run resumed from its state continues bit-identically.
// Each part writes and reads its own members (state_json.hpp); this file adds the header that
// ties a state to its problem and options, the counters, the main generator, the best and the
// records. Doubles round-trip exactly through nlohmann::json's shortest representation.

#include <algorithm>
#include <string>

#include "state_json.hpp"
#include "swarm_impl.hpp"

namespace psfc::pso {
namespace {

using detail::number_json;
using detail::vector_json;
using nlohmann::json;

constexpr std::string_view kFormat = "psfc-pso-state";
constexpr int kVersion = 2;  // 2: coefficient_random, exemplars, learning_stall

json record_json(const IterationRecord& r) {
  return {{"iteration", r.iteration},
          {"evaluations", r.evaluations},
          {"cache_hits", r.cache_hits},
          {"best", number_json(r.best)},
          {"mean", number_json(r.mean)},
          {"diversity", number_json(r.diversity)},
          {"inertia", number_json(r.inertia)},
          {"elapsed_s", number_json(r.elapsed_s)}};
}

IterationRecord read_record(const detail::StateReader& in, const json& r, const std::string& path) {
  IterationRecord rec;
  rec.iteration = in.count(in.member(r, path, "iteration"), path + "/iteration");
  rec.evaluations = in.count(in.member(r, path, "evaluations"), path + "/evaluations");
  rec.cache_hits = in.count(in.member(r, path, "cache_hits"), path + "/cache_hits");
  rec.best = in.number(in.member(r, path, "best"), path + "/best");
  rec.mean = in.number(in.member(r, path, "mean"), path + "/mean");
  rec.diversity = in.number(in.member(r, path, "diversity"), path + "/diversity");
  rec.inertia = in.number(in.member(r, path, "inertia"), path + "/inertia");
  rec.elapsed_s = in.number(in.member(r, path, "elapsed_s"), path + "/elapsed_s");
  return rec;
}

json random_json(const Random& random) {
  const RandomState& state = random.state();
  return {{"words", json(state.words)},
          {"has_spare_normal", state.has_spare_normal},
          {"spare_normal", number_json(state.spare_normal)}};
}

Random read_random(const detail::StateReader& in, const json& s) {
  const json& random = in.member(s, "", "random");
  RandomState state;
  const json& words = in.array(in.member(random, "/random", "words"), "/random/words", state.words.size());
  for (std::size_t k = 0; k < state.words.size(); ++k)
    state.words[k] = in.count(words[k], "/random/words/" + std::to_string(k));
  if ((state.words[0] | state.words[1] | state.words[2] | state.words[3]) == 0)
    in.fail("/random/words", "expected a generator state that is not all zero");
  state.has_spare_normal = in.boolean(in.member(random, "/random", "has_spare_normal"), "/random/has_spare_normal");
  state.spare_normal = in.number(in.member(random, "/random", "spare_normal"), "/random/spare_normal");
  return Random(state);
}

}  // namespace

nlohmann::json Swarm::Impl::state_json() const {
  json s;
  s["format"] = kFormat;
  s["version"] = kVersion;
  s["dimension"] = problem_.dimension();
  s["swarm_size"] = particles_.size();
  s["velocity"] = to_string(options_.velocity);
  s["topology"] = to_string(options_.topology);
  s["iteration"] = iteration_;
  s["stall_iterations"] = stall_;
  s["random"] = random_json(random_);
  s["best"] = {{"position", vector_json(best_.position)},
               {"internal_position", vector_json(best_internal_)},
               {"fitness", number_json(best_.fitness)}};
  json records = json::array();
  for (const auto& r : records_) records.push_back(record_json(r));
  s["records"] = std::move(records);
  stop_.write_state(s);
  velocity_.write_state(s);
  particles_.write_state(s);
  links_.write_state(s);
  if (exemplars_) exemplars_->write_state(s);
  local_search_.write_state(s);
  evaluation_.write_state(s);
  return s;
}

void Swarm::Impl::read_state(const nlohmann::json& s, const std::string& file, const std::string& pointer) {
  const detail::StateReader in(file, pointer);
  if (!s.is_object()) in.fail("", "expected a swarm state object");
  in.expect_string(in.member(s, "", "format"), "/format", kFormat);
  if (in.count(in.member(s, "", "version"), "/version") != kVersion)
    in.fail("/version", "expected " + std::to_string(kVersion));
  if (in.count(in.member(s, "", "dimension"), "/dimension") != problem_.dimension())
    in.fail("/dimension", "expected " + std::to_string(problem_.dimension()) + " (the problem's)");
  if (in.count(in.member(s, "", "swarm_size"), "/swarm_size") != particles_.size())
    in.fail("/swarm_size", "expected " + std::to_string(particles_.size()) + " (the options')");
  in.expect_string(in.member(s, "", "velocity"), "/velocity", to_string(options_.velocity));
  in.expect_string(in.member(s, "", "topology"), "/topology", to_string(options_.topology));

  iteration_ = in.count(in.member(s, "", "iteration"), "/iteration");
  stall_ = in.count(in.member(s, "", "stall_iterations"), "/stall_iterations");
  velocity_.read_state(in, s);
  stop_.read_state(in, s);
  random_ = read_random(in, s);
  particles_.read_state(in, s, box_);
  const json& best = in.member(s, "", "best");
  in.vector(in.member(best, "/best", "position"), "/best/position", best_.position);
  in.vector(in.member(best, "/best", "internal_position"), "/best/internal_position", best_internal_);
  best_.fitness = in.number(in.member(best, "/best", "fitness"), "/best/fitness");
  links_.read_state(in, s);
  if (exemplars_) exemplars_->read_state(in, s);
  local_search_.read_state(in, s);
  evaluation_.read_state(in, s);

  const json& records = in.member(s, "", "records");
  if (!records.is_array()) in.fail("/records", "expected an array of iteration records");
  records_.clear();
  records_.reserve(std::max(records.size(), options_.stopping.max_iterations));
  for (std::size_t k = 0; k < records.size(); ++k)
    records_.push_back(read_record(in, records[k], "/records/" + std::to_string(k)));
  if (records_.size() != iteration_)
    in.fail("/records", "expected " + std::to_string(iteration_) + " records (one per iteration)");
}

}  // namespace psfc::pso
