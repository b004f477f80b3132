// Costs of the simulator's geometry per robot step (issue 4 performance budget: sonar sweep +
// collision check <= ~0.5 us on a 10x10 m office field of ~50 segments, growing < 1.5x at 400).
//
//   bench-eval --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "psfc/eval/eval.hpp"
#include "test_fields.hpp"

using namespace psfc::eval;
using psfc::eval::test::Rng;

namespace {

enum class Layout { office, clutter };

// A 10x10 m field with `segments` segments in all (4 outer walls included). office: axis-aligned
// wall pieces on a 0.25 m lattice; clutter: random segments of up to 1.5 m.
FieldGeometry make_field(int segments, Layout layout, double cell_size_m = 0.0) {
  Rng rng(static_cast<std::uint64_t>(segments) * 7919u + (layout == Layout::office ? 1u : 2u));
  const std::vector<Segment> walls = layout == Layout::office
                                         ? test::office_walls(rng, segments - kOuterWallCount)
                                         : test::random_segments(rng, segments - kOuterWallCount, 10.0, 1.5);
  return make_field_geometry(10.0, 10.0, walls, {}, GridOptions{cell_size_m});
}

// Poses where the body is free (5 cm clearance), as a rollout would visit.
std::vector<Pose> free_poses(const FieldGeometry& field, int count) {
  Rng rng(4242);
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const Pose p{rng.uniform(0.25, 9.75), rng.uniform(0.25, 9.75), rng.uniform(-std::numbers::pi, std::numbers::pi)};
    if (!disc_overlaps_any(field.grid, {p.x_m, p.y_m}, 0.25)) poses.push_back(p);
  }
  return poses;
}

constexpr int kPoses = 4096;

// A rollout-like trajectory: a wanderer that drives at 0.4 m/s, turns away from the nearer side
// when something is ahead, and is reverted on contact. Successive poses are 4 cm apart, as in a
// rollout, so this is the access pattern the simulator really sees.
std::vector<Pose> wander_trajectory(const FieldGeometry& field, int count) {
  const RobotParams robot;
  const SonarRing ring(robot);
  Pose pose = free_poses(field, 1).front();
  std::vector<Pose> poses;
  poses.reserve(static_cast<std::size_t>(count));
  while (static_cast<int>(poses.size()) < count) {
    const SonarReadings r = ring.read(field.grid, pose);
    const double front = std::min({r[0], r[1], r[15]});
    const double left = std::min({r[2], r[3], r[4]}), right = std::min({r[12], r[13], r[14]});
    const Velocity command = front < 0.8 ? Velocity{0.05, left > right ? 1.0 : -1.0}
                                         : Velocity{0.4, 0.3 * (left - right)};
    const Pose next = integrate_step(pose, command, robot);
    if (!disc_overlaps_any(field.grid, {next.x_m, next.y_m}, robot.radius_m)) pose = next;
    else pose.heading_rad = wrap_angle(pose.heading_rad + 0.5);
    poses.push_back(pose);
  }
  return poses;
}

void add_field_counters(benchmark::State& state, const FieldGeometry& field) {
  state.counters["segments"] = static_cast<double>(field.segments.size());
  state.counters["cell_m"] = field.grid.cell_size_m();
  state.counters["entries_per_cell"] =
      static_cast<double>(field.grid.entry_count()) / (field.grid.columns() * field.grid.rows());
}

// One sonar ray (range 5 m) from a free pose in a random direction.
void BM_Ray(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = poses[i++ & (kPoses - 1)];
    const RayHit hit = field.grid.cast({p.x_m, p.y_m}, {std::cos(p.heading_rad), std::sin(p.heading_rad)}, 5.0);
    benchmark::DoNotOptimize(hit);
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_Ray)->Arg(50)->Arg(400);

// The same ray by brute force over every segment, for scale.
void BM_RayBruteForce(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = poses[i++ & (kPoses - 1)];
    const RayHit hit = ray_cast_brute_force(field.segments, {p.x_m, p.y_m},
                                            {std::cos(p.heading_rad), std::sin(p.heading_rad)}, 5.0);
    benchmark::DoNotOptimize(hit);
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_RayBruteForce)->Arg(50)->Arg(400);

// The controller's sweep: 11 sonars x 3 rays, through the sector table (the rollout's path).
// Arg 0: segments; arg 1: 0 office, 1 clutter.
void BM_SonarSweep(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)),
                                         state.range(1) == 0 ? Layout::office : Layout::clutter);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  const SonarRing ring;
  std::size_t i = 0;
  for (auto _ : state) {
    const SonarReadings r = ring.read(field, poses[i++ & (kPoses - 1)]);
    benchmark::DoNotOptimize(r);
  }
  add_field_counters(state, field);
  state.counters["truncated_lists"] = field.sonar_table.truncated_fraction();
  state.counters["ns_per_ray"] = benchmark::Counter(static_cast<double>(state.iterations()) * 33.0,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SonarSweep)->ArgsProduct({{50, 100, 200, 400}, {0, 1}});

