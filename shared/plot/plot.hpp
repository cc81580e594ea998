// Line plots rendered to PNG with OpenCV: loss curves, trajectories, error norms, and bar charts with error
// bars. Small on purpose: panels of x/y series with axes, ticks, grid, legend and title; log-y and
// equal-aspect panels; labelled x ticks for categories.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ildvs::plot {

struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

// A qualitative palette (Tableau 10); series without a colour take the next one.
Color palette(std::size_t index);

struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x;
  std::vector<double> y;  // non-finite points break the line
  std::optional<Color> color;
  bool dashed = false;
  int thickness = 2;
  // Bars: when positive, every point is a filled bar this wide (x units) from 0 to y, not a line vertex.
  double bar_width = 0.0;
  // Error bars: ± these half-widths around each y (empty: none; non-finite entries are skipped).
  std::vector<double> y_error = {};
};

struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  bool log_y = false;           // non-positive values are dropped
  bool equal_aspect = false;    // one unit is the same length on both axes (top and side views)
  std::vector<double> y_lines;  // horizontal reference lines (thresholds)
  // Category labels at x positions, in place of numeric x ticks (bar charts).
  std::vector<std::pair<double, std::string>> x_ticks = {};
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int columns = 1;
  int panel_width = 640;
  int panel_height = 400;
};

// Renders the figure and writes it as PNG. Throws std::runtime_error naming the path when it cannot be
// written.
void save_png(const Figure& figure, const std::string& path);

}  // namespace ildvs::plot
