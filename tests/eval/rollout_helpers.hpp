// Small builders for rollout tests: fields in code and rule tables with a known behaviour.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/field.hpp"

namespace psfc::eval::test {

/// A 10x10 m field with the given walls, start and targets.
inline World world_of(std::vector<Segment> walls, Pose start, std::vector<Vec2> targets, double time_limit_s = 60.0,
                      std::vector<std::vector<Vec2>> obstacles = {}) {
  Field f;
  f.name = "test";
  f.walls = std::move(walls);
  f.obstacles = std::move(obstacles);
  f.start = start;
  f.targets = std::move(targets);
  f.time_limit_s = time_limit_s;
  return make_world(std::move(f));
}

/// Only goal seeking, with weight 1 whatever the robot sees: in the bbcs without obs the code
/// (−1,0,0,0,0) = 1 − NEAR(d_front) is 1 (NEAR(d_front) is 0 there); in those with obs the code
/// (0,0,0,−1,0) = 1 − NEAR(d_goal) is 1 while the target is farther than d_goal's b (1.2 m).
inline cdb::RuleTable goal_only_table() {
  cdb::RuleTable t = cdb::sfcr();
  t.name = "goal-only";
  for (int b = 0; b < cdb::kBbcCount; ++b) {
    auto& bbc = t.bbcs[static_cast<std::size_t>(b)];
    bbc = {};
    bbc.codes[static_cast<int>(cdb::Behaviour::goal)] =
        (b & 4) == 0 ? cdb::RuleCode{-1, 0, 0, 0, 0} : cdb::RuleCode{0, 0, 0, -1, 0};
  }
  return t;
}

/// Every code 0: every weight 0, so the command is (0, 0) on every step (SPEC §4.3).
inline cdb::RuleTable all_zero_table() {
  cdb::RuleTable t = cdb::sfcr();
  t.name = "all-zero";
  for (auto& bbc : t.bbcs) bbc = {};
  return t;
}

/// The shipped fields experiments/fields/field01.json ... field15.json.
inline std::vector<std::filesystem::path> shipped_field_paths() {
  std::vector<std::filesystem::path> paths;
  for (int i = 1; i <= 15; ++i) {
    const std::string name = (i < 10 ? "field0" : "field") + std::to_string(i) + ".json";
    paths.push_back(std::filesystem::path(PSFC_FIELDS_DIR) / name);
  }
  return paths;
}

inline std::vector<std::shared_ptr<const World>> shipped_worlds() {
  std::vector<std::shared_ptr<const World>> worlds;
  for (const auto& p : shipped_field_paths()) worlds.push_back(std::make_shared<const World>(load_world(p)));
  return worlds;
}

}  // namespace psfc::eval::test
