#pragma once
// The paper's figures of a run, from its series at the trace rows: the same figures whether
// the series come from the running simulation (PlotSink) or from a finished run's trace.csv
// (walksim plot DIR).
//   topview.png              Fig. 3 / 6: CoM (red; measured orange), CoP (black), the planned
//                            footsteps outlined and, in physics, the measured footprints filled
//   velocity.png             the CoM velocity and its reference, world frame
//   orientation.png          Fig. 5: yaw of the trunk and the feet
//   fig4-forward-speed.png   Fig. 4: forward CoM speed (trunk frame) against its reference
//   fig7-lateral-speed.png   Fig. 7: lateral CoM speed, its mean over each prediction horizon
//                            (grey) and its reference (blue)
//   cop-in-sole.png          the CoP along the stance sole over each single support ("heels
//                            to toes"), planned and measured
//   cop-measured.png         physics: the measured CoP against the planned one
//   push-recovery.png        physics, a run with a push: around the first push, seen from
//                            above, the footsteps the walker planned before it (grey), after it
//                            (outlined) and where they landed (filled), with the CoM and the DCM
//   push-recovery-dcm.png    the same push over time: the DCM and the CoP along the push's
//                            direction, planned and measured
#include <string>
#include <vector>

#include "telemetry/render/frame.h"

namespace telemetry {

// The rows of a run for its figures, in bounded memory: past kMaxRows every other row is
// dropped and then only every second, fourth, ... one is taken (a figure 1200 pixels wide shows
// no difference), the same way whether the rows come live or from a file.
struct RunSeries {
  static constexpr size_t kMaxRows = 20000;
  bool measured = false;
  std::vector<double> t, ref_vx, ref_vy, ref_wz, walk_vx, walk_vy, trunk_yaw, com_x, com_y, com_vx, com_vy, cop_x, cop_y;
  std::vector<double> foot_x[2], foot_y[2], foot_yaw[2];
  std::vector<int> phase;  // 0 double, 1 left, 2 right
  std::vector<double> meas_com_x, meas_com_y, meas_vx, meas_vy, meas_yaw, meas_cop_x, meas_cop_y;
  std::vector<double> next_x[2], next_y[2], next_yaw[2];  // the previewed footsteps (NaN: none)
  std::vector<int> next_left[2];
  void add(const FrameState& f);  // one trace row

 private:
  void halve();
  size_t stride_ = 1, seen_ = 0;
};

struct FigureParams {
  double foot_length = 0.22, foot_width = 0.14;
  double horizon = 1.6;  // N T [s]
  double omega = 0;      // the LIPM's sqrt(g / h) [1/s], for the DCM (0: no push figures)
  struct Push {
    double t;
    double dx, dy;  // the direction pushed, world frame (unit)
  };
  std::vector<Push> pushes;  // the run's pushes, in time order
};

// Writes every figure into `dir`; `title` names the run.
void drawFigures(const std::string& dir, const std::string& title, const RunSeries& s,
                 const std::vector<FrameStep>& steps, const FigureParams& p);

}  // namespace telemetry
