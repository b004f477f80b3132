// psfc-sweep-plot SWEEP.csv OUT.png: how each weight c1..c4 moves the four terms of eq. 5.
// One panel per weight: for each value of that weight in the grid, the mean over the other
// weights' values of each term (time, way, coll, wall) of the optimised table, scaled to the
// term's range over the whole sweep (bottom = its lowest mean, top = its highest; the legend
// gives the range) so the four share one axis and show which way each weight pushes them.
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
    Row r{};
    for (std::size_t i = 0; i < 4; ++i) {
      r.weights[i] = std::stod(cells[wc[i]]);
      r.terms[i] = std::stod(cells[tc[i]]);
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw std::invalid_argument(path + ": no rows");
  return rows;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false, bool centre = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  if (centre) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    x -= e.x_advance / 2;
  }
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void plot(const std::vector<Row>& rows, const std::string& title, const std::string& png) {
  const int width = 1100, height = 360;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, 30, 28, title, 16, true);

  // Largest mean per term over all panels, for the normalisation.
  std::array<std::map<double, std::array<double, 5>>, 4> means;  // weight -> 4 sums + count
  for (const Row& r : rows) {
    for (std::size_t w = 0; w < 4; ++w) {
      auto& m = means[w][r.weights[w]];
      for (std::size_t t = 0; t < 4; ++t) m[t] += r.terms[t];
      m[4] += 1;
    }
  }
  std::array<double, 4> low{}, top{};
  low.fill(std::numeric_limits<double>::infinity());
  top.fill(-std::numeric_limits<double>::infinity());
  for (const auto& panel : means) {
    for (const auto& [value, m] : panel) {
      for (std::size_t t = 0; t < 4; ++t) {
        low[t] = std::min(low[t], m[t] / m[4]);
        top[t] = std::max(top[t], m[t] / m[4]);
      }
    }
  }
  // A term that never changes is drawn at mid height.
  auto scaled = [&](std::size_t t, double mean) { return top[t] > low[t] ? (mean - low[t]) / (top[t] - low[t]) : 0.5; };
  const double pw = 240, ph = 220, py = 60;
  for (std::size_t w = 0; w < 4; ++w) {
    const double px = 50 + static_cast<double>(w) * (pw + 25);
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
    cairo_rectangle(cr, px, py, pw, ph);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, px, py, pw, ph);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, px + pw / 2, py + ph + 36, std::string("weight ") + kWeights[w], 13, true, true);
    const auto& panel = means[w];
    const double lo = panel.begin()->first, hi = panel.rbegin()->first;
    auto x_of = [&](double v) { return panel.size() == 1 ? px + pw / 2 : px + 12 + (pw - 24) * (v - lo) / (hi - lo); };
    for (const auto& [value, m] : panel) {
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      char label[32];
      std::snprintf(label, sizeof label, "%g", value);
      text(cr, x_of(value), py + ph + 16, label, 10, false, true);
    }
    for (std::size_t t = 0; t < 4; ++t) {
      cairo_set_source_rgb(cr, kColours[t][0], kColours[t][1], kColours[t][2]);
      cairo_set_line_width(cr, 2.5);
      bool first = true;
      for (const auto& [value, m] : panel) {
        const double y = py + ph - 10 - (ph - 20) * scaled(t, m[t] / m[4]);
        if (first) cairo_move_to(cr, x_of(value), y);
        else cairo_line_to(cr, x_of(value), y);
        first = false;
      }
      cairo_stroke(cr);
      for (const auto& [value, m] : panel) {
        const double y = py + ph - 10 - (ph - 20) * scaled(t, m[t] / m[4]);
        cairo_arc(cr, x_of(value), y, 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
  }
  // Legend: each term with the largest mean it is normalised by.
  double lx = 50;
  for (std::size_t t = 0; t < 4; ++t) {
    cairo_set_source_rgb(cr, kColours[t][0], kColours[t][1], kColours[t][2]);
    cairo_rectangle(cr, lx, height - 24, 16, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    char label[64];
    std::snprintf(label, sizeof label, "%s %.4g .. %.4g", kTerms[t], low[t], top[t]);
    text(cr, lx + 22, height - 15, label, 11);
    lx += 190;
  }
  text(cr, 30, 48, "each term: its mean over the other weights' grid values, scaled to its range over the sweep (legend)", 11);
  cairo_save(cr);
  cairo_translate(cr, 30, py + ph / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, "low  \u2192  high", 11, false, true);
  cairo_restore(cr);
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
