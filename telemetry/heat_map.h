#pragma once
// A heat map as PNG (OpenCV, headless): a value over the cells of two axes, with a colour bar
// and labelled axes; `walksim plot-sweep` draws a sweep's results with it.
#include <array>
#include <string>
#include <vector>

namespace telemetry {

struct HeatMap {
  std::string title, xlabel, ylabel, value_label;
  std::vector<std::string> xs, ys;  // the cells' labels, left to right and bottom to top
  std::vector<double> values;       // ys.size() rows of xs.size(), the bottom row first; NaN: no data
};

// Where the cells lie in a picture of that size (the same for the drawing and for a test).
struct HeatMapLayout {
  int left = 0, top = 0, cell_w = 0, cell_h = 0, nx = 0, ny = 0;
  int bar_left = 0, bar_top = 0, bar_w = 0, bar_h = 0;  // the colour bar, its top the largest value
  // Cell (i, j)'s top-left corner: column i from the left, row j from the bottom.
  int x(int i) const { return left + i * cell_w; }
  int y(int j) const { return top + (ny - 1 - j) * cell_h; }
};
HeatMapLayout heatMapLayout(const HeatMap& m, int width, int height);

// The colour (blue, green, red) of u in [0, 1]: viridis, dark blue (0) to yellow (1).
std::array<unsigned char, 3> heatColour(double u);
// The grey of a cell without data.
constexpr unsigned char kNoDataGrey = 200;

// Draws it; the colour scale spans the finite values (one value: the middle colour). Throws
// std::runtime_error when the file cannot be written.
void plotHeatMap(const std::string& path, const HeatMap& m, int width = 1000, int height = 700);

}  // namespace telemetry
