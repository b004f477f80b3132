#include "pictures.hpp"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "psfc/cdb/bbc.hpp"

namespace psfc::tools {
namespace {

// Tableau 10: distinct on screen and in print, bbc0 (goal alone) a calm grey.
constexpr std::array<Rgb, 8> kBbcColours = {{{0.50, 0.50, 0.50},
                                             {0.12, 0.47, 0.71},
                                             {1.00, 0.50, 0.05},
                                             {0.17, 0.63, 0.17},
                                             {0.84, 0.15, 0.16},
                                             {0.58, 0.40, 0.74},
                                             {0.55, 0.34, 0.29},
                                             {0.89, 0.47, 0.76}}};
constexpr std::array<const char*, 8> kBbcLabels = {
    "bbc0  goal",          "bbc1  rwall + goal",  "bbc2  lwall + goal",  "bbc3  corridor",
    "bbc4  obs + goal",    "bbc5  obs + rwall",   "bbc6  obs + lwall",   "bbc7  all four"};
constexpr std::array<const char*, 8> kBbcShortLabels = {
    "0 goal", "1 rwall", "2 lwall", "3 corridor", "4 obs", "5 obs+rwall", "6 obs+lwall", "7 all four"};
constexpr std::array<Rgb, 4> kBehaviourColours = {{{0.84, 0.15, 0.16},   // obs
                                                   {1.00, 0.50, 0.05},   // lwall
                                                   {0.12, 0.47, 0.71},   // rwall
                                                   {0.17, 0.63, 0.17}}};  // goal

}  // namespace

void colour(cairo_t* cr, const Rgb& c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold, bool right) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  if (right) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    x -= e.x_advance;
  }
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

std::string format(const char* f, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, f, v);
  return buffer;
}

Canvas::Canvas(int width_px, int height_px)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px), &cairo_surface_destroy),
      context_(cairo_create(surface_.get()), &cairo_destroy) {
  cairo_set_source_rgb(cr(), 1, 1, 1);
  cairo_paint(cr());
}

void Canvas::write_png(const std::filesystem::path& png) {
  cairo_surface_flush(surface_.get());
  if (cairo_surface_write_to_png(surface_.get(), png.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(png.string() + ": cairo could not write the PNG");
  }
}

FieldView::FieldView(const eval::Field& field, double left, double top, double side)
    : left_px(left), top_px(top), side_px(side), scale_px_per_m(side / std::max(field.width_m, field.height_m)) {}

void draw_field_layout(cairo_t* cr, const eval::Field& field, const FieldView& view, const std::string& title) {
  const double scale = view.scale_px_per_m;
  auto px = [&](double x_m) { return view.px(x_m); };
  auto py = [&](double y_m) { return view.py(y_m); };

  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, view.left_px, 30, title, 18, true);
  text(cr, view.left_px, 50, field.description, 11);

  // Floor with a 1 m grid.
  cairo_set_source_rgb(cr, 0.975, 0.975, 0.965);
  cairo_rectangle(cr, px(0), py(field.height_m), field.width_m * scale, field.height_m * scale);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  for (int i = 1; i < field.width_m; ++i) {
    cairo_move_to(cr, px(i), py(0));
    cairo_line_to(cr, px(i), py(field.height_m));
  }
  for (int i = 1; i < field.height_m; ++i) {
    cairo_move_to(cr, px(0), py(i));
    cairo_line_to(cr, px(field.width_m), py(i));
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  for (int i = 0; i <= field.width_m; i += 2) text(cr, px(i) - 3, py(0) + 16, std::to_string(i), 10);
  for (int i = 0; i <= field.height_m; i += 2) text(cr, px(0) - 8, py(i) + 4, std::to_string(i), 10, false, true);
  text(cr, px(field.width_m), py(0) + 30, "x [m]", 10, false, true);

  // Obstacles filled, walls as thick dark lines, the outer walls too.
  for (const auto& polygon : field.obstacles) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (i == 0) cairo_move_to(cr, px(polygon[i].x_m), py(polygon[i].y_m));
      else cairo_line_to(cr, px(polygon[i].x_m), py(polygon[i].y_m));
    }
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 0.55, 0.58, 0.62);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.25, 0.27, 0.30);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.18);
  cairo_set_line_width(cr, 4.0);
  for (const auto& wall : field.walls) {
    cairo_move_to(cr, px(wall.a.x_m), py(wall.a.y_m));
    cairo_line_to(cr, px(wall.b.x_m), py(wall.b.y_m));
  }
  cairo_stroke(cr);
  cairo_rectangle(cr, px(0), py(field.height_m), field.width_m * scale, field.height_m * scale);
  cairo_stroke(cr);

  // Targets: the reach radius and their order.
  for (std::size_t i = 0; i < field.targets.size(); ++i) {
    const auto& t = field.targets[i];
    cairo_set_source_rgba(cr, 0.84, 0.15, 0.16, 0.18);
    cairo_arc(cr, px(t.x_m), py(t.y_m), 0.15 * scale + 3, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.75, 0.1, 0.1);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, px(t.x_m) - 7, py(t.y_m));
    cairo_line_to(cr, px(t.x_m) + 7, py(t.y_m));
    cairo_move_to(cr, px(t.x_m), py(t.y_m) - 7);
    cairo_line_to(cr, px(t.x_m), py(t.y_m) + 7);
    cairo_stroke(cr);
    text(cr, px(t.x_m) + 9, py(t.y_m) - 7, format("T%.0f", static_cast<double>(i + 1)), 12, true);
  }
}

