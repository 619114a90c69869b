#pragma once
// Every parameter of the pattern generator, with the defaults of an HRP-2-class robot
// (paper §VII and its reference implementation). YAML overrides any field (app/config).
#include <cmath>
#include <stdexcept>
#include <string>

#include "walker/mpc/input_error.h"
#include "walker/mpc/types.h"

namespace walker {

struct WalkerParams {
  // timing
  double control_dt = 0.001;       // control / interpolation period [s]
  double T = 0.1;                  // MPC sampling period tau (paper §II-C) [s]
  int N = 16;                      // preview samples (N*T = 1.6 s = two steps)
  double step_period = 0.8;        // one step: single + double support [s]
  double double_support = 0.1;     // double support at the end of each step [s], a multiple of T
  double ds_to_ss_delay = 0.4;     // standing double support ends this long after a reference arrives [s]
  int sl = 2;                      // steps made before stopping once the references vanish (paper §VI)
  Foot first_swing = Foot::Right;  // the foot that lifts first when walking starts

  // model (constant-height LIPM, eq. 7-12)
  double com_height = 0.814;  // CoM height above the ground [m]
  double g = kStandardGravity;  // gravity [m/s^2]: the physics' too

  // translation QP weights, eq. (15)
  double alpha = 1.0;     // instantaneous velocity tracking
  double beta = 50.0;    // mean velocity over two steps, eq. (16); outweighs the swaying instantaneous term
  double gamma = 1e-4;    // CoP centring on the feet
  double gamma_double = 0.1;   // CoP centring in double support (brings a standing CoM between the feet)
  double epsilon = 1e-5;  // CoM jerk
  double com_centring = 30.0;  // CoM to the feet's middle in the double support of a stop (ours)

  // orientation preview weights, eq. (27)-(28)
  double alpha_yaw = 1.0;     // trunk yaw-rate tracking
  double beta_yaw = 1.0;      // trunk mean yaw rate over two steps
  double gamma_yaw = 1e-2;    // feet yaw following the trunk, eq. (28)
  double epsilon_yaw = 1e-6;  // yaw jerk of trunk and feet (small: else the feet lag and the trunk with them)

  // orientation limits, eq. (30)-(33)
  double feet_angle_max = 0.35;         // |yaw_R - yaw_L|, eq. (30) [rad]
  double foot_trunk_angle_out = 0.785;  // foot turned outward from the trunk, eq. (31) [rad] (hip yaw +45 deg)
  double foot_trunk_angle_in = 0.524;   // foot turned inward from the trunk, eq. (31) [rad] (hip yaw -30 deg)
  double foot_trunk_rate_max = 1.5;     // |d/dt (yaw_foot - yaw_trunk)|, eq. (32) [rad/s]
  double foot_trunk_acc_max = 10.0;     // |d2/dt2 (yaw_foot - yaw_trunk)|, eq. (33) [rad/s^2]

  // feet geometry
  double foot_length = 0.22;     // sole length [m]
  double foot_width = 0.14;      // sole width [m]
  double cop_margin = 0.04;      // CoP kept this far inside the sole (security margin) [m]
  double feet_distance = 0.2;    // lateral distance between feet centres when side by side [m]
  double swing_height = 0.05;    // apex of the swing foot above the ground [m]
  double swing_freeze = 0.1;     // the landing point is frozen this long before touch-down [s]
  double swing_vmax_x = 1.0;     // max Cartesian speed of the swing foot along x, eq. (36) [m/s]
  double swing_vmax_y = 1.0;     // max Cartesian speed of the swing foot along y, eq. (36) [m/s]

  // foot-placement polygon (paper Fig. 1): right foot landing relative to a left support,
  // in the support foot's frame; mirrored in y for the left foot.
  Eigen::Matrix<double, 5, 1> placement_x = (Eigen::Matrix<double, 5, 1>() << -0.28, -0.2, 0.0, 0.2, 0.28).finished();
  Eigen::Matrix<double, 5, 1> placement_y = (Eigen::Matrix<double, 5, 1>() << -0.2, -0.3, -0.4, -0.3, -0.2).finished();

