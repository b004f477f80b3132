// Checkpoint and resume: a run saved at iteration k and resumed equals the uninterrupted run,
// bit for bit, records included; malformed states raise errors naming the JSON path.
#include <catch2/catch.hpp>

#include "functions.hpp"

using namespace psfc::pso;
using nlohmann::json;

namespace {
Result resumed_at(const Problem& p, const Options& o, std::size_t k) {
  Swarm first(p, o);
  for (std::size_t i = 0; i < k; ++i) first.step();
  // Through text, as a checkpoint file would go.
  const json state = json::parse(first.state_json().dump());
  Swarm second = Swarm::from_state(p, o, state);
  return second.run();
}
}  // namespace

TEST_CASE("save at iteration k, resume: identical to the uninterrupted run") {
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::constriction, VelocityRule::spso2011,
                              VelocityRule::comprehensive_learning);
  const auto topology = GENERATE(Topology::global_best, Topology::ring, Topology::adaptive_random);
  Options o;
  o.velocity = rule;
  o.topology = topology;
  o.inertia = InertiaSchedule::sigmoid;
  o.seed = 17;
  o.stopping.max_evaluations = 4000;
  o.stopping.max_iterations = 0;
  o.swarm_size = 30;  // 4000 / 30: the last batch is cut
  const Problem p = Problem::box(6, -30, 30, test::shifted_rosenbrock(test::shift(6, 30)));
  const Result whole = Swarm(p, o).run();
  for (std::size_t k : {1u, 2u, 37u, 133u}) {
    INFO(to_string(rule) << " / " << to_string(topology) << ", saved at " << k);
    CHECK(test::same_result(whole, resumed_at(p, o, k)));
  }
}

TEST_CASE("resume of a cached integer run keeps the cache and the counters") {
  Options o;
  o.seed = 3;
  o.stopping.max_iterations = 120;
  std::size_t rows = 0;
  const Problem p = Problem::integer(10, -2, 2, [&](const test::Positions& x, test::Fitness f) {
    rows += static_cast<std::size_t>(x.rows());
    for (Eigen::Index i = 0; i < x.rows(); ++i) f(i) = (x.row(i).array() - 1.0).abs().sum();
  });
  const Result whole = Swarm(p, o).run();
  const std::size_t rows_whole = rows;
  rows = 0;
  const Result resumed = resumed_at(p, o, 50);
  CHECK(test::same_result(whole, resumed));
  CHECK(rows == rows_whole);  // the resumed run re-evaluated nothing the cache knew
}

TEST_CASE("the state holds what the brief lists") {
  Options o;
  o.stopping.max_iterations = 5;
  Swarm s(Problem::integer(4, -1, 1, [](const test::Positions& x, test::Fitness f) { f = x.rowwise().sum(); }), o);
  s.step();
  s.step();
  const json j = s.state_json();
  for (const char* key : {"positions", "velocities", "personal_best_positions", "personal_best_fitness", "best",
                          "links", "random", "iteration", "evaluations", "cache_hits", "stall_iterations",
                          "cache", "records", "inertia_horizon", "coefficient_random", "exemplars",
                          "learning_stall"})
    CHECK(j.contains(key));
  CHECK(j["iteration"] == 2);
  CHECK(j["records"].size() == 2);
  CHECK(j["positions"].size() == o.swarm_size);
  CHECK(j["positions"][0].size() == 4);
  CHECK(j["cache"].size() == s.evaluations());
}

TEST_CASE("malformed states raise io::InputError naming the JSON path") {
  Options o;
  o.stopping.max_iterations = 20;
  const Problem p = Problem::box(8, -1, 1, test::shifted_sphere(Eigen::VectorXd::Zero(8)));
  Swarm s(p, o);
  s.step();
  const json good = s.state_json();
  const auto error_path = [&](const json& bad) -> std::string {
    try {
      Swarm::from_state(p, o, bad);
    } catch (const psfc::io::InputError& e) {
      CHECK(e.file() == "swarm state");
      CHECK_THAT(e.what(), Catch::StartsWith("swarm state: " + (e.json_path().empty() ? "(root)" : e.json_path()) + ": "));
      return e.json_path();
    }
    return "(no error)";
  };
  json bad = good;
  bad["velocities"][3][7] = "fast";
  CHECK(error_path(bad) == "/velocities/3/7");
  bad = good;
  bad["velocities"][3].erase(7);
  CHECK(error_path(bad) == "/velocities/3");
  bad = good;
  bad.erase("positions");
  CHECK(error_path(bad) == "/positions");
  bad = good;
  bad["positions"][2][1] = 5.0;  // outside [-1, 1]
  CHECK(error_path(bad) == "/positions/2/1");
  bad = good;
  bad["random"]["words"] = {1, 2, 3};
  CHECK(error_path(bad) == "/random/words");
  bad = good;
  bad["links"][4][0] = 99;
  CHECK(error_path(bad) == "/links/4/0");
  bad = good;
  bad["format"] = "something-else";
  CHECK(error_path(bad) == "/format");
  bad = good;
  bad["records"][0]["best"] = json::array();
  CHECK(error_path(bad) == "/records/0/best");
  bad = good;
  bad["swarm_size"] = 12;
  CHECK(error_path(bad) == "/swarm_size");
  bad = good;
  bad["exemplars"][2][5] = 40;  // swarm of 40: indices 0..39
  CHECK(error_path(bad) == "/exemplars/2/5");
  bad = good;
  bad["learning_stall"] = {1, 2};
  CHECK(error_path(bad) == "/learning_stall");
  bad = good;
  bad["coefficient_random"]["words"] = {0, 0, 0, 0, 1, 2, 3, 4};
  CHECK(error_path(bad) == "/coefficient_random/words");
  bad = good;
  bad.erase("coefficient_random");
  CHECK(error_path(bad) == "/coefficient_random");
  CHECK(error_path(json::array()) == "");
  CHECK_NOTHROW(Swarm::from_state(p, o, good));

  // A state inside a larger file: the error names that file, and its path starts at the
  // state's pointer there.
  bad = good;
  bad["velocities"][3][7] = "fast";
  try {
    Swarm::from_state(p, o, bad, "run.ckpt.json", "/swarm");
    FAIL("no error");
  } catch (const psfc::io::InputError& e) {
    CHECK(e.file() == "run.ckpt.json");
    CHECK(e.json_path() == "/swarm/velocities/3/7");
    CHECK(std::string(e.what()) == "run.ckpt.json: /swarm/velocities/3/7: expected a number (or \"inf\", \"-inf\", \"nan\")");
  }
  try {
    Swarm::from_state(p, o, json::array(), "run.ckpt.json", "/swarm");
    FAIL("no error");
  } catch (const psfc::io::InputError& e) {
    CHECK(e.json_path() == "/swarm");
    CHECK(e.message() == "expected a swarm state object");
  }
}
