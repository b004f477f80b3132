// A field (SPEC §3): the office the robot drives in, as read from its JSON file, and the World
// built from it once (geometry + ray-cast grid) for every rollout on it.
//
//   psfc::eval::World world = psfc::eval::load_world("experiments/fields/field06.json");
//   // world.field.targets, world.geometry->grid, ...
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/geometry.hpp"
#include "psfc/eval/kinematics.hpp"
#include "psfc/eval/robot.hpp"

namespace psfc::eval {

/// Format name and version of a field file.
inline constexpr const char* kFieldFormat = "psfc-field";
inline constexpr int kFieldVersion = 1;
/// Most targets a field may list: rollout outcomes keep them in fixed storage (plain data, no
/// heap).
inline constexpr int kMaxTargetsPerField = 16;

/// A field as its file states it. The outer walls are not listed: they are always present.
struct Field {
  std::string name;                          ///< short name, e.g. "field06"
  std::string description;                   ///< one line: what the field tests
  double width_m = 10.0;                     ///< extent in x from 0 [m] ("size"[0])
  double height_m = 10.0;                    ///< extent in y from 0 [m] ("size"[1])
  std::vector<Segment> walls;                ///< free wall segments [m]
  std::vector<std::vector<Vec2>> obstacles;  ///< closed polygons, >= 3 vertices each [m]
  Pose start;                                ///< start pose (x, y [m], heading [rad])
  std::vector<Vec2> targets;                 ///< visited in order; I of eq. 5 is their count [m]
  double time_limit_s = 60.0;                ///< time budget per target [s]
  std::vector<int> situations;               ///< the bbcs (0..7) this field exercises
  std::string file;                          ///< where it was read from ("" when built in code)
};

/// Reads and validates a field file. Every fault is a psfc::io::InputError naming the file and
/// the JSON path: malformed JSON, unknown keys, wrong types, a polygon with fewer than 3 points,
/// a zero-length segment, a start outside the field or with the body overlapping a wall or
/// obstacle, a target outside the field or inside an obstacle, a time limit <= 0, a situation
/// outside 0..7, no targets or more than kMaxTargetsPerField, a wall endpoint or obstacle
/// vertex outside the field, a polygon edge of zero length (a repeated point). Optional keys
/// "format" ("psfc-field") and "version" (1) are checked when present.
[[nodiscard]] Field load_field(const std::filesystem::path& path,
                               const RobotParams& robot = {});
/// The same checks on JSON already in memory; `file` names the source in errors.
[[nodiscard]] Field field_from_json(const nlohmann::json& json, const std::string& file,
                                    const RobotParams& robot = {});
[[nodiscard]] nlohmann::json to_json(const Field& field);

/// A field ready for rollouts: the field and its geometry (segments + grid + sector table),
/// built once and shared read-only by every rollout and thread. Copies share the geometry, so
/// fields that differ only in their start, targets or time limit (several routes through one
/// layout) cost one geometry: copy the World and change those, never its size, walls or
/// obstacles.
struct World {
  Field field;                                    ///< as read
  std::shared_ptr<const FieldGeometry> geometry;  ///< outer walls + walls + obstacle edges, with the grid
};
[[nodiscard]] World make_world(Field field);
[[nodiscard]] World load_world(const std::filesystem::path& path, const RobotParams& robot = {});

}  // namespace psfc::eval