void draw_robot(cairo_t* cr, const FieldView& view, const eval::Pose& p, const Rgb& c) {
  const double r = 0.20 * view.scale_px_per_m;
  colour(cr, c, 0.35);
  cairo_arc(cr, view.px(p.x_m), view.py(p.y_m), r, 0, 2 * M_PI);
  cairo_fill_preserve(cr);
  colour(cr, c);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_move_to(cr, view.px(p.x_m), view.py(p.y_m));
  cairo_line_to(cr, view.px(p.x_m + 0.32 * std::cos(p.heading_rad)), view.py(p.y_m + 0.32 * std::sin(p.heading_rad)));
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
}

void draw_field_picture(const eval::Field& field, const eval::Recording& recording,
                        const eval::FitnessTerms& terms, const std::string& title,
                        const std::filesystem::path& png) {
  Canvas canvas(kFieldPictureWidth, kFieldPictureHeight);
  cairo_t* cr = canvas.cr();
  const FieldView view(field, 50, 60, 600);
  const double left = view.left_px, top = view.top_px, side = view.side_px;
  auto px = [&](double x_m) { return view.px(x_m); };
  auto py = [&](double y_m) { return view.py(y_m); };
  draw_field_layout(cr, field, view, title);

  // Trajectory, one segment per step in the colour of the step's bbc.
  cairo_set_line_width(cr, 3.0);
  const auto& steps = recording.steps;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    colour(cr, kBbcColours[static_cast<std::size_t>(steps[i].trace.bbc & 7)]);
    cairo_move_to(cr, px(steps[i].pose.x_m), py(steps[i].pose.y_m));
    cairo_line_to(cr, px(steps[i + 1].pose.x_m), py(steps[i + 1].pose.y_m));
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  for (const auto& s : steps) {
    if (!s.collided) continue;
    cairo_move_to(cr, px(s.pose.x_m) - 4, py(s.pose.y_m) - 4);
    cairo_line_to(cr, px(s.pose.x_m) + 4, py(s.pose.y_m) + 4);
    cairo_move_to(cr, px(s.pose.x_m) - 4, py(s.pose.y_m) + 4);
    cairo_line_to(cr, px(s.pose.x_m) + 4, py(s.pose.y_m) - 4);
    cairo_stroke(cr);
  }

  // The robot body at the start and at the end, with its heading.
  draw_robot(cr, view, field.start, {0.1, 0.3, 0.8});
  if (!steps.empty()) draw_robot(cr, view, steps.back().pose, {0.1, 0.1, 0.1});

  // Legend and result on the right.
  const double lx = left + side + 25;
  double ly = top + 10;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, lx, ly, "trajectory by bbc", 13, true);
  ly += 10;
  for (int b = 0; b < 8; ++b) {
    ly += 22;
    colour(cr, kBbcColours[static_cast<std::size_t>(b)]);
    cairo_rectangle(cr, lx, ly - 11, 22, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, lx + 30, ly, kBbcLabels[static_cast<std::size_t>(b)], 12);
  }
  ly += 34;
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.8);
  text(cr, lx, ly, "\u25CF start", 12);
  ly += 20;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, lx, ly, "\u25CF end", 12);
  ly += 20;
  cairo_set_source_rgb(cr, 0.75, 0.1, 0.1);
  text(cr, lx, ly, "+ target (reach radius)", 12);
  ly += 20;
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, lx, ly, "\u00D7 collision", 12);
  ly += 40;
  text(cr, lx, ly, "fitness " + format("%.4f", terms.total), 14, true);
  ly += 22;
  text(cr, lx, ly, "time  " + format("%.4f", terms.time), 12);
  ly += 18;
  text(cr, lx, ly, "way   " + format("%.4f", terms.way), 12);
  ly += 18;
  text(cr, lx, ly, "coll  " + format("%.0f", terms.coll), 12);
  ly += 18;
  text(cr, lx, ly, "wall  " + format("%.4f", terms.wall) + " m\u00B2s", 12);
  ly += 18;
  text(cr, lx, ly, format("%.1f s driven", steps.empty() ? 0.0 : steps.back().t_s), 12);
  canvas.write_png(png);
}

