#pragma once
// What one video frame shows, whether it comes from the running simulation or from a finished
// run's files (trace.csv, footsteps.csv, timings.csv): the same values either way, so that a
// re-rendered run gives the live run's frames.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/mpc/types.h"

namespace telemetry {

struct FrameFoot {
  double x = 0, y = 0, z = 0, yaw = 0;
  bool contact = true;
};

struct FrameStep {  // a footstep on the ground
  bool left = true;
  double t_touchdown = 0;
  double x = 0, y = 0, yaw = 0;
  bool measured = false;  // physics: where the sole really landed
  double meas_x = 0, meas_y = 0, meas_yaw = 0;
};

// One tick as trace.csv has it (telemetry/trace_schema.h: the columns, written and read back
// exactly), and what its video frame and figures show of it: filled from the running
// simulation (sim_frames.h) or from a finished run's files (frame_reader.h), the same values
// either way.
struct FrameState {
  double t = 0;
  walker::Phase phase = walker::Phase::Double;         // the feet on the ground
  Eigen::Vector3d ref{0, 0, 0};                       // vx, vy (trunk frame), wz
  Eigen::Vector3d walk{0, 0, 0};                      // the reference as the MPC followed it (ramped)
  bool short_x = false, short_y = false;              // the command not reached on average on vx / vy
  Eigen::Vector3d com{0, 0, 0};                       // planned
  Eigen::Vector2d com_vel{0, 0}, com_acc{0, 0}, cop{0, 0};  // planned, world frame
  double trunk_yaw = 0, trunk_rate = 0;
  FrameFoot foot[2];                                  // planned soles
  int qp_iters = 0, qp_active = 0, yaw_qp_iters = 0;
  std::string qp_status = "optimal", yaw_qp_status = "optimal";
  // the MPC's next previewed footsteps (at most two)
  int next_count = 0;
  FrameStep next[2];
  // the measured robot (physics)
  bool measured = false;
  Eigen::Vector3d meas_com{0, 0, 0};
  Eigen::Vector2d meas_cop{0, 0}, meas_com_vel{0, 0};
  double contact_fz[2] = {0, 0};                      // the soles' normal forces [N]
  double meas_trunk_roll = 0, meas_trunk_pitch = 0, meas_trunk_yaw = 0;
  Eigen::Vector4d meas_sole[2] = {Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};  // x, y, z, yaw
  double ik_residual = 0;
  bool fallen = false;
  Eigen::Vector3d base_pos{0, 0, 0};
  Eigen::Quaterniond base_q = Eigen::Quaterniond::Identity();  // as traced (w, x, y, z)
  Eigen::VectorXd q;
  // timings of the last MPC sample (timings.csv; NaN where unknown)
  double qp_us = NAN, realtime_factor = NAN;

  // base_pos and base_q as a pose
  Eigen::Isometry3d base() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = base_q.toRotationMatrix();
    T.translation() = base_pos;
    return T;
  }
};

// The past of the run that a frame draws: one entry per trace row so far.
struct FrameHistory {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> com, meas_com, cop, meas_cop;  // meas_*: empty, or parallel to t
  // Bounded whatever the run's length: past kMax points the older ones are thinned to every
  // second (the top view's path keeps its shape), the last kRecent (the CoP trail) kept whole.
  static constexpr size_t kMax = 20000, kRecent = 2000;
  void add(const FrameState& f) {
    t.push_back(f.t);
    com.push_back(f.com.head<2>());
    cop.push_back(f.cop);
    if (f.measured) {
      meas_com.push_back(f.meas_com.head<2>());
      meas_cop.push_back(f.meas_cop);
    }
    if (t.size() > kMax) thin();
  }

 private:
  template <class V>
  void thin(V& v, size_t older) {
    if (v.size() != t.size()) return;
    size_t w = 0;
    for (size_t r = 0; r < older; r += 2) v[w++] = v[r];
    for (size_t r = older; r < v.size(); ++r) v[w++] = v[r];
    v.resize(w);
  }
  void thin() {
    const size_t older = t.size() - kRecent;
    thin(com, older);
    thin(cop, older);
    thin(meas_com, older);
    thin(meas_cop, older);
    thin(t, older);  // last: the others compare their size with it
  }
};

}  // namespace telemetry
