#pragma once
// Frames read back from a finished run's files: each trace.csv row as the FrameState the live
// run had at that tick (the numbers read back exactly), footsteps.csv as its footsteps.
#include <vector>

#include "telemetry/render/frame.h"
#include "telemetry/trace_reader.h"
#include "walker/robot_model.h"

namespace telemetry {

std::vector<FrameStep> readSteps(const CsvTable& footsteps);

// A trace's columns, found once. model: the robot's, for its joints' q_ columns (null: the
// frames have no joint positions, as open loop).
class TraceFrames {
 public:
  TraceFrames(const CsvTable& trace, const walker::RobotModel* model);
  void read(size_t row, FrameState& f) const;

 private:
  const CsvTable& c_;
  int t, phase, ref[3], walk[3] = {-1, -1, -1}, short_v[2] = {-1, -1}, com[3], com_v[2], cop[2], yaw, foot[2][4], contact[2], iters, status;
  int next[2][4] = {{-1, -1, -1, -1}, {-1, -1, -1, -1}};
  bool measured;
  int meas_com[3], meas_cop[2], meas_v[2], meas_yaw, fallen, base[7];
  std::vector<int> q;
};

}  // namespace telemetry
