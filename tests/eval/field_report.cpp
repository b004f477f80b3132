// field-report: runs the SFCR table (or another rule table) on field files and prints, per field,
// whether each target was reached, the fitness terms and the steps spent in every bbc, checked
// against the field's "situations". With --png DIR it draws each field and the trajectory
// (coloured by bbc) for a look at what the robot does. A development aid, not installed.
//
//   field-report experiments/fields/*.json [--table rules.json] [--png /tmp/plots] [--csv /tmp/csv]
#include <cairo.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"

using namespace psfc;

namespace {

constexpr double kBbcColour[8][3] = {{0.6, 0.6, 0.6}, {0.9, 0.1, 0.1}, {0.1, 0.3, 0.9}, {0.6, 0.1, 0.8},
                                     {0.1, 0.7, 0.1}, {1.0, 0.6, 0.0}, {0.0, 0.7, 0.8}, {0.0, 0.0, 0.0}};

void draw(const eval::World& world, const eval::Recording& rec, const std::string& path) {
  const double scale = 60.0;
  const int w = static_cast<int>(world.field.width_m * scale), h = static_cast<int>(world.field.height_m * scale);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h + 20);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  auto X = [&](double x) { return x * scale; };
  auto Y = [&](double y) { return h - y * scale; };
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 3);
  for (const eval::Segment& s : world.geometry->segments) {
    cairo_move_to(cr, X(s.a.x_m), Y(s.a.y_m));
    cairo_line_to(cr, X(s.b.x_m), Y(s.b.y_m));
    cairo_stroke(cr);
  }
  for (const eval::StepRecord& r : rec.steps) {
    const auto& c = kBbcColour[r.trace.bbc];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_arc(cr, X(r.pose.x_m), Y(r.pose.y_m), 1.5, 0, 6.3);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.8, 0, 0);
  for (const eval::Vec2& t : world.field.targets) {
    cairo_arc(cr, X(t.x_m), Y(t.y_m), 0.15 * scale, 0, 6.3);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0.5, 0);
  cairo_arc(cr, X(world.field.start.x_m), Y(world.field.start.y_m), 0.2 * scale, 0, 6.3);
  cairo_stroke(cr);
  for (int b = 0; b < 8; ++b) {
    const auto& c = kBbcColour[b];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_rectangle(cr, 10 + 70 * b, h + 4, 12, 12);
    cairo_fill(cr);
    cairo_move_to(cr, 26 + 70 * b, h + 15);
    cairo_show_text(cr, ("bbc" + std::to_string(b)).c_str());
  }
  cairo_surface_write_to_png(surface, path.c_str());
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run a rule table on fields; print visited bbcs per field"};
  std::vector<std::string> files;
  std::string table_path, png_dir, csv_dir;
  app.add_option("fields", files, "field JSON files")->required();
  app.add_option("--table", table_path, "rule table (default: SFCR)");
  app.add_option("--png", png_dir, "draw each field and trajectory into this folder");
  app.add_option("--csv", csv_dir, "write each trajectory as CSV into this folder");
  CLI11_PARSE(app, argc, argv);
  try {
    const cdb::Controller controller(table_path.empty() ? cdb::sfcr() : cdb::load_rule_table(table_path));
    std::array<bool, 8> union_bbcs{};
    int failures = 0;
    for (const std::string& file : files) {
      const eval::World world = eval::load_world(file);
      eval::Recording rec;
      const eval::RolloutOutcome out = eval::rollout(world, controller, {}, &rec);
      const eval::FitnessTerms f = eval::fitness(out, {});
      std::printf("%s: %s\n", world.field.name.c_str(), world.field.description.c_str());
      for (int i = 0; i < out.target_count; ++i) {
        const auto& t = out.targets[static_cast<std::size_t>(i)];
        std::printf("  target %d: %s in %d/%d steps, left %.2f of %.2f m, %d collisions, wall %.4f, zero-weight %d\n", i,
                    t.reached ? "reached" : "NOT reached", t.steps_used, t.steps_allowed, t.distance_left_m,
                    t.leg_length_m, t.collisions, t.delta_wall_sq_m2s, t.zero_weight_steps);
      }
      std::printf("  fitness (c=1): time %.3f way %.3f coll %.0f wall %.4f total %.4f\n", f.time, f.way, f.coll, f.wall,
                  f.total);
      std::printf("  steps per bbc:");
      for (int b = 0; b < 8; ++b) {
        std::printf(" %d:%d", b, out.steps_per_bbc[static_cast<std::size_t>(b)]);
        if (out.steps_per_bbc[static_cast<std::size_t>(b)] > 0) union_bbcs[static_cast<std::size_t>(b)] = true;
      }
      std::printf("\n  situations:");
      for (int s : world.field.situations) {
        const bool seen = out.steps_per_bbc[static_cast<std::size_t>(s)] > 0;
        std::printf(" %d%s", s, seen ? "" : "(MISSING)");
        failures += seen ? 0 : 1;
      }
      std::printf("\n");
      if (!png_dir.empty()) draw(world, rec, (std::filesystem::path(png_dir) / (world.field.name + ".png")).string());
      if (!csv_dir.empty()) {
        std::ofstream csv(std::filesystem::path(csv_dir) / (world.field.name + ".csv"));
        csv << "t_s,target,x_m,y_m,heading_rad,bbc,w_obs,w_lwall,w_rwall,w_goal,v_mps,omega_radps,collided\n";
        for (const auto& r : rec.steps) {
          csv << r.t_s << ',' << r.target << ',' << r.pose.x_m << ',' << r.pose.y_m << ',' << r.pose.heading_rad << ','
              << r.trace.bbc << ',' << r.trace.weights[0] << ',' << r.trace.weights[1] << ',' << r.trace.weights[2]
              << ',' << r.trace.weights[3] << ',' << r.trace.command.v_mps << ',' << r.trace.command.omega_radps << ','
              << r.collided << '\n';
        }
      }
    }
    std::printf("union of visited bbcs:");
    for (int b = 0; b < 8; ++b) {
      if (union_bbcs[static_cast<std::size_t>(b)]) std::printf(" %d", b);
    }
    std::printf("\nlisted situations not visited: %d\n", failures);
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "field-report: %s\n", e.what());
    return 2;
  }
}
