#include "psfc/eval/field.hpp"

#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <utility>

#include "psfc/io/json_reader.hpp"

namespace psfc::eval {

namespace {

using io::InputError;
using io::JsonObjectReader;
using io::json_pointer_append;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string point_text(double x, double y) { return "(" + fmt(x) + ", " + fmt(y) + ")"; }

bool inside_box(double x, double y, double w, double h) { return x >= 0.0 && x <= w && y >= 0.0 && y <= h; }

// Even-odd rule; points on an edge are handled by the caller through the edge distance.
bool inside_polygon(const std::vector<Vec2>& poly, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y_m > y) != (b.y_m > y) && x < (b.x_m - a.x_m) * (y - a.y_m) / (b.y_m - a.y_m) + a.x_m) inside = !inside;
  }
  return inside;
}

double min_edge_distance(const std::vector<Vec2>& poly, double x, double y) {
  double best = kNoHit;
  for (const Segment& s : polygon_segments(poly)) best = std::min(best, point_segment_distance({x, y}, s));
  return best;
}

}  // namespace

Field field_from_json(const nlohmann::json& json, const std::string& file, const RobotParams& robot) {
  JsonObjectReader root(json, file);
  Field field;
  field.file = file;
  if (root.has("format") && root.string("format") != kFieldFormat) {
    root.fail("format", std::string("expected \"") + kFieldFormat + "\"");
  }
  if (root.has("version")) root.integer("version", kFieldVersion, kFieldVersion);
  field.name = root.string("name");
  field.description = root.string_or("description", "");
  if (root.has("size")) {
    const auto size = root.numbers<2>("size", io::kPositive);
    for (std::size_t i = 0; i < 2; ++i) {
      if (size[i] > kMaxFieldSideM) {
        throw InputError(file, json_pointer_append(root.pointer("size"), i),
                         "a field side of at most " + fmt(kMaxFieldSideM) + " m (the simulator's limit), got " + fmt(size[i]));
      }
    }
    field.width_m = size[0];
    field.height_m = size[1];
  }
  const double w = field.width_m, h = field.height_m;
  // Counted before anything is built: a field beyond the segment limit is refused at once.
  {
    const std::size_t walls = root.has("walls") ? root.array("walls").size() : 0;
    std::size_t edges = 0;
    if (root.has("obstacles")) {
      for (const nlohmann::json& p : root.array("obstacles")) edges += p.is_array() ? p.size() : 0;
    }
    const std::size_t count = static_cast<std::size_t>(kOuterWallCount) + walls + edges;
    if (count > kMaxFieldSegments) {
      root.fail(static_cast<std::size_t>(kOuterWallCount) + walls > kMaxFieldSegments ? "walls" : "obstacles",
                "at most " + std::to_string(kMaxFieldSegments) + " segments in all (the simulator's limit), got " +
                    std::to_string(count) + ": 4 outer walls + " + std::to_string(walls) + " walls + " +
                    std::to_string(edges) + " obstacle edges");
    }
  }

  if (root.has("walls")) {
    const auto walls = root.number_tuples<4>("walls");
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const auto& s = walls[i];
      const std::string at = json_pointer_append(root.pointer("walls"), i);
      if (s[0] == s[2] && s[1] == s[3]) throw InputError(file, at, "a wall segment of zero length at " + point_text(s[0], s[1]));
      if (!inside_box(s[0], s[1], w, h) || !inside_box(s[2], s[3], w, h)) {
        throw InputError(file, at, "wall endpoint outside the " + fmt(w) + " x " + fmt(h) + " m field");
      }
      field.walls.push_back({{s[0], s[1]}, {s[2], s[3]}});
    }
  }

  if (root.has("obstacles")) {
    const nlohmann::json& polys = root.array("obstacles");
    for (std::size_t i = 0; i < polys.size(); ++i) {
      const std::string at = json_pointer_append(root.pointer("obstacles"), i);
      const nlohmann::json& p = polys[i];
      if (!p.is_array()) throw InputError(file, at, "expected a polygon (an array of [x, y] points), got " + io::json_type_name(p));
      if (p.size() < 3) throw InputError(file, at, "a polygon needs at least 3 points, got " + std::to_string(p.size()));
      std::vector<Vec2> poly;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const std::string pk = json_pointer_append(at, k);
        if (!p[k].is_array() || p[k].size() != 2) {
          throw InputError(file, pk, "expected a point [x, y], got " +
                                         (p[k].is_array() ? std::to_string(p[k].size()) + " elements" : io::json_type_name(p[k])));
        }
        const double x = io::checked_number(p[k][0], file, json_pointer_append(pk, 0));
        const double y = io::checked_number(p[k][1], file, json_pointer_append(pk, 1));
        if (!inside_box(x, y, w, h)) throw InputError(file, pk, "point " + point_text(x, y) + " outside the " + fmt(w) + " x " + fmt(h) + " m field");
        poly.push_back({x, y});
      }
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
        if (a.x_m == b.x_m && a.y_m == b.y_m) {
          throw InputError(file, json_pointer_append(at, (k + 1) % poly.size()),
                           "an edge of zero length (repeated point " + point_text(a.x_m, a.y_m) + ")");
        }
      }
      field.obstacles.push_back(std::move(poly));
    }
  }

  const auto start = root.numbers<3>("start");
  field.start = {start[0], start[1], wrap_angle(start[2])};
  if (!inside_box(start[0], start[1], w, h)) {
    throw InputError(file, root.pointer("start"), "start " + point_text(start[0], start[1]) + " is outside the " + fmt(w) + " x " + fmt(h) + " m field");
  }
  {  // The body disc must be free: no outer wall, wall or obstacle edge within its radius.
    const Vec2 c{start[0], start[1]};
    const Segment outer[4] = {{{0.0, 0.0}, {w, 0.0}}, {{w, 0.0}, {w, h}}, {{w, h}, {0.0, h}}, {{0.0, h}, {0.0, 0.0}}};
    for (const Segment& s : outer) {
      if (point_segment_distance(c, s) <= robot.radius_m) {
        throw InputError(file, root.pointer("start"), "the robot's body (radius " + fmt(robot.radius_m) + " m) at " +
                                                          point_text(c.x_m, c.y_m) + " overlaps the field's outer wall");
      }
    }
    for (std::size_t i = 0; i < field.walls.size(); ++i) {
      if (point_segment_distance(c, field.walls[i]) <= robot.radius_m) {
        throw InputError(file, root.pointer("start"), "the robot's body (radius " + fmt(robot.radius_m) + " m) at " +
                                                          point_text(c.x_m, c.y_m) + " overlaps wall /walls/" + std::to_string(i));
      }
    }
    for (std::size_t i = 0; i < field.obstacles.size(); ++i) {
      if (inside_polygon(field.obstacles[i], c.x_m, c.y_m) || min_edge_distance(field.obstacles[i], c.x_m, c.y_m) <= robot.radius_m) {
        throw InputError(file, root.pointer("start"), "the robot's body (radius " + fmt(robot.radius_m) + " m) at " +
                                                          point_text(c.x_m, c.y_m) + " overlaps obstacle /obstacles/" + std::to_string(i));
      }
    }
  }

  const auto targets = root.number_tuples<2>("targets");
  if (targets.empty()) root.fail("targets", "expected at least one target [x, y]");
  if (targets.size() > static_cast<std::size_t>(kMaxTargetsPerField)) {
    root.fail("targets", "at most " + std::to_string(kMaxTargetsPerField) + " targets, got " + std::to_string(targets.size()));
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string at = json_pointer_append(root.pointer("targets"), i);
    const double x = targets[i][0], y = targets[i][1];
    if (!inside_box(x, y, w, h)) throw InputError(file, at, "target " + point_text(x, y) + " is outside the " + fmt(w) + " x " + fmt(h) + " m field");
    for (std::size_t k = 0; k < field.obstacles.size(); ++k) {
      if (inside_polygon(field.obstacles[k], x, y) || min_edge_distance(field.obstacles[k], x, y) == 0.0) {
        throw InputError(file, at, "target " + point_text(x, y) + " is inside obstacle /obstacles/" + std::to_string(k));
      }
    }
    field.targets.push_back({x, y});
  }

  field.time_limit_s = root.number_or("time_limit_s", field.time_limit_s, io::kPositive);

  if (root.has("situations")) {
    const nlohmann::json& s = root.array("situations");
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string at = json_pointer_append(root.pointer("situations"), i);
      if (!s[i].is_number_integer()) throw InputError(file, at, "expected a bbc (an integer 0..7), got " + io::json_type_name(s[i]));
      const auto v = s[i].get<long long>();
      if (v < 0 || v > 7) throw InputError(file, at, "expected a bbc 0..7, got " + std::to_string(v));
      field.situations.push_back(static_cast<int>(v));
    }
  }
  root.finish();
  return field;
}

