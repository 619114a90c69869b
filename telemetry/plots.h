#pragma once
// The paper's figures as PNG, drawn headlessly with OpenCV.
#include <string>
#include <vector>

namespace telemetry {

struct Series {
  std::vector<double> x, y;
  unsigned char b = 0, g = 0, r = 0;  // colour
  std::string label;
  int thickness = 2;
};

struct FootRect {
  double x, y, yaw;
  bool left;
  bool filled = false;  // a measured footprint, filled pale under the planned outlines
  bool faded = false;   // an outline thin and grey: a plan that another replaced
};

// A line chart: series over a shared x axis.
void plotLines(const std::string& path, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::vector<Series>& series, int width = 1200, int height = 500);

// Paper Fig. 3 / 6: the ground seen from above, equal scales: footsteps as soles, the CoM
// (red) and the CoP (black).
void plotTopView(const std::string& path, const std::string& title, const std::vector<Series>& series,
                 const std::vector<FootRect>& feet, double foot_length, double foot_width, int width = 1200);

}  // namespace telemetry
