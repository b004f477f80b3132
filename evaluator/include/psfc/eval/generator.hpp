// Procedural fields: offices, corridors, rooms, U-traps, pillar fields and tours, drawn from a
// seed, every one valid, with start and targets clear of everything, and solvable (planner.hpp).
// The basis of train / validation / test sets of unseen buildings.
//
//   GeneratorOptions options;                     // a 10 × 10 m office, density 0.5
//   options.family = family_from_string("rooms");
//   const Field f = generate_field(options, 1, 7);                 // "rooms-s1-0007"
//   const std::vector<Field> set = generate_fields(options, 1, 200);  // fields 0..199
//   // set[7] is f, bit for bit; generate_fields(options, 1, 800) starts with the same 200.
//
// Determinism. Every random number is splitmix64 (noise.hpp) of a counter keyed by (seed,
// family, field index, attempt, draw number): no <random> distributions, no state shared
// between fields. Field k depends on (options, seed, k) alone, not on how many fields are made
// nor in which order or on how many threads. The arithmetic is IEEE (+ − × ÷ √, rounding), the
// same bits on every machine, but for sine and cosine, which place turned layouts, round and
// turned pillars and the target beyond an open corridor end. Every coordinate is rounded
// (walls and boxes mostly to 0.05 m, all to 1 mm, 0.01 m after a sine or cosine; headings to
// 0.001 rad), so another libm changes a field only if its last bit falls on a rounding
// boundary. The situations estimate casts sonar rays with libm too.
//
// Retries. A draw that leaves no room, puts the start or a target nearer than clearance_m to a
// segment, makes a field field_from_json refuses, or one the planner cannot solve is thrown
// away and the field is drawn again with the next attempt number (the same keys, attempt + 1),
// up to kMaxGeneratorAttempts; then std::invalid_argument says the options leave too little room.
//
// Versions. kGeneratorVersion changes whenever generate_field's output for some (options, seed,
// index) changes, however slightly (a new draw, another rounding, a fixed bug, a new default);
// experiments record it beside the options, so a set named by (version, options, seed, count)
// always means the same fields.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/eval/field.hpp"
#include "psfc/eval/planner.hpp"

