// The generator's front: family names, option checks and JSON, and the draw → check → plan loop
// that turns a family's layout into a valid, solvable Field.
#include "psfc/eval/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "generator_layout.hpp"
#include "psfc/cdb/bbc.hpp"
#include "psfc/cdb/context.hpp"
#include "psfc/cdb/memberships.hpp"
#include "psfc/eval/raycast_grid.hpp"
#include "psfc/eval/sonar.hpp"
#include "psfc/io/json_reader.hpp"

namespace psfc::eval {

namespace {

using namespace generator_detail;

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::optional<Layout> build(const GeneratorOptions& o, Draws& d) {
  switch (o.family) {
    case Family::office: return build_office(o, d, false);
    case Family::corridor: return build_corridor(o, d);
    case Family::rooms: return build_rooms(o, d);
    case Family::u_trap: return build_u_trap(o, d);
    case Family::pillars: return build_pillars(o, d);
    case Family::tour: return build_office(o, d, true);
  }
  return std::nullopt;
}

bool keeps_clearance(const Layout& l, double clearance_m) {
  auto clear = [&](Vec2 p) { return l.inside(p) && l.clearance_at(p) >= clearance_m; };
  return clear({l.start.x_m, l.start.y_m}) && std::all_of(l.targets.begin(), l.targets.end(), clear);
}

// The bbcs a robot facing along the planned path would be in, every 0.1 m of it (SPEC §4.2 with
// Table I's memberships and threshold 0): what the field will likely ask of a controller.
std::vector<int> situations_along(const Field& field, const PlanResult& plan) {
  const std::vector<Segment> segments = field_segments(field);
  const RaycastGrid grid(segments);
  const SonarRing sonars;
  const cdb::Memberships table_one;
  std::set<int> seen;
  for (std::size_t leg = 0; leg < plan.leg_paths.size(); ++leg) {
    const std::vector<Vec2>& path = plan.leg_paths[leg];
    const Vec2 target = field.targets[leg];
    for (std::size_t i = 1; i < path.size(); ++i) {
      const double dx = path[i].x_m - path[i - 1].x_m, dy = path[i].y_m - path[i - 1].y_m;
      const double length = euclid(dx, dy);
      const int samples = std::max(1, static_cast<int>(std::ceil(length / 0.1)));
      const double heading = std::atan2(dy, dx);
      for (int k = 0; k < samples; ++k) {
        const Pose pose{path[i - 1].x_m + dx * k / samples, path[i - 1].y_m + dy * k / samples, heading};
        cdb::Percept percept{};
        percept.sonar_m = sonars.read(grid, pose);
        percept.x_m = pose.x_m;
        percept.y_m = pose.y_m;
        percept.heading_rad = pose.heading_rad;
        percept.target_x_m = target.x_m;
        percept.target_y_m = target.y_m;
        seen.insert(cdb::bbc_of(cdb::context_memberships(cdb::context_inputs(percept), table_one), 0.0));
      }
    }
  }
  return {seen.begin(), seen.end()};
}

std::string field_name(Family family, std::uint64_t seed, std::size_t index) {
  char number[32];
  std::snprintf(number, sizeof number, "%04zu", index);
  return std::string(to_string(family)) + "-s" + std::to_string(seed) + "-" + number;
}

}  // namespace

std::string_view to_string(Family family) noexcept { return kFamilyNames[static_cast<std::size_t>(family)]; }

Family family_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kFamilyNames.size(); ++i) {
    if (kFamilyNames[i] == name) return static_cast<Family>(i);
  }
  std::string names;
  for (const std::string_view n : kFamilyNames) names += (names.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown field family \"" + std::string(name) + "\": expected one of " + names);
}

std::optional<GeneratorOptionProblem> check_generator_options(const GeneratorOptions& o) {
  auto problem = [](const char* option, std::string message) {
    return std::optional<GeneratorOptionProblem>(GeneratorOptionProblem{option, std::move(message)});
  };
  auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (static_cast<std::size_t>(o.family) >= kFamilyNames.size()) return problem("family", "not a family");
  if (!within(o.width_m, 4.0, kMaxGeneratedSideM)) return problem("width_m", "a field side of 4 to " + number_text(kMaxGeneratedSideM) + " m, got " + number_text(o.width_m));
  if (!within(o.height_m, 4.0, kMaxGeneratedSideM)) return problem("height_m", "a field side of 4 to " + number_text(kMaxGeneratedSideM) + " m, got " + number_text(o.height_m));
  if (!within(o.density, 0.0, 1.0)) return problem("density", "a density from 0 to 1, got " + number_text(o.density));
  if (!within(o.clearance_m, 0.3, 3.0)) {
    return problem("clearance_m", "0.3 to 3 m (below 0.3 m the start can sit in the planner's inflated walls), got " + number_text(o.clearance_m));
  }
  if (!within(o.corridor_width_m, 0.6, 4.0)) return problem("corridor_width_m", "0.6 to 4 m, got " + number_text(o.corridor_width_m));
  if (o.family == Family::corridor && o.corridor_width_m < 2.0 * o.clearance_m) {
    return problem("corridor_width_m", "at least twice clearance_m (" + number_text(2.0 * o.clearance_m) +
                                           " m) so the start and target keep their clearance inside the corridor, got " +
                                           number_text(o.corridor_width_m) + " (or lower clearance_m)");
  }
  if (!within(o.door_width_m, 0.6, 3.0)) return problem("door_width_m", "0.6 to 3 m, got " + number_text(o.door_width_m));
  if (o.target_count < 0 || o.target_count > kMaxTargetsPerField) {
    return problem("target_count", "0 (the family's own) to " + std::to_string(kMaxTargetsPerField) + ", got " + std::to_string(o.target_count));
  }
  if ((o.family == Family::corridor || o.family == Family::u_trap) && o.target_count > 1) {
    return problem("target_count", std::string(to_string(o.family)) + " fields have one target, got " + std::to_string(o.target_count));
  }
  if (o.family == Family::tour && o.target_count == 1) return problem("target_count", "a tour visits at least 2 targets, got 1");
  if (o.room_count != 0 && (o.room_count < 2 || o.room_count > 12)) {
    return problem("room_count", "0 (2 to 6 drawn) or 2 to 12, got " + std::to_string(o.room_count));
  }
  return std::nullopt;
}