void draw_weights_picture(const eval::Field& field, const eval::Recording& recording,
                          const std::string& title, const std::filesystem::path& png) {
  Canvas canvas(kWeightsPictureWidth, kWeightsPictureHeight);
  cairo_t* cr = canvas.cr();
  const auto& steps = recording.steps;
  const double left = 90, right = kWeightsPictureWidth - 30, top = 70;
  const double strip = 22, lane = 90, gap = 14;
  const double width = right - left;
  const double t_end = steps.empty() ? 1.0 : std::max(steps.back().t_s, 0.1);
  auto px = [&](double t) { return left + width * t / t_end; };

  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left, 30, title, 18, true);
  text(cr, left, 50, "behaviour weights BW over time (paper Fig. 6), " + field.name, 12);

  // The bbc strip (no antialiasing: adjacent steps must not leave seams).
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  const double dt = steps.size() > 1 ? steps[1].t_s - steps[0].t_s : 0.1;
  for (const auto& s : steps) {
    colour(cr, kBbcColours[static_cast<std::size_t>(s.trace.bbc & 7)]);
    cairo_rectangle(cr, px(s.t_s), top, std::max(1.0, px(s.t_s + dt) - px(s.t_s)), strip);
    cairo_fill(cr);
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left - 10, top + 15, "bbc", 12, true, true);
  for (int b = 0; b < 8; ++b) {
    const double x = left + b * (width / 8.0);
    const double y = kWeightsPictureHeight - 12;
    colour(cr, kBbcColours[static_cast<std::size_t>(b)]);
    cairo_rectangle(cr, x, y - 10, 14, 11);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, x + 19, y, kBbcShortLabels[static_cast<std::size_t>(b)], 10);
  }

  // One lane per behaviour: the weight as a filled curve.
  for (int k = 0; k < cdb::kBehaviourCount; ++k) {
    const double y0 = top + strip + gap + k * (lane + gap);
    const double base = y0 + lane;
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
    cairo_rectangle(cr, left, y0, width, lane);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, left, y0 + lane / 2);
    cairo_line_to(cr, right, y0 + lane / 2);
    cairo_stroke(cr);
    const Rgb c = kBehaviourColours[static_cast<std::size_t>(k)];
    if (!steps.empty()) {
      cairo_move_to(cr, px(steps.front().t_s), base);
      for (const auto& s : steps) {
        const double w = std::clamp(s.trace.weights[static_cast<std::size_t>(k)], 0.0, 1.0);
        cairo_line_to(cr, px(s.t_s), base - w * lane);
        cairo_line_to(cr, px(s.t_s + dt), base - w * lane);
      }
      cairo_line_to(cr, px(steps.back().t_s + dt), base);
      cairo_close_path(cr);
      colour(cr, c, 0.30);
      cairo_fill_preserve(cr);
      colour(cr, c);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, left, y0, width, lane);
    cairo_stroke(cr);
    colour(cr, c);
    text(cr, left - 10, y0 + lane / 2 + 5, std::string(cdb::kBehaviourNames[static_cast<std::size_t>(k)]), 14,
         true, true);
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    text(cr, left - 4, y0 + 9, "1", 9, false, true);
    text(cr, left - 4, base, "0", 9, false, true);
  }

  // Time axis under the last lane.
  const double axis = top + strip + gap + 4 * (lane + gap) - gap;
  const double step_s = t_end > 60 ? 10.0 : t_end > 20 ? 5.0 : t_end > 8 ? 2.0 : 1.0;
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  for (double t = 0; t <= t_end + 1e-9; t += step_s) {
    cairo_move_to(cr, px(t), axis);
    cairo_line_to(cr, px(t), axis + 5);
    cairo_stroke(cr);
    text(cr, px(t) - 6, axis + 18, format("%g", t), 10);
  }
  text(cr, right, axis + 32, "time [s]", 11, false, true);
  canvas.write_png(png);
}

}  // namespace psfc::tools
