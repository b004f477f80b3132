// psfc-bench: how fast the evaluator runs (SPEC §2 simulator, §6 fitness): robot steps per
// second on one core, rollouts per second, the speed-up from 1 to all threads of the batch
// evaluator, the per-step cost on generated fields of 50 to 400 segments, and the geometry's
// memory per field (shipped, generated per family, and fields up to the loader's limits) with
// its build time. A benchmark, not a test: it asserts nothing.
//
//   psfc-bench --fields experiments/fields [--json] [--seconds 2]
//
// Only simulated steps are counted: steps a rollout accounts at a fixed point without
// simulating them (RolloutOutcome::fast_forward_steps) are left out of every rate.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include <nlohmann/json.hpp>

#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/collision.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/generator.hpp"
#include "psfc/eval/noise.hpp"
#include "psfc/eval/rollout.hpp"

using namespace psfc;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage = "usage: psfc-bench [--fields DIR] [--json] [--seconds S] [--batch-rows N] [--repeats N] (see --help)";

namespace {

// The 1-minute load average: other processes on the machine distort the speed-up.
double load_average() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Rate {
  double seconds = 0.0;        // wall time of the measurement [s]
  long long steps = 0;         // simulated steps
  long long rollouts = 0;      // rollouts run
  double best_pass_ns = 1e300; // fastest pass over all worlds, ns per simulated step
};

// One pass = every world's rollout once; passes repeat until `min_seconds` have passed. One thread.
Rate single_thread(const std::vector<std::shared_ptr<const eval::World>>& worlds, const cdb::Controller& controller,
                   double min_seconds, Rate r = {}) {
  volatile double sink = 0.0;  // keeps the results alive
  const Clock::time_point t0 = Clock::now();
  const double before = r.seconds;
  do {
    const Clock::time_point p0 = Clock::now();
    long long pass_steps = 0;
    for (const auto& w : worlds) {
      const eval::RolloutOutcome out = eval::rollout(*w, controller);
      pass_steps += out.steps - out.fast_forward_steps;
      ++r.rollouts;
      sink = sink + out.final_pose.x_m;
    }
    r.steps += pass_steps;
    r.best_pass_ns = std::min(r.best_pass_ns, 1e9 * seconds_since(p0) / static_cast<double>(std::max(1LL, pass_steps)));
    r.seconds = before + seconds_since(t0);
  } while (r.seconds - before < min_seconds);
  return r;
}

// Process CPU time (user + system, all threads) [s].
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// One timed batch evaluation: wall and CPU seconds.
struct BatchTime {
  double wall_s = 1e300;
  double cpu_s = 0.0;
};

BatchTime time_batch(const eval::BatchEvaluator& evaluator, const Eigen::MatrixXd& particles) {
  Eigen::VectorXd fitness(particles.rows());
  const double c0 = cpu_seconds();
  const Clock::time_point t0 = Clock::now();
  evaluator(particles, fitness);
  BatchTime t;
  t.wall_s = seconds_since(t0);
  t.cpu_s = cpu_seconds() - c0;
  return t;
}

// A generated 10x10 m field of `segments` segments in all (4 outer walls + short random wall
// pieces), with a few start/target pairs on free ground.
struct GeneratedField {
  std::vector<std::shared_ptr<const eval::World>> worlds;  // one per start/target pair, same geometry
};

GeneratedField generated_field(int segments, int pairs, std::uint64_t seed) {
  std::uint64_t counter = seed * 1000003u;
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * eval::unit_uniform(eval::splitmix64(counter++)); };
  eval::Field base;
  base.name = "generated-" + std::to_string(segments);
  base.time_limit_s = 60.0;
  while (static_cast<int>(base.walls.size()) + eval::kOuterWallCount < segments) {
    const double x = uniform(0.5, 9.5), y = uniform(0.5, 9.5), a = uniform(0.0, 6.283185307179586);
    const double len = uniform(0.2, 0.6);
    const eval::Segment s{{x, y}, {std::clamp(x + len * std::cos(a), 0.0, 10.0), std::clamp(y + len * std::sin(a), 0.0, 10.0)}};
    base.walls.push_back(s);
  }
  const auto geometry = std::make_shared<const eval::FieldGeometry>(eval::make_field_geometry(10.0, 10.0, base.walls));
  auto free_point = [&]() {
    for (;;) {
      const eval::Vec2 p{uniform(0.5, 9.5), uniform(0.5, 9.5)};
      if (!eval::disc_overlaps_any(geometry->grid, p, 0.45)) return p;
    }
  };
  GeneratedField out;
  for (int k = 0; k < pairs; ++k) {
    eval::Field f = base;
    const eval::Vec2 s = free_point();
    f.start = {s.x_m, s.y_m, uniform(-3.14, 3.14)};
    f.targets = {free_point(), free_point()};
    auto world = std::make_shared<eval::World>();
    world->field = std::move(f);
    world->geometry = geometry;
    out.worlds.push_back(std::move(world));
  }
  return out;
}