namespace psfc::eval {

/// See "Versions" above.
inline constexpr int kGeneratorVersion = 1;
/// Draws of one field before the options are declared to leave too little room.
inline constexpr int kMaxGeneratorAttempts = 400;
/// Longest side of a generated field [m]. Clutter grows with the area: at 100 × 100 m a field
/// has thousands of segments (well within kMaxFieldSegments) and takes about a second to draw
/// and plan; the planner and the simulator take fields up to kMaxFieldSideM.
inline constexpr double kMaxGeneratedSideM = 100.0;

/// What kind of building a field is. What `density` means is said per family.
enum class Family : int {
  /// A 10 × 10 m office (scaled with the area): inner walls (most attached to an outer wall,
  /// some with an L bend or a T onto another wall, some free-standing) and axis-aligned boxes
  /// (desks, cabinets, tables, crates; half of them flush against a wall); one or two targets,
  /// half of them placed just beyond clearance_m from a wall or box. density: 0 about 1 wall and
  /// 2 boxes, 0.5 about 2 walls and 7 boxes, 1 about 3.5 walls and 12 boxes per 100 m².
  office,
  /// A corridor of corridor_width_m with one to three right-angle bends, walls on both sides,
  /// closed behind the start; the target near the closed far end, or beyond an open far end
  /// (possibly round the corner of its walls). density: cabinets along the walls and recesses
  /// (doorway alcoves) in them, about density features per 2 m of each wall.
  corridor,
  /// The field split into 2 to 6 rooms (room_count) by inner walls, one door of door_width_m in
  /// each, sometimes a second door; start and targets in different rooms (half the targets
  /// just beyond clearance_m from a wall or a piece of furniture). density: furniture,
  /// about density boxes per 6 m² of room, mostly against the walls, never in front of a door.
  rooms,
  /// One or two U-shaped traps (side by side, or one inside the other) opening toward the start,
  /// the target behind them; arms of unequal length, splayed or with inward lips, sometimes a box
  /// as the base; any of 4 directions, sometimes turned by up to 20°. The traps keep their size
  /// on larger fields. density: 1 to 1 + 5·density boxes elsewhere in the field.
  u_trap,
  /// Small pillars, 0.15 to 0.4 m (square, turned square or round), on a jittered grid or at
  /// random, between the start on one side and the target(s) on the other. density: pillars
  /// per m², 0.04 + 0.56·density (density 0.5: about 25 on a 10 × 10 m field, 1: about 45;
  /// fewer where they would come within clearance_m of the start or a target).
  pillars,
  /// An office layout (as office) with 3 to 5 targets visited in order, each at least 2.5 m
  /// from the one before. density: as office.
  tour,
};
/// The names, in the enum's order.
inline constexpr std::array<std::string_view, 6> kFamilyNames = {"office", "corridor", "rooms", "u_trap", "pillars", "tour"};
[[nodiscard]] std::string_view to_string(Family family) noexcept;
/// Throws std::invalid_argument listing the names for anything else.
[[nodiscard]] Family family_from_string(std::string_view name);

/// How fields are drawn. Every member has a default; check_generator_options says what is allowed.
struct GeneratorOptions {
  Family family = Family::office;  ///< the kind of building
  double width_m = 10.0;           ///< field extent in x [m], 4 .. kMaxGeneratedSideM
  double height_m = 10.0;          ///< field extent in y [m], 4 .. kMaxGeneratedSideM
  double density = 0.5;            ///< 0 .. 1, clutter; its meaning per family is on Family
  double corridor_width_m = 1.5;   ///< corridor: wall to wall [m], 0.6 .. 4 and at least 2·clearance_m
  double door_width_m = 1.0;       ///< rooms: the gap of a door [m], 0.6 .. 3
  int target_count = 0;            ///< 0: the family's own (office 1 or 2, tour 3 to 5, others 1); else 1 .. kMaxTargetsPerField (corridor and u_trap: 1 only; tour: at least 2)
  int room_count = 0;              ///< rooms: 0 for 2 to 6 drawn, else 2 .. 12
  double clearance_m = 0.6;        ///< least distance of the start and every target from every segment [m], 0.3 .. 3
};

/// A member out of range: its name (the JSON key, e.g. "corridor_width_m") and why.
struct GeneratorOptionProblem {
  std::string option;
  std::string message;
};
/// The first problem with the options, if any.
[[nodiscard]] std::optional<GeneratorOptionProblem> check_generator_options(const GeneratorOptions& options);

/// Field `index` of the set (options, seed): named "<family>-s<seed>-<index, 4 digits>", with a
/// description of what was drawn, the time limit of the planner's rule on its longest leg
/// (time_limit_for_leg_s), and as situations the bbcs (Table I memberships) met along the
/// planned path by a robot facing along it: an estimate of what a controller will see. Throws
/// std::invalid_argument naming the option for invalid options, or when kMaxGeneratorAttempts
/// draws found no valid solvable field.
[[nodiscard]] Field generate_field(const GeneratorOptions& options, std::uint64_t seed, std::size_t index);

/// Fields first_index .. first_index + count − 1, each exactly generate_field's; `on_field`
/// (optional) is called after each with the number done.
[[nodiscard]] std::vector<Field> generate_fields(const GeneratorOptions& options, std::uint64_t seed, std::size_t count,
                                                 std::size_t first_index = 0,
                                                 const std::function<void(std::size_t done)>& on_field = {});

/// The options as JSON: {"family", "size": [w, h], "density", "corridor_width_m",
/// "door_width_m", "target_count", "room_count", "clearance_m", "generator_version"}, for
/// experiment files and their hashes.
[[nodiscard]] nlohmann::json to_json(const GeneratorOptions& options);
/// Reads what to_json writes (every key optional but "family"; "generator_version", when
/// present, must be kGeneratorVersion). Faults are psfc::io::InputError at file and JSON path,
/// an option out of range at its own key.
[[nodiscard]] GeneratorOptions generator_options_from_json(const nlohmann::json& json, const std::string& file,
                                                           const std::string& pointer = "");

}  // namespace psfc::eval
