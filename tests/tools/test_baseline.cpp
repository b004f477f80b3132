// psfc-baseline functions, run tiny through its command line.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace {
struct Run {
  int status = -1;
  std::string out;
};

Run run(const std::string& arguments) {
  // stderr goes to stdout only where a test wants to see it (suffix "2>&1" in `arguments`).
  const std::string command = std::string(PSFC_BASELINE_EXE) + " " + arguments;
  Run r;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.out.append(buffer, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}
}  // namespace

TEST_CASE("functions --json prints the cases and the overhead") {
  const Run r = run("functions --functions sphere --dims 5 --budget 2000 --seeds 2 --json --overhead-evaluations 4000");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.contains("cases"));
  REQUIRE(j["cases"].is_array());
  std::set<std::string> methods;
  for (const auto& c : j["cases"]) {
    CHECK(c["function"] == "sphere");
    CHECK(c["dim"] == 5);
    REQUIRE(c["median"].is_number());
    REQUIRE(c["best"].is_number());
    CHECK(c["best"].get<double>() >= 0.0);
    CHECK(c["median"].get<double>() >= c["best"].get<double>());
    methods.insert(c["method"].get<std::string>());
  }
  CHECK(methods == std::set<std::string>{"libpso", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "LN_SBPLX"});
  CHECK(j["cases"].size() == 6);
  REQUIRE(j["overhead_ns_per_eval"].is_number());
  CHECK(j["overhead_ns_per_eval"].get<double>() > 0.0);
  REQUIRE(j["overhead_wall_ns_per_eval"].is_number());
  // CPU time of one thread cannot exceed the wall time it ran in (1 % for clock granularity).
  CHECK(j["overhead_ns_per_eval"].get<double>() <= 1.01 * j["overhead_wall_ns_per_eval"].get<double>());
}

TEST_CASE("the method filter and a real improvement: libpso on the 5-D sphere") {
  const Run r = run("functions --functions sphere --dims 5 --methods libpso --budget 4000 --seeds 3 --json "
                    "--overhead-evaluations 4000");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["cases"].size() == 1);
  CHECK(j["cases"][0]["method"] == "libpso");
  // The box is [-100, 100]^5: a random point errs by ~17,000; 4,000 evaluations get far below 1.
  CHECK(j["cases"][0]["median"].get<double>() < 1.0);
}

TEST_CASE("a bad command line exits with status 2 and a usage line") {
  for (const char* bad : {"functions --budget zero 2>&1", "functions --functions nosuch 2>&1", "2>&1",
                          "functions --what 2>&1"}) {
    const Run r = run(bad);
    INFO(bad << ": " << r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find("usage: psfc-baseline") != std::string::npos);
  }
}

TEST_CASE("the first seed option moves the seed range: two one-seed runs make up the two-seed run") {
  const std::string common = "functions --functions rastrigin --dims 4 --methods libpso --budget 1500 --json "
                             "--overhead-evaluations 2000 ";
  const auto median_of = [&](const std::string& seeds) {
    const Run r = run(common + seeds);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["cases"].size() == 1);
    return std::pair{j["cases"][0]["median"].get<double>(), j["cases"][0]["best"].get<double>()};
  };
  const auto [one, one_best] = median_of("--seeds 1 --first-seed 1");
  const auto [two, two_best] = median_of("--seeds 1 --first-seed 2");
  const auto [both, both_best] = median_of("--seeds 2");
  CHECK(one != two);  // different seeds, different runs (4-D Rastrigin after 1,500 evaluations)
  CHECK(both == Approx(0.5 * (one + two)).epsilon(1e-12));
  CHECK(both_best == std::min(one, two));
}

TEST_CASE("every libpso velocity rule is selectable, comprehensive learning with its own options") {
  for (const char* rule : {"inertia", "constriction", "spso2011", "comprehensive_learning"}) {
    const Run r = run(std::string("functions --functions sphere --dims 5 --methods libpso --budget 4000 --seeds 2 --json "
                                  "--overhead-evaluations 2000 --pso-velocity ") + rule);
    INFO(rule);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["cases"][0]["median"].get<double>() < 1.0);
  }
  const Run pure = run("functions --functions sphere --dims 5 --methods libpso --budget 4000 --seeds 2 --json "
                       "--overhead-evaluations 2000 --pso-velocity comprehensive_learning --pso-social 0 "
                       "--pso-refresh-gap 5");
  REQUIRE(pure.status == 0);
  CHECK(nlohmann::json::parse(pure.out)["cases"][0]["median"].get<double>() < 1.0);
  CHECK(run("functions --pso-velocity nosuch 2>&1").status == 2);
}

TEST_CASE("baseline behaviours: every method spends the same budget, libpso never ends worse than the base, runs repeat exactly") {
  const std::string dir = std::string(PSFC_BUILD_DIR) + "/test-baseline-behaviours";
  std::filesystem::create_directories(dir);
  const std::string fields = std::string(PSFC_FIELDS_DIR);
  {
    std::FILE* f = std::fopen((dir + "/e.json").c_str(), "w");
    REQUIRE(f != nullptr);
    std::fprintf(f, R"({"name": "b", "bbcs": "none", "behaviours": ["goal"], "fields": ["%s/field02.json", "%s/field06.json"],
      "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": {"velocity": "comprehensive_learning", "swarm_size": 6},
      "output": {"table": "t.json", "log": "l.csv"}})", fields.c_str(), fields.c_str());
    std::fclose(f);
  }
  std::vector<std::string> methods{"libpso", "GN_CRS2_LM", "GN_ESCH"};
#if PSFC_HAVE_PAGMO
  methods.emplace_back("CMAES");  // pagmo2's, with its budget ended from outside
#endif
  std::string args = "behaviours " + dir + "/e.json --budget 24 --seeds 2 --json --methods";
  for (const std::string& m : methods) args += " " + m;
  const Run r = run(args);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["parameters"] == 12);
  CHECK(j["fields"] == 2);
  for (const std::string& m : methods) {
    INFO(m);
    REQUIRE(j["methods"][m]["runs"].size() == 2);
    for (const auto& run_record : j["methods"][m]["runs"]) CHECK(run_record["evaluations"] == 24);
    CHECK(j["methods"][m]["best"].get<double>() <= j["methods"][m]["median"].get<double>());
  }
  for (const auto& run_record : j["methods"]["libpso"]["runs"]) CHECK(run_record["best"].get<double>() <= j["base_objective"].get<double>());
#if PSFC_HAVE_PAGMO
  // CMA-ES's first population holds the base point, so it cannot end worse either.
  for (const auto& run_record : j["methods"]["CMAES"]["runs"]) CHECK(run_record["best"].get<double>() <= j["base_objective"].get<double>());
#endif
  CHECK(j.contains("libpso_median_at_or_below_best_baseline"));
  CHECK(run(args).out == r.out);  // the same seeds, the same bits

  const Run misuse = run("behaviours " + std::string(PSFC_SOURCE_DIR) + "/experiments/bbc7.json 2>&1");
  CHECK(misuse.status == 2);
  CHECK(misuse.out.find("tunes behaviour parameters only") != std::string::npos);
}