Field load_field(const std::filesystem::path& path, const RobotParams& robot) {
  return field_from_json(io::read_json_file(path), path.string(), robot);
}

nlohmann::json to_json(const Field& field) {
  nlohmann::json j;
  j["format"] = kFieldFormat;
  j["version"] = kFieldVersion;
  j["name"] = field.name;
  j["description"] = field.description;
  j["size"] = {field.width_m, field.height_m};
  j["walls"] = nlohmann::json::array();
  for (const Segment& s : field.walls) j["walls"].push_back({s.a.x_m, s.a.y_m, s.b.x_m, s.b.y_m});
  j["obstacles"] = nlohmann::json::array();
  for (const auto& poly : field.obstacles) {
    nlohmann::json p = nlohmann::json::array();
    for (const Vec2& v : poly) p.push_back({v.x_m, v.y_m});
    j["obstacles"].push_back(p);
  }
  j["start"] = {field.start.x_m, field.start.y_m, field.start.heading_rad};
  j["targets"] = nlohmann::json::array();
  for (const Vec2& t : field.targets) j["targets"].push_back({t.x_m, t.y_m});
  j["time_limit_s"] = field.time_limit_s;
  j["situations"] = field.situations;
  return j;
}

World make_world(Field field) {
  World world;
  try {
    world.geometry = std::make_shared<const FieldGeometry>(
        make_field_geometry(field.width_m, field.height_m, field.walls, field.obstacles));
  } catch (const std::bad_alloc&) {
    // The geometry's size follows the field's: name the field rather than end in bad_alloc.
    throw InputError(field.file.empty() ? field.name : field.file, "",
                     "out of memory building the field's geometry (" + fmt(field.width_m) + " x " + fmt(field.height_m) +
                         " m); the simulator's limits are in field.hpp");
  }
  world.field = std::move(field);
  return world;
}

World load_world(const std::filesystem::path& path, const RobotParams& robot) {
  return make_world(load_field(path, robot));
}

}  // namespace psfc::eval
