#include "plan_picture.hpp"

#include <array>
#include <string>

#include "pictures.hpp"

namespace psfc::tools {

namespace {

// One colour per leg, in turn (Tableau 10 without the bbc grey and the targets' red).
constexpr std::array<Rgb, 6> kLegColours = {{{0.12, 0.47, 0.71},
                                             {1.00, 0.50, 0.05},
                                             {0.17, 0.63, 0.17},
                                             {0.58, 0.40, 0.74},
                                             {0.55, 0.34, 0.29},
                                             {0.89, 0.47, 0.76}}};

void polyline(cairo_t* cr, const FieldView& view, const std::vector<eval::Vec2>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 0) cairo_move_to(cr, view.px(path[i].x_m), view.py(path[i].y_m));
    else cairo_line_to(cr, view.px(path[i].x_m), view.py(path[i].y_m));
  }
}

}  // namespace

void draw_plan_picture(const eval::Field& field, const eval::PlanResult& plan, const std::filesystem::path& png) {
  Canvas canvas(kPlanPictureWidth, kPlanPictureHeight);
  cairo_t* cr = canvas.cr();
  const FieldView view(field, 50, 60, 600);
  draw_field_layout(cr, field, view, field.name);

  // The band the body sweeps, then the centre line on top.
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t leg = 0; leg < plan.leg_paths.size(); ++leg) {
    colour(cr, kLegColours[leg % kLegColours.size()], 0.16);
    cairo_set_line_width(cr, 2.0 * 0.20 * view.scale_px_per_m);
    polyline(cr, view, plan.leg_paths[leg]);
    cairo_stroke(cr);
  }
  for (std::size_t leg = 0; leg < plan.leg_paths.size(); ++leg) {
    colour(cr, kLegColours[leg % kLegColours.size()]);
    cairo_set_line_width(cr, 2.5);
    polyline(cr, view, plan.leg_paths[leg]);
    cairo_stroke(cr);
  }
  draw_robot(cr, view, field.start, {0.1, 0.3, 0.8});

  const double lx = view.left_px + view.side_px + 25;
  double ly = view.top_px + 10;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, lx, ly, "planned path", 13, true);
  ly += 10;
  for (std::size_t leg = 0; leg < plan.leg_length_m.size(); ++leg) {
    ly += 20;
    colour(cr, kLegColours[leg % kLegColours.size()]);
    cairo_rectangle(cr, lx, ly - 9, 22, 8);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, lx + 30, ly, "leg " + std::to_string(leg + 1) + format("  %.2f m", plan.leg_length_m[leg]), 12);
  }
  ly += 24;
  text(cr, lx, ly, format("total  %.2f m", plan.total_length_m), 12, true);
  ly += 22;
  if (plan.solvable) {
    cairo_set_source_rgb(cr, 0.10, 0.50, 0.15);
    text(cr, lx, ly, "solvable", 13, true);
  } else {
    cairo_set_source_rgb(cr, 0.75, 0.10, 0.10);
    text(cr, lx, ly, "target " + std::to_string(plan.failed_leg + 1) + " unreachable", 13, true);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  ly += 30;
  text(cr, lx, ly, "time limit per target", 12, true);
  ly += 18;
  text(cr, lx, ly, format("rule   %.0f s", eval::time_limit_for_leg_s(plan.longest_leg_m())), 12);
  ly += 18;
  text(cr, lx, ly, format("field  %.0f s", field.time_limit_s), 12);
  ly += 30;
  std::string situations;
  for (const int s : field.situations) {
    if (!situations.empty()) situations += ' ';
    situations += std::to_string(s);
  }
  text(cr, lx, ly, "situations (bbc)", 12, true);
  ly += 18;
  text(cr, lx, ly, situations.empty() ? "-" : situations, 12);
  ly += 30;
  text(cr, lx, ly, format("%.0f segments", static_cast<double>(eval::field_segments(field).size())), 12);
  ly += 34;
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.8);
  text(cr, lx, ly, "\u25CF start", 12);
  ly += 20;
  cairo_set_source_rgb(cr, 0.75, 0.1, 0.1);
  text(cr, lx, ly, "+ target (reach radius)", 12);
  ly += 20;
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  text(cr, lx, ly, "band: the body (0.4 m)", 11);
  ly += 15;
  text(cr, lx, ly, format("centre kept %.2f m off walls", plan.inflation_m), 11);
  canvas.write_png(png);
}

}  // namespace psfc::tools