Field generate_field(const GeneratorOptions& options, std::uint64_t seed, std::size_t index) {
  if (const auto p = check_generator_options(options)) throw std::invalid_argument("generator option " + p->option + ": " + p->message);
  const std::string name = field_name(options.family, seed, index);
  PlannerOptions planner;
  planner.keep_paths = true;
  for (int attempt = 0; attempt < kMaxGeneratorAttempts; ++attempt) {
    Draws draws(seed, options.family, index, static_cast<std::uint64_t>(attempt));
    const std::optional<Layout> layout = build(options, draws);
    if (!layout || !keeps_clearance(*layout, options.clearance_m)) continue;
    Field field;
    field.name = name;
    field.description = "generated " + std::string(to_string(options.family)) + " (generator v" + std::to_string(kGeneratorVersion) +
                        ", seed " + std::to_string(seed) + ", field " + std::to_string(index) + "): " + layout->summary;
    field.width_m = layout->width_m;
    field.height_m = layout->height_m;
    field.walls = layout->walls;
    field.obstacles = layout->obstacles;
    field.start = layout->start;
    field.targets = layout->targets;
    try {
      // The loader is the one definition of a valid field: what it refuses is drawn again.
      field = field_from_json(to_json(field), name);
    } catch (const io::InputError&) {
      continue;
    }
    const PlanResult plan = plan_route(field, planner);
    if (!plan.solvable) continue;
    field.time_limit_s = time_limit_for_leg_s(plan.longest_leg_m());
    field.situations = situations_along(field, plan);
    field.file.clear();
    return field;
  }
  throw std::invalid_argument("generator: no valid, solvable " + std::string(to_string(options.family)) + " field " + name + " in " +
                              std::to_string(kMaxGeneratorAttempts) + " draws: the options leave too little room (" +
                              number_text(options.width_m) + " x " + number_text(options.height_m) + " m, density " +
                              number_text(options.density) + ", clearance " + number_text(options.clearance_m) + " m)");
}

std::vector<Field> generate_fields(const GeneratorOptions& options, std::uint64_t seed, std::size_t count, std::size_t first_index,
                                   const std::function<void(std::size_t)>& on_field) {
  std::vector<Field> fields;
  fields.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    fields.push_back(generate_field(options, seed, first_index + i));
    if (on_field) on_field(i + 1);
  }
  return fields;
}

nlohmann::json to_json(const GeneratorOptions& o) {
  return {{"family", std::string(to_string(o.family))},
          {"size", {o.width_m, o.height_m}},
          {"density", o.density},
          {"corridor_width_m", o.corridor_width_m},
          {"door_width_m", o.door_width_m},
          {"target_count", o.target_count},
          {"room_count", o.room_count},
          {"clearance_m", o.clearance_m},
          {"generator_version", kGeneratorVersion}};
}

GeneratorOptions generator_options_from_json(const nlohmann::json& json, const std::string& file, const std::string& pointer) {
  io::JsonObjectReader r(json, file, pointer);
  GeneratorOptions o;
  const std::vector<std::string> names(kFamilyNames.begin(), kFamilyNames.end());
  o.family = family_from_string(r.choice("family", names));
  if (r.has("size")) {
    const auto size = r.numbers<2>("size");
    o.width_m = size[0];
    o.height_m = size[1];
  }
  o.density = r.number_or("density", o.density);
  o.corridor_width_m = r.number_or("corridor_width_m", o.corridor_width_m);
  o.door_width_m = r.number_or("door_width_m", o.door_width_m);
  o.target_count = r.integer_or("target_count", o.target_count);
  o.room_count = r.integer_or("room_count", o.room_count);
  o.clearance_m = r.number_or("clearance_m", o.clearance_m);
  if (r.has("generator_version")) r.integer("generator_version", kGeneratorVersion, kGeneratorVersion);
  r.finish();
  if (const auto p = check_generator_options(o)) {
    if (p->option == "width_m" || p->option == "height_m") {
      throw io::InputError(file, io::json_pointer_append(r.pointer("size"), std::size_t{p->option == "width_m" ? 0u : 1u}), p->message);
    }
    throw io::InputError(file, r.pointer(p->option), p->message);
  }
  return o;
}

}  // namespace psfc::eval