// A field the benchmark builds to measure the geometry's cost beyond the 10 × 10 m office.
struct LargeField {
  std::string name;
  double width_m, height_m;
  std::vector<eval::Segment> walls;
};

std::vector<LargeField> large_fields() {
  std::vector<LargeField> out;
  std::uint64_t counter = 77;
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * eval::unit_uniform(eval::splitmix64(counter++)); };
  LargeField building{"100x100 m, 400 segments", 100.0, 100.0, {}};
  while (building.walls.size() + eval::kOuterWallCount < 400) {
    const double x = uniform(1.0, 99.0), y = uniform(1.0, 99.0), a = uniform(0.0, 6.283185307179586), len = uniform(0.5, 3.0);
    building.walls.push_back({{x, y}, {std::clamp(x + len * std::cos(a), 0.0, 100.0), std::clamp(y + len * std::sin(a), 0.0, 100.0)}});
  }
  out.push_back(std::move(building));
  out.push_back({"1x1 km, outer walls only", eval::kMaxFieldSideM, eval::kMaxFieldSideM, {}});
  // The segment limit's worth of 0.1 mm walls packed into a 3 cm square: the densest field the
  // loader accepts.
  LargeField dense{"10x10 m, " + std::to_string(eval::kMaxFieldSegments) + " tiny walls in 3 cm", 10.0, 10.0, {}};
  for (std::size_t i = 0; dense.walls.size() + eval::kOuterWallCount < eval::kMaxFieldSegments; ++i) {
    const double x = 7.0 + 0.0001 * static_cast<double>(i % 300), y = 7.0 + 0.0001 * static_cast<double>(i / 300);
    dense.walls.push_back({{x, y}, {x + 0.0001, y + 0.00005}});
  }
  out.push_back(std::move(dense));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psfc-bench: evaluator speed (steps/s per core, rollouts/s, thread speed-up, segment scaling)"};
  std::string fields_dir = "experiments/fields";
  bool json = false;
  double seconds = 2.0;
  int batch_rows = 32;
  int repeats = 5;
  app.add_option("--fields", fields_dir, "folder with field01.json ... field15.json")->capture_default_str();
  app.add_flag("--json", json, "print one JSON object");
  app.add_option("--seconds", seconds, "minimum time per single-thread measurement [s]")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--batch-rows", batch_rows, "particles per batch in the speed-up measurement")->capture_default_str()->check(psfc::tools::whole_number_at_least(1));
  app.add_option("--repeats", repeats, "batch evaluations per thread count (the best counts)")->capture_default_str()->check(psfc::tools::whole_number_at_least(1));
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-bench", kUsage))
    return *status;

  return psfc::tools::run_tool("psfc-bench", kUsage, fields_dir, [&] {
    std::vector<std::shared_ptr<const eval::World>> worlds;
    for (int i = 1; i <= 15; ++i) {
      const std::string name = (i < 10 ? "field0" : "field") + std::to_string(i) + ".json";
      worlds.push_back(std::make_shared<const eval::World>(eval::load_world(std::filesystem::path(fields_dir) / name)));
    }
    const cdb::Controller sfcr(cdb::sfcr());

    // 1. One core: steps and rollouts per second on the fifteen fields.
    const Rate one = single_thread(worlds, sfcr, seconds);
    const double steps_per_s = static_cast<double>(one.steps) / one.seconds;
    const double rollouts_per_s = static_cast<double>(one.rollouts) / one.seconds;

    // 2. Speed-up: the batch evaluator on batch_rows copies of SFCR's bbc7 particle (the same
    // work in every row), 1 thread against all.
    const int threads = omp_get_max_threads();
    const std::vector<int> codes = cdb::particle_from_bbc_rules(7, cdb::sfcr().bbcs[7]);
    Eigen::MatrixXd particles(batch_rows, static_cast<Eigen::Index>(codes.size()));
    for (Eigen::Index r = 0; r < particles.rows(); ++r) {
      for (Eigen::Index c = 0; c < particles.cols(); ++c) particles(r, c) = codes[static_cast<std::size_t>(c)];
    }
    // Interleaved, best of `repeats` each: load from other processes changes over time.
    eval::BatchOptions one_thread, all_threads;
    one_thread.threads = 1;
    all_threads.threads = threads;
    const eval::BatchEvaluator e1(worlds, cdb::sfcr(), 7, {}, one_thread);
    const eval::BatchEvaluator en(worlds, cdb::sfcr(), 7, {}, all_threads);
    BatchTime b1, bn;
    for (int k = 0; k < repeats; ++k) {
      const BatchTime a = time_batch(e1, particles);
      if (a.wall_s < b1.wall_s) b1 = a;
      const BatchTime b = time_batch(en, particles);
      if (b.wall_s < bn.wall_s) bn = b;
    }
    const double t1 = b1.wall_s, tn = bn.wall_s;
    const double speedup = t1 / tn;
    // Share of the all-threads run in which its threads were on a CPU: 1 = every thread ran the
    // whole time; about 1/threads = the other processes took the other cores.
    const double cpu_share = bn.cpu_s / (bn.wall_s * threads);
    // On a shared machine the wall-clock speed-up measures the scheduler as much as the code
    // (more threads also win a larger share of contended cores). This estimate uses CPU time
    // only: threads × (CPU of the 1-thread run) / (CPU of the all-threads run), the speed-up on
    // idle cores if the dynamic schedule balances the 480 rollouts (it is exact up to the last
    // rollout per thread); below `threads` by exactly the parallel overhead (spin-waits, misses).
    const double speedup_cpu = threads * b1.cpu_s / bn.cpu_s;
    const double load = load_average();

    // 3. Segment scaling: ns per simulated step on generated fields, the four sizes measured in
    // turn, repeatedly (so load changes hit them alike); the fastest pass of each counts.
    const std::vector<int> sizes = {50, 100, 200, 400};
    std::vector<GeneratedField> generated;
    for (const int segments : sizes) generated.push_back(generated_field(segments, 16, static_cast<std::uint64_t>(segments)));
    std::vector<Rate> rates(sizes.size());
    for (int k = 0; k < repeats; ++k) {
      for (std::size_t i = 0; i < sizes.size(); ++i) rates[i] = single_thread(generated[i].worlds, sfcr, seconds / (2.0 * repeats), rates[i]);
    }
    nlohmann::json scaling = nlohmann::json::array();
    std::vector<std::pair<int, double>> scaling_rows;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const double ns = rates[i].best_pass_ns;
      const double mean_ns = 1e9 * rates[i].seconds / static_cast<double>(std::max<long long>(1, rates[i].steps));
      scaling.push_back({{"segments", sizes[i]}, {"ns_per_step", ns}, {"mean_ns_per_step", mean_ns}, {"steps", rates[i].steps}});
      scaling_rows.emplace_back(sizes[i], ns);
    }

    // 4. Memory: what each field's geometry (segments, grid, sector table) holds.
    auto memory_summary = [](const std::vector<std::shared_ptr<const eval::World>>& ws) {
      std::size_t max_bytes = 0, sum = 0;
      for (const auto& w : ws) {
        max_bytes = std::max(max_bytes, w->geometry->memory_bytes());
        sum += w->geometry->memory_bytes();
      }
      return std::pair<double, std::size_t>{static_cast<double>(sum) / static_cast<double>(ws.size()), max_bytes};
    };
    const auto [shipped_mean_bytes, shipped_max_bytes] = memory_summary(worlds);
    nlohmann::json generated_memory = nlohmann::json::array();
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const eval::FieldGeometry& g = *generated[i].worlds.front()->geometry;
      generated_memory.push_back({{"segments", sizes[i]}, {"bytes", g.memory_bytes()}, {"table_cell_m", g.sonar_table.cell_size_m()}});
    }

    // 4b. Memory per generated field (psfc-fields generate, 10 × 10 m): what a training set of
    // hundreds holds. 50 of each family at densities 0.3 and 0.7, seed 1.
    nlohmann::json family_memory = nlohmann::json::array();
    for (const std::string_view family : eval::kFamilyNames) {
      std::vector<std::shared_ptr<const eval::World>> ws;
      for (const double density : {0.3, 0.7}) {
        eval::GeneratorOptions options;
        options.family = eval::family_from_string(family);
        options.density = density;
        for (eval::Field& f : eval::generate_fields(options, 1, 50)) ws.push_back(std::make_shared<const eval::World>(eval::make_world(std::move(f))));
      }
      const auto [mean_bytes, max_bytes] = memory_summary(ws);
      family_memory.push_back({{"family", family}, {"fields", ws.size()}, {"mean_bytes", mean_bytes}, {"max_bytes", max_bytes}});
    }

    // 5. Fields beyond the office: build time and memory.
    nlohmann::json large = nlohmann::json::array();
    for (const LargeField& f : large_fields()) {
      const Clock::time_point t0 = Clock::now();
      const eval::FieldGeometry g = eval::make_field_geometry(f.width_m, f.height_m, f.walls);
      const double build_s = seconds_since(t0);
      large.push_back({{"field", f.name},
                       {"segments", g.segments.size()},
                       {"build_seconds", build_s},
                       {"bytes", g.memory_bytes()},
                       {"table_cell_m", g.sonar_table.cell_size_m()},
                       {"table_cells_tabulated", g.sonar_table.tabulated_cells()}});
    }

    if (json) {
      const nlohmann::json out = {{"steps_per_s_per_core", steps_per_s},
                                  {"steps_per_s_per_core_best_pass", 1e9 / one.best_pass_ns},
                                  {"rollouts_per_s", rollouts_per_s},
                                  {"threads", threads},
                                  {"speedup", speedup},
                                  {"batch_seconds_1_thread", t1},
                                  {"batch_seconds_all_threads", tn},
                                  {"batch_rollouts", batch_rows * static_cast<int>(worlds.size())},
                                  {"single_thread_steps", one.steps},
                                  {"single_thread_seconds", one.seconds},
                                  {"load_average_1min", load},
                                  {"cpu_share_1_thread", b1.cpu_s / b1.wall_s},
                                  {"cpu_share_all_threads", cpu_share},
                                  {"speedup_cpu_time_estimate", speedup_cpu},
                                  {"batch_cpu_seconds_1_thread", b1.cpu_s},
                                  {"batch_cpu_seconds_all_threads", bn.cpu_s},
                                  {"segment_scaling", scaling},
                                  {"memory_shipped_fields_mean_bytes", shipped_mean_bytes},
                                  {"memory_shipped_fields_max_bytes", shipped_max_bytes},
                                  {"memory_generated_fields", generated_memory},
                                  {"memory_per_family", family_memory},
                                  {"large_fields", large}};
      std::printf("%s\n", out.dump(2).c_str());
    } else {
      std::printf("fields: %s (15, SFCR)\n", fields_dir.c_str());
      std::printf("steps/s per core:  %.0f  (%lld simulated steps in %.2f s, one thread)\n", steps_per_s, one.steps, one.seconds);
      std::printf("steps/s per core, fastest pass over the 15 fields: %.0f\n", 1e9 / one.best_pass_ns);
      std::printf("rollouts/s (1 core): %.1f\n", rollouts_per_s);
      std::printf("batch of %d rollouts: %.4f s on 1 thread, %.4f s on %d threads: speed-up %.3f\n",
                  batch_rows * static_cast<int>(worlds.size()), t1, tn, threads, speedup);
      std::printf("load average (1 min) after the speed-up runs: %.2f; CPU share of the 1-thread run: %.2f, of the %d-thread run: %.2f\n",
                  load, b1.cpu_s / b1.wall_s, threads, cpu_share);
      std::printf("CPU time: %.4f s on 1 thread, %.4f s on %d threads: speed-up estimate on idle cores %.3f\n", b1.cpu_s,
                  bn.cpu_s, threads, speedup_cpu);
      std::printf("segment scaling (generated 10x10 m fields, ns per simulated step, fastest pass):\n");
      for (const auto& [segments, ns] : scaling_rows) std::printf("  %4d segments: %7.1f ns\n", segments, ns);
      std::printf("  growth 50 -> 400: %.3fx\n", scaling_rows.back().second / scaling_rows.front().second);
      std::printf("geometry memory per field (segments, grid, sector table): shipped fields mean %.0f KB, max %.0f KB\n",
                  shipped_mean_bytes / 1e3, static_cast<double>(shipped_max_bytes) / 1e3);
      for (const auto& g : generated_memory) {
        std::printf("  generated %4d segments: %7.0f KB (table cells %.3f m)\n", g["segments"].get<int>(),
                    g["bytes"].get<double>() / 1e3, g["table_cell_m"].get<double>());
      }
      std::printf("geometry memory per generated field (10x10 m, densities 0.3 and 0.7, seed 1):\n");
      for (const auto& g : family_memory) {
        std::printf("  %-9s %3zu fields: mean %5.0f KB, max %5.0f KB\n", g["family"].get<std::string>().c_str(),
                    g["fields"].get<std::size_t>(), g["mean_bytes"].get<double>() / 1e3, g["max_bytes"].get<double>() / 1e3);
      }
      std::printf("large fields (geometry build, once per field):\n");
      for (const auto& f : large) {
        std::printf("  %-40s %6zu segments: %6.3f s, %8.1f MB (table cells %.3f m, %zu tabulated)\n",
                    f["field"].get<std::string>().c_str(), f["segments"].get<std::size_t>(), f["build_seconds"].get<double>(),
                    f["bytes"].get<double>() / 1e6, f["table_cell_m"].get<double>(), f["table_cells_tabulated"].get<std::size_t>());
      }
    }
    return 0;
  });
}
