// psfc-sweep-plot SWEEP.csv OUT.png: how each weight c1..c4 moves the four terms of eq. 5.
// One row of panels per term (time, way, coll, wall), one column per weight: for each value of
// that weight in the grid, the mean over the other weights' values of the term of the
// optimised table. The panels of a row share the term's y axis, with round tick values, so a
// row compares the weights' effects on that term in its own units.
// Written for scripts/sweep.
//
// The CSV needs the columns c1, c2, c3, c4, time, way, coll, wall (any order, more allowed).

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"

namespace {

constexpr std::array<const char*, 4> kWeights = {"c1", "c2", "c3", "c4"};
constexpr std::array<const char*, 4> kTerms = {"time", "way", "coll", "wall"};
constexpr std::array<std::array<double, 3>, 4> kColours = {
    {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}}};

struct Row {
  std::array<double, 4> weights;
  std::array<double, 4> terms;
};

std::vector<Row> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(path + ": empty");
  std::vector<std::string> header;
  {
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) header.push_back(cell);
  }
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::invalid_argument(path + ": no column \"" + name + "\"");
    return static_cast<std::size_t>(it - header.begin());
  };
  std::array<std::size_t, 4> wc{}, tc{};
  for (std::size_t i = 0; i < 4; ++i) {
    wc[i] = column(kWeights[i]);
    tc[i] = column(kTerms[i]);
  }
  std::vector<Row> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (cells.size() < header.size()) throw std::invalid_argument(path + ":" + std::to_string(number) + ": too few columns");
    // The axes are sized from these values: inf or nan would leave them without a scale.
    auto finite = [&](std::size_t c) {
      const double v = std::stod(cells[c]);
      if (!std::isfinite(v)) {
        throw std::invalid_argument(path + ":" + std::to_string(number) + ": " + header[c] +
                                    ": expected a finite number, got " + cells[c]);
      }
      return v;
    };
    Row r{};
    for (std::size_t i = 0; i < 4; ++i) {
      r.weights[i] = finite(wc[i]);
      r.terms[i] = finite(tc[i]);
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw std::invalid_argument(path + ": no rows");
  return rows;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false, double align = 0.0) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);  // align: 0 left, 0.5 centred, 1 right
  cairo_show_text(cr, s.c_str());
}

constexpr double kCentre = 0.5, kRight = 1.0;

// Round tick values for an axis over [low, high]: steps of 1, 2 or 5 times a power of ten, at
// most 5 intervals, the axis widened to whole steps. Labels carry as many decimals as the step
// needs, so neighbouring ticks always read differently.
struct Ticks {
  double first = 0.0, step = 1.0;  // the axis runs from first to first + count·step
  int count = 1;                   // intervals
  int decimals = 0;
  [[nodiscard]] double value(int i) const { return first + i * step; }
  [[nodiscard]] double last() const { return value(count); }
};

Ticks nice_ticks(double low, double high) {
  if (!(high > low)) {  // a term that never changes: a small axis around it, not below 0 for a count
    const double half = low != 0.0 ? std::fabs(low) * 0.05 : 0.5;
    high = low + half;
    low = low >= 0.0 && low - half < 0.0 ? low : low - half;
  }
  constexpr int kMaxIntervals = 5;
  const int exponent = static_cast<int>(std::floor(std::log10((high - low) / kMaxIntervals)));
  Ticks t;
  for (int e = exponent;; ++e) {
    for (const int m : {1, 2, 5}) {
      const double step = m * std::pow(10.0, e);
      // The tolerance keeps a bound that is a multiple of the step up to rounding on its tick.
      const double k_low = std::floor(low / step + 1e-9), k_high = std::ceil(high / step - 1e-9);
      if (k_high - k_low <= kMaxIntervals) {
        t.step = step;
        t.first = k_low * step;
        t.count = std::max(1, static_cast<int>(k_high - k_low));
        t.decimals = std::max(0, -e);
        return t;
      }
    }
  }
}

std::string tick_label(double v, int decimals) {
  char label[32];
  std::snprintf(label, sizeof label, "%.*f", decimals, v + 0.0);  // + 0.0: −0 prints as 0
  return label;
}

