// psfc-fields: procedural fields for train / validation / test sets of unseen buildings.
//   generate  draws fields of a family from a seed and writes DIR/<name>.json
//   check     plans every field: solvable or not, planned length per leg, the rule's time limit
//   draw      a PNG per field with the planned path
//
// Exit status: 0 done (check: every field solvable), 1 check: some field is not solvable (or an
// output could not be written), 2 bad input or command line.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include "plan_picture.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/eval/generator.hpp"
#include "psfc/eval/planner.hpp"
#include "psfc/io/atomic_file.hpp"
#include "psfc/run/build_info.hpp"

namespace {

namespace fs = std::filesystem;
namespace eval = psfc::eval;

constexpr const char* kUsage =
    "usage: psfc-fields generate --family NAME --count N --seed S --out DIR [--first I] [--density D] "
    "[--corridor-width M] [--door-width M] [--targets N] [--rooms N] [--size W,H] [--clearance M] | "
    "psfc-fields check FIELD.json... [--json] | psfc-fields draw FIELD.json... --out DIR (see --help)";

struct GenerateArgs {
  std::string family;
  std::size_t count = 0;
  std::uint64_t seed = 0;
  std::size_t first = 0;
  std::string out;
  eval::GeneratorOptions options;
  std::vector<double> size;
};

struct FilesArgs {
  std::vector<std::string> fields;
  std::string out;
  bool json = false;
};

std::string legs_text(const eval::PlanResult& plan) {
  std::string text;
  for (const double l : plan.leg_length_m) {
    char number[32];
    std::snprintf(number, sizeof number, "%.2f", l);
    if (!text.empty()) text += " + ";
    text += number;
  }
  return text.empty() ? "-" : text;
}

int generate(GenerateArgs& a) {
  eval::GeneratorOptions& o = a.options;
  o.family = eval::family_from_string(a.family);
  if (!a.size.empty()) {
    o.width_m = a.size[0];
    o.height_m = a.size[1];
  }
  if (const auto p = eval::check_generator_options(o)) {
    throw CLI::ValidationError("generator option " + p->option + ": " + p->message);
  }
  const fs::path dir = a.out;
  fs::create_directories(dir);
  const bool progress = isatty(STDERR_FILENO) != 0 && a.count >= 20;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t least_segments = SIZE_MAX, most_segments = 0;
  double least_limit_s = 1e300, most_limit_s = 0.0;
  for (std::size_t i = 0; i < a.count; ++i) {
    const eval::Field field = eval::generate_field(o, a.seed, a.first + i);
    psfc::io::write_file_atomically(dir / (field.name + ".json"), eval::to_json(field).dump(2) + "\n");
    const std::size_t segments = eval::field_segments(field).size();
    least_segments = std::min(least_segments, segments);
    most_segments = std::max(most_segments, segments);
    least_limit_s = std::min(least_limit_s, field.time_limit_s);
    most_limit_s = std::max(most_limit_s, field.time_limit_s);
    if (progress) std::fprintf(stderr, "\rpsfc-fields: %zu/%zu fields\033[K", i + 1, a.count);
  }
  if (progress) std::fputc('\n', stderr);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("psfc-fields: %zu %s fields %zu..%zu (seed %llu, generator v%d) in %s, %.2f s: %zu to %zu segments, time limits %.0f to %.0f s\n",
              a.count, a.family.c_str(), a.first, a.first + a.count - 1, static_cast<unsigned long long>(a.seed), eval::kGeneratorVersion,
              dir.c_str(), seconds, least_segments, most_segments, least_limit_s, most_limit_s);
  return 0;
}

int check(const FilesArgs& a) {
  std::vector<eval::Field> fields;
  for (const std::string& f : a.fields) fields.push_back(eval::load_field(f));
  bool all = true;
  nlohmann::json out = nlohmann::json::array();
  if (!a.json) std::printf("%-18s %-9s %8s %8s  %s\n", "field", "solvable", "total", "limit", "legs [m]");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const eval::Field& field = fields[i];
    const eval::PlanResult plan = eval::plan_route(field);
    all &= plan.solvable;
    const double limit_s = eval::time_limit_for_leg_s(plan.longest_leg_m());
    if (a.json) {
      out.push_back({{"field", field.name},
                     {"file", a.fields[i]},
                     {"solvable", plan.solvable},
                     {"failed_target", plan.failed_leg},
                     {"leg_length_m", plan.leg_length_m},
                     {"total_length_m", plan.total_length_m},
                     {"time_limit_s", limit_s},
                     {"field_time_limit_s", field.time_limit_s}});
      continue;
    }
    const std::string verdict = plan.solvable ? "yes" : "no (T" + std::to_string(plan.failed_leg + 1) + ")";
    std::printf("%-18s %-9s %7.2fm %7.0fs  %s\n", field.name.c_str(), verdict.c_str(), plan.total_length_m, limit_s,
                legs_text(plan).c_str());
  }
  if (a.json) std::cout << out.dump(2) << "\n";
  else std::printf("%zu fields, %s; limit: ceil(%g s + %g x longest leg / %g m/s)\n", fields.size(),
                   all ? "all solvable" : "SOME NOT SOLVABLE", eval::kTimeLimitBaseS, eval::kTimeLimitSlowdown,
                   eval::RobotParams{}.v_max_mps);
  return all ? 0 : 1;
}