  // capturability at the horizon's end (not in the paper): the divergent component of
  // motion c + dc/omega at t_{i+N} stays in the last support polygon
  bool terminal_dcm = true;

  // how fast the walking reference may change (ours): it follows the saturated command at
  // most this fast, so that a reversal is a deceleration the legs can follow, not a jump
  // (commands flipping every 50 ms between full speed forward and back: 26 of 100 physics
  // sessions fell unramped, 1 at 1 m/s^2, none at 0.5 -- the keyboard's own ramp)
  double ref_accel = 0.5;      // of (vx, vy) [m/s^2]; 0: at once
  double ref_yaw_accel = 1.0;  // of wz [rad/s^2]; 0: at once
  // the mean-velocity loop (ours, walker/mpc/mean_velocity.h): the reference planned for corrected
  // by the integral of the mean CoM velocity's shortfall over each gait period
  double mean_velocity_gain = 0.5;            // [1/s], forward; 0: off (the paper's QP alone)
  double mean_velocity_gain_y = 0.25;         // [1/s], sideways: the lateral response overshoots at more
  double mean_velocity_correction_max = 0.05; // [m/s] per axis
  // the measured state in the MPC (ours; PatternGenerator::setMeasuredCom): at each sample the
  // plan's CoM moves to the measured one by what its DCM error exceeds this band [m]; within
  // it the plan keeps its own prediction (the stabiliser takes small errors)
  double com_feedback_band = 0.1;
  // the step timing that adapts (ours; the paper's steps keep their durations): fed the measured
  // CoM, when its DCM lies beyond the stance sole by more than early_touchdown_margin and away
  // from the plan's by more than early_touchdown_dcm_error, no step landing when planned can
  // catch it (the DCM diverges as e^(omega t), (7)-(8)), so a swing in the air for
  // early_touchdown_after at least lands early_touchdown_lead later, where the QP puts it
  // (on the push map at 5 cm rather than 10 the estimate fell at 12.5 N s: the swing thrown down)
  bool early_touchdown = true;
  double early_touchdown_margin = 0.1;     // [m]
  double early_touchdown_dcm_error = 0.1;  // [m]
  double early_touchdown_after = 0.3;      // [s]
  double early_touchdown_lead = 0.2;       // [s], a multiple of T
  // and the other way (ours): fed the measured CoM, when at the end of a step its DCM lies more
  // than late_liftoff_margin beyond the sole that would carry the robot alone (a push toward the
  // stance side tips the robot over its stance sole's outer edge: lifting the foot under the CoM
  // drops it), the double support lasts late_liftoff_hold longer, the plan's CoP anywhere
  // between both soles meanwhile, so that the CoM comes over before the foot lifts
  // (10-30 N s of the push map, the sum of 24 thresholds on the truth: 632.5 at 8 cm, 630 at
  // 5 and 10 cm, 615 at 3 cm; a hold of 0.3 or 0.5 s the same, 1 s 622.5)
  bool late_liftoff = true;
  double late_liftoff_margin = 0.08;  // [m]
  double late_liftoff_hold = 0.5;     // [s], a positive multiple of T

  // solver
  int qp_max_iter = 200;  // active-set iterations before giving up

  // integer counts derived from the periods (validated by validate()).
  // the LIPM's natural frequency sqrt(g / h) (eq. (7)-(8)'s cart-table) [1/s]
  double omega() const { return std::sqrt(g / com_height); }
  int ticksPerSample() const { return static_cast<int>(std::lround(T / control_dt)); }
  int samplesPerStep() const { return static_cast<int>(std::lround(step_period / T)); }
  int dsSamples() const { return static_cast<int>(std::lround(double_support / T)); }
  int dsToSsSamples() const { return static_cast<int>(std::lround(ds_to_ss_delay / T)); }
  int earlyAfterSamples() const { return static_cast<int>(std::lround(early_touchdown_after / T)); }
  int earlyLeadSamples() const { return static_cast<int>(std::lround(early_touchdown_lead / T)); }
  int lateHoldSamples() const { return static_cast<int>(std::lround(late_liftoff_hold / T)); }
};

void validate(const WalkerParams& p);  // throws ParamError

}  // namespace walker