void plot(const std::vector<Row>& rows, const std::string& title, const std::string& png) {
  // Per weight, per grid value of it: the sums of the four terms and the count of rows.
  std::array<std::map<double, std::array<double, 5>>, 4> means;
  for (const Row& r : rows) {
    for (std::size_t w = 0; w < 4; ++w) {
      auto& m = means[w][r.weights[w]];
      for (std::size_t t = 0; t < 4; ++t) m[t] += r.terms[t];
      m[4] += 1;
    }
  }
  // A term's axis covers its means in every panel, so a row's panels compare directly.
  std::array<Ticks, 4> axes;
  for (std::size_t t = 0; t < 4; ++t) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& panel : means) {
      for (const auto& [value, m] : panel) {
        low = std::min(low, m[t] / m[4]);
        high = std::max(high, m[t] / m[4]);
      }
    }
    axes[t] = nice_ticks(low, high);
  }

  const double pw = 200, ph = 120, row_gap = 34, column_gap = 66;  // panel size and spacing [px]
  const double left = 96, top = 88, inset = 8;  // inset: points stay off the panel's frame
  const int width = 1100;
  const int height = static_cast<int>(top + 4 * ph + 3 * row_gap + 46);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, 30, 28, title, 16, true);
  text(cr, 30, 48, "each point: the term's mean over the other weights' grid values; a row shares its term's axis", 11);

  for (std::size_t w = 0; w < 4; ++w) {
    const double px = left + static_cast<double>(w) * (pw + column_gap);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, px + pw / 2, top - 12, std::string("weight ") + kWeights[w], 13, true, kCentre);
    const auto& panel = means[w];
    const double lo = panel.begin()->first, hi = panel.rbegin()->first;
    auto x_of = [&](double v) {
      return panel.size() == 1 ? px + pw / 2 : px + 2 * inset + (pw - 4 * inset) * (v - lo) / (hi - lo);
    };
    for (std::size_t t = 0; t < 4; ++t) {
      const Ticks& axis = axes[t];
      const double py = top + static_cast<double>(t) * (ph + row_gap);
      auto y_of = [&](double v) { return py + ph - inset - (ph - 2 * inset) * (v - axis.first) / (axis.last() - axis.first); };
      cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
      cairo_rectangle(cr, px, py, pw, ph);
      cairo_fill(cr);
      // Y ticks: a grid line across the panel and the value left of the axis.
      for (int i = 0; i <= axis.count; ++i) {
        const double y = y_of(axis.value(i));
        cairo_set_source_rgb(cr, 0.86, 0.86, 0.86);
        cairo_set_line_width(cr, 1);
        cairo_move_to(cr, px, y);
        cairo_line_to(cr, px + pw, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
        cairo_move_to(cr, px - 4, y);
        cairo_line_to(cr, px, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
        text(cr, px - 7, y + 3.5, tick_label(axis.value(i), axis.decimals), 10, false, kRight);
      }
      // X ticks at the weight's grid values; a label that would run into the previous one is
      // left out (its tick mark stays).
      double previous_right = -std::numeric_limits<double>::infinity();
      for (const auto& [value, m] : panel) {
        const double x = x_of(value);
        cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
        cairo_move_to(cr, x, py + ph);
        cairo_line_to(cr, x, py + ph + 4);
        cairo_stroke(cr);
        char label[32];
        std::snprintf(label, sizeof label, "%g", value);
        cairo_set_font_size(cr, 10);
        cairo_text_extents_t e;
        cairo_text_extents(cr, label, &e);
        if (x - e.x_advance / 2 < previous_right + 2) continue;
        previous_right = x + e.x_advance / 2;
        cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
        text(cr, x, py + ph + 15, label, 10, false, kCentre);
      }
      cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
      cairo_set_line_width(cr, 1);
      cairo_rectangle(cr, px, py, pw, ph);
      cairo_stroke(cr);

      cairo_set_source_rgb(cr, kColours[t][0], kColours[t][1], kColours[t][2]);
      cairo_set_line_width(cr, 2.5);
      bool first = true;
      for (const auto& [value, m] : panel) {
        if (first) cairo_move_to(cr, x_of(value), y_of(m[t] / m[4]));
        else cairo_line_to(cr, x_of(value), y_of(m[t] / m[4]));
        first = false;
      }
      cairo_stroke(cr);
      for (const auto& [value, m] : panel) {
        cairo_arc(cr, x_of(value), y_of(m[t] / m[4]), 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
  }
  // Row labels: the term, in its colour, read bottom to top beside its axis.
  for (std::size_t t = 0; t < 4; ++t) {
    cairo_save(cr);
    cairo_translate(cr, 34, top + static_cast<double>(t) * (ph + row_gap) + ph / 2);
    cairo_rotate(cr, -M_PI / 2);
    cairo_set_source_rgb(cr, kColours[t][0], kColours[t][1], kColours[t][2]);
    text(cr, 0, 0, kTerms[t], 13, true, kCentre);
    cairo_restore(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, width / 2.0, height - 12, "weight value (grid of the sweep)", 11, false, kCentre);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  const cairo_status_t status = cairo_surface_write_to_png(surface, png.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(png + ": cairo could not write the PNG");
}

}  // namespace

constexpr const char* kUsage = "usage: psfc-sweep-plot SWEEP.csv OUT.png [--title TEXT]";

int main(int argc, char** argv) {
  CLI::App app{"psfc-sweep-plot: how each weight c1..c4 moves the four terms (scripts/sweep)"};
  std::string csv, png, title = "weight sweep";
  app.add_option("csv", csv, "sweep CSV with columns c1,c2,c3,c4,time,way,coll,wall")->required()->check(CLI::ExistingFile);
  app.add_option("png", png, "PNG to write")->required();
  app.add_option("--title", title, "title line");
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-sweep-plot", kUsage)) return *status;
  return psfc::tools::run_tool("psfc-sweep-plot", kUsage, csv, [&] {
    plot(read_csv(csv), title, png);
    return 0;
  });
}