int draw(const FilesArgs& a) {
  std::vector<eval::Field> fields;
  for (const std::string& f : a.fields) fields.push_back(eval::load_field(f));
  const fs::path dir = a.out;
  fs::create_directories(dir);
  eval::PlannerOptions planner;
  planner.keep_paths = true;
  for (const eval::Field& field : fields) {
    psfc::tools::draw_plan_picture(field, eval::plan_route(field, planner), dir / (field.name + ".png"));
  }
  std::printf("psfc-fields: %zu pictures in %s (<field>.png)\n", fields.size(), dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psfc-fields: generate procedural fields, check that they are solvable, draw them"};
  app.set_version_flag("--version", "psfc-fields " + psfc::run::tool_version());
  app.require_subcommand(1);

  GenerateArgs g;
  CLI::App* gen = app.add_subcommand("generate", "draw fields of a family and write DIR/<name>.json");
  std::vector<std::string> families(eval::kFamilyNames.begin(), eval::kFamilyNames.end());
  gen->add_option("--family", g.family, "office, corridor, rooms, u_trap, pillars or tour")
      ->required()
      ->check(CLI::IsMember(families));
  gen->add_option("--count", g.count, "how many fields")->required()->check(psfc::tools::whole_number_at_least(1));
  gen->add_option("--seed", g.seed, "the set's seed (field k of a seed never depends on --count)")->required();
  gen->add_option("--first", g.first, "index of the first field (default 0): a later part of the same set");
  gen->add_option("--out", g.out, "folder for the field files")->required();
  gen->add_option("--density", g.options.density, "clutter 0..1, per family (default 0.5)");
  gen->add_option("--corridor-width", g.options.corridor_width_m, "corridor: wall to wall [m] (default 1.5)");
  gen->add_option("--door-width", g.options.door_width_m, "rooms: door gap [m] (default 1.0)");
  gen->add_option("--targets", g.options.target_count, "targets per field (default: the family's own)");
  gen->add_option("--rooms", g.options.room_count, "rooms: how many, 2..12 (default: 2 to 6 drawn)");
  gen->add_option("--size", g.size, "W,H of the field [m] (default 10,10)")->delimiter(',')->expected(2);
  gen->add_option("--clearance", g.options.clearance_m, "least distance of start and targets from everything [m] (default 0.6)");

  FilesArgs c;
  CLI::App* chk = app.add_subcommand("check", "plan every field: solvable, planned length per leg, the rule's time limit");
  chk->add_option("fields", c.fields, "field JSON files")->required();
  chk->add_flag("--json", c.json, "one JSON array: field, file, solvable, failed_target, leg_length_m, total_length_m, time_limit_s, field_time_limit_s");

  FilesArgs d;
  CLI::App* drw = app.add_subcommand("draw", "write DIR/<field>.png: the field and its planned path");
  drw->add_option("fields", d.fields, "field JSON files")->required();
  drw->add_option("--out", d.out, "folder for the pictures")->required();

  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-fields", kUsage)) return *status;
  const std::string input = gen->parsed() ? g.out : chk->parsed() ? (c.fields.empty() ? "" : c.fields.front()) : (d.fields.empty() ? "" : d.fields.front());
  return psfc::tools::run_tool("psfc-fields", kUsage, input, [&] {
    if (gen->parsed()) return generate(g);
    if (chk->parsed()) return check(c);
    return draw(d);
  });
}
