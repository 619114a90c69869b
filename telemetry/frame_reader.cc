#include "telemetry/frame_reader.h"

namespace telemetry {

std::vector<FrameStep> readSteps(const CsvTable& t) {
  std::vector<FrameStep> steps;
  const bool measured = t.has("meas_x");
  for (size_t r = 0; r < t.rows(); ++r) {
    FrameStep s;
    s.left = t.text(r, t.column("foot")) == "left";
    s.t_touchdown = t.number(r, t.column("t_touchdown"));
    s.x = t.number(r, t.column("x"));
    s.y = t.number(r, t.column("y"));
    s.yaw = t.number(r, t.column("yaw"));
    if (measured) {
      s.measured = true;
      s.meas_x = t.number(r, t.column("meas_x"));
      s.meas_y = t.number(r, t.column("meas_y"));
      s.meas_yaw = t.number(r, t.column("meas_yaw"));
    }
    steps.push_back(s);
  }
  return steps;
}

}  // namespace telemetry