// The same sweep with every ray through the grid's DDA (no sector table).
void BM_SonarSweepDda(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)),
                                         state.range(1) == 0 ? Layout::office : Layout::clutter);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  const SonarRing ring;
  std::size_t i = 0;
  for (auto _ : state) {
    const SonarReadings r = ring.read(field.grid, poses[i++ & (kPoses - 1)]);
    benchmark::DoNotOptimize(r);
  }
  add_field_counters(state, field);
  state.counters["ns_per_ray"] = benchmark::Counter(static_cast<double>(state.iterations()) * 33.0,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SonarSweepDda)->ArgsProduct({{50, 400}, {0, 1}});

// All 16 sonars, for comparison with the masked sweep.
void BM_SonarSweepAll(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  const SonarRing ring(RobotParams{}, kAllSonars);
  std::size_t i = 0;
  for (auto _ : state) {
    const SonarReadings r = ring.read(field, poses[i++ & (kPoses - 1)]);
    benchmark::DoNotOptimize(r);
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_SonarSweepAll)->Arg(50)->Arg(400);

// The sweep with sonar noise on (one counter-based normal per echo).
void BM_SonarSweepNoisy(benchmark::State& state) {
  const FieldGeometry field = make_field(50, Layout::office);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  const SonarRing ring;
  SonarNoise noise;
  noise.std_m = 0.01;
  std::uint64_t step = 0;
  for (auto _ : state) {
    const SonarReadings r = ring.read(field, poses[step & (kPoses - 1)], noise, step);
    ++step;
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_SonarSweepNoisy);

// One body/wall overlap check at a pose a step's travel from a free one.
void BM_Collision(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = poses[i++ & (kPoses - 1)];
    benchmark::DoNotOptimize(disc_overlaps_any(field.grid, {p.x_m + 0.05, p.y_m}, 0.2));
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_Collision)->Arg(50)->Arg(400);

// The geometry of one robot step along a rollout-like trajectory: kinematics, collision check,
// sonar sweep (arg 0: segments; arg 1: 0 office, 1 clutter).
void BM_Step(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)),
                                         state.range(1) == 0 ? Layout::office : Layout::clutter);
  const std::vector<Pose> poses = wander_trajectory(field, kPoses);
  const RobotParams robot;
  const SonarRing ring(robot);
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = poses[i++ & (kPoses - 1)];
    Pose next = integrate_step(p, {0.4, 0.3}, robot);
    if (disc_overlaps_any(field.grid, {next.x_m, next.y_m}, robot.radius_m)) next = p;
    const SonarReadings r = ring.read(field, next);
    benchmark::DoNotOptimize(r);
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_Step)->ArgsProduct({{50, 100, 200, 400}, {0, 1}});

// The sweep alone along the trajectory (arg 0: segments; arg 1: 0 table, 1 DDA only).
void BM_SonarSweepTrajectory(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office);
  const std::vector<Pose> poses = wander_trajectory(field, kPoses);
  const SonarRing ring;
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = poses[i++ & (kPoses - 1)];
    const SonarReadings r = state.range(1) == 0 ? ring.read(field, p) : ring.read(field.grid, p);
    benchmark::DoNotOptimize(r);
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_SonarSweepTrajectory)->ArgsProduct({{50, 100, 200, 400}, {0, 1}});

// Sweep cost against the cell size (arg 0: segments, arg 1: cell size in cm).
void BM_SweepCellSize(benchmark::State& state) {
  const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office,
                                         static_cast<double>(state.range(1)) / 100.0);
  const std::vector<Pose> poses = free_poses(field, kPoses);
  const SonarRing ring;
  std::size_t i = 0;
  for (auto _ : state) {
    const SonarReadings r = ring.read(field.grid, poses[i++ & (kPoses - 1)]);
    benchmark::DoNotOptimize(r);
  }
  add_field_counters(state, field);
}
BENCHMARK(BM_SweepCellSize)->ArgsProduct({{50, 400}, {25, 35, 50, 70, 100, 150}});

// Building a field's geometry (grid + sector table), done once per field per run.
void BM_BuildField(benchmark::State& state) {
  for (auto _ : state) {
    const FieldGeometry field = make_field(static_cast<int>(state.range(0)), Layout::office);
    benchmark::DoNotOptimize(field.sonar_table.truncated_fraction());
  }
}
BENCHMARK(BM_BuildField)->Arg(50)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
