#pragma once
// The tick record: what one control tick was -- the walker's plan, the measured robot, the
// servo's IK, the phase, the timings -- as one typed snapshot. The simulation keeps it
// (Simulation::record()); every sink that writes or draws a tick reads it, and a finished
// run's files give it back (telemetry/frame_reader.h).
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/mpc/types.h"

namespace walksim {

class Simulation;

struct FrameFoot {
  double x = 0, y = 0, z = 0, yaw = 0;
  bool contact = true;
};

// What a visual servo knew on a tick (app/visual_servo.h), for the trace; inactive when no
// servo drives the run.
struct ServoRecord {
  bool active = false;               // a servo is the run's command source
  bool visible = false;              // the marker found in the last frame the servo was handed
  bool reached = false;              // the goal reached (within tolerance): it commands a stop
  Eigen::Vector3d error{0, 0, 0};    // the goal's estimated error, feet frame [m, m, rad]
  Eigen::Vector3d command{0, 0, 0};  // the servo law's output (vx, vy, wz), before its ramp
};

struct FrameStep {  // a footstep on the ground
  bool left = true;
  double t_touchdown = 0;
  double x = 0, y = 0, yaw = 0;
  bool measured = false;  // physics: where the sole really landed
  double meas_x = 0, meas_y = 0, meas_yaw = 0;
};

// One tick as trace.csv has it (telemetry/trace_schema.h: the columns, written and read back
// exactly), and what its video frame and figures show of it: the running simulation's
// (Simulation::record()) or a finished run's, read back from its files
// (telemetry/frame_reader.h), the same values either way.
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
  // the state estimator's (physics), its errors against the truth, and whether the controller
  // and the walker took the truth instead
  Eigen::Vector3d est_com{0, 0, 0}, est_base_rpy{0, 0, 0};
  Eigen::Vector2d est_com_vel{0, 0};
  double est_com_error = 0, est_com_vel_error = 0, est_tilt_error = 0;
  bool state_truth = false;
  double com_correction = 0;  // how far the MPC moved its CoM to the robot's at the last sample [m]
  Eigen::Vector3d ik_com_offset{0, 0, 0};  // the IK's CoM target less the plan's (com): the DCM
                                           // stabiliser's offset and rise, a re-plan's glide [m]
  Eigen::Vector3d est_push{0, 0, 0};       // the push the estimator measured, world frame [N]
  ServoRecord servo;          // the command source's servo, if one drives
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

// The record of sim's last tick, into f (its vectors reused: no allocation once sized).
void fillRecord(const Simulation& sim, FrameState& f);
// Appends the footsteps landed since the last call.
void stepsOf(const Simulation& sim, std::vector<FrameStep>& steps);

}  // namespace walksim
