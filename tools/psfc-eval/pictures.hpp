// Pictures of one rollout (psfc-eval --pictures), drawn with cairo: the field with its walls,
// obstacles, start, targets and the trajectory coloured by bbc; and the behaviour weights over
// time (the paper's Fig. 6). The field itself (floor, walls, obstacles, targets, the robot's
// body) is drawn by draw_field_layout and draw_robot, which psfc-fields shares.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>

#include "psfc/eval/field.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"

namespace psfc::tools {

/// Pixel sizes of the two pictures (tests check them).
inline constexpr int kFieldPictureWidth = 860;
inline constexpr int kFieldPictureHeight = 700;
inline constexpr int kWeightsPictureWidth = 960;
inline constexpr int kWeightsPictureHeight = 590;

struct Rgb {
  double r, g, b;
};

/// A picture being drawn, painted white.
class Canvas {
 public:
  Canvas(int width_px, int height_px);
  [[nodiscard]] cairo_t* cr() const noexcept { return context_.get(); }
  /// Throws std::runtime_error naming the file when cairo cannot write it.
  void write_png(const std::filesystem::path& png);

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context_;
};

/// Where a field lies on a picture: a square of side_px pixels, top-left corner at (left_px,
/// top_px), the field's longer side filling it, y up.
struct FieldView {
  FieldView(const eval::Field& field, double left, double top, double side);
  double left_px, top_px, side_px;
  double scale_px_per_m;
  [[nodiscard]] double px(double x_m) const noexcept { return left_px + x_m * scale_px_per_m; }
  [[nodiscard]] double py(double y_m) const noexcept { return top_px + side_px - y_m * scale_px_per_m; }
};

void colour(cairo_t* cr, const Rgb& c, double alpha = 1.0);
/// Sans-serif text with its baseline at (x, y); `right`: ending at x.
void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false, bool right = false);
/// printf of one number.
[[nodiscard]] std::string format(const char* f, double v);

/// `title` and the field's description above the view, the floor with a 1 m grid and axis
/// numbers, the obstacles filled, walls and outer walls as thick lines, each target with its
/// reach radius and its number.
void draw_field_layout(cairo_t* cr, const eval::Field& field, const FieldView& view, const std::string& title);
/// The robot's body (radius 0.20 m) at a pose, with a stroke along its heading.
void draw_robot(cairo_t* cr, const FieldView& view, const eval::Pose& pose, const Rgb& c);

/// The field, the trajectory coloured by bbc, and a legend; `title` on top. Throws
/// std::runtime_error naming the file when cairo cannot write it.
void draw_field_picture(const eval::Field& field, const eval::Recording& recording,
                        const eval::FitnessTerms& terms, const std::string& title,
                        const std::filesystem::path& png);

/// The four behaviour weights over time, one lane each, over a strip coloured by bbc.
void draw_weights_picture(const eval::Field& field, const eval::Recording& recording,
                          const std::string& title, const std::filesystem::path& png);

}  // namespace psfc::tools
