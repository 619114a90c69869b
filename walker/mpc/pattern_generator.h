#pragma once
// The walker: every T the support FSM (§VI), the orientation preview (§IV) and the
// translation QP (§III, §V); every control tick the exact interpolation of the
// piecewise-constant jerk and the swing-foot trajectories. Open loop: each sample starts
// from the state the previous one predicted (a closed-loop scheme may reset it).
#include <limits>
#include <string>
#include <vector>

#include "walker/mpc/cop_constraints.h"
#include "walker/mpc/foot_placement.h"
#include "walker/mpc/jerk_integration.h"
#include "walker/mpc/mean_velocity.h"
#include "walker/mpc/orientation_preview.h"
#include "walker/mpc/params.h"
#include "walker/mpc/preview.h"
#include "walker/mpc/reference_limits.h"
#include "walker/mpc/support_fsm.h"
#include "walker/mpc/swing_trajectory.h"
#include "walker/mpc/translation_qp.h"
#include "walker/mpc/types.h"

namespace walker {

struct FootReference {
  double x = 0, y = 0, z = 0, yaw = 0;
  bool contact = true;
};

// What the walker asks of the robot at one control tick.
struct WalkingReference {
  int64_t tick = 0;
  double t = 0.0;
  Eigen::Vector3d com{0, 0, 0}, com_vel{0, 0, 0}, com_acc{0, 0, 0};
  double trunk_yaw = 0.0, trunk_rate = 0.0;
  FootReference foot[2];
  Eigen::Vector2d cop{0, 0};  // planned CoP, eq. (7)-(8)
  // "double", "left" or "right": the foot or feet on the ground
  Phase phase = Phase::Double;
  // this tick's sample moved the plan's CoM to the measured one (setMeasuredCom): the CoM
  // jumps here, and a follower should glide to it rather than kick the robot
  bool replanned = false;

  // How far the planned CoP lies outside the soles on the ground (<= 0 inside).
  double copOutside(const CopPolygons& cop) const {
    const FootPose feet[2] = {{foot[0].x, foot[0].y, foot[0].yaw}, {foot[1].x, foot[1].y, foot[1].yaw}};
    const bool contact[2] = {foot[0].contact, foot[1].contact};
    return outsideSupport(cop.single, feet, contact, this->cop);
  }
};

// One landed footstep (footsteps.csv).
struct Footstep {
  int index = 0;
  Foot foot = Foot::Left;
  double t_liftoff = -1.0;  // < 0: an initial stance
  double t_touchdown = 0.0;
  double x = 0, y = 0, yaw = 0;
};

// Statistics of the last MPC sample.
struct MpcSample {
  int64_t sample = 0;
  QpStatus status = QpStatus::Optimal;  // translation QP
  int iterations = 0, active = 0;
  QpStatus yaw_status = QpStatus::Optimal;
  int yaw_iterations = 0, yaw_relaxed = 0;
  bool fallback = false;  // the translation QP failed and the previous plan was kept
  bool saturated = false; // the command was beyond referenceLimits() and planned for saturated
  // the mean-velocity loop wanted more than its bound or the limits allow on vx / vy: the mean
  // over whole gait periods falls short of the (saturated) command on that axis
  bool short_x = false, short_y = false;
  bool walking = false;   // a reference to follow (the walking one or the command not zero): no stop
  // how far the measured CoM moved the plan's at this sample (setMeasuredCom), in DCM terms [m]
  double com_correction = 0.0;
};

// Something out of the ordinary (a QP failure and its fallback).
struct WalkerEvent {
  double t;
  std::string what;
};

// Where the robot stands when the walker starts: at rest, feet flat.
struct StartPose {
  Eigen::Vector2d com{0, 0};
  FootPose feet[2] = {{0.0, 0.1, 0.0}, {0.0, -0.1, 0.0}};
};

class PatternGenerator {
 public:
  // Both feet side by side around the origin (feet_distance apart), the CoM above their
  // middle, at rest.
  explicit PatternGenerator(const WalkerParams& p);
  // From a given stance (a simulated robot's): the feet must stand side by side.
  PatternGenerator(const WalkerParams& p, const StartPose& start);
  // Its parts hold references to its model: it cannot be copied or moved.
  PatternGenerator(const PatternGenerator&) = delete;
  PatternGenerator& operator=(const PatternGenerator&) = delete;

  // The velocity reference from the next tick on, in the trunk frame. The MPC plans for it
  // saturated to referenceLimits() and reached under its acceleration limits, one step each
  // sample (walkingCommand()); a non-finite one is refused (std::invalid_argument).
  void setCommand(const VelocityCommand& c);
  // Closes the loop on the feet (a simulated or real robot): at the next MPC sample the sole
  // of `f`, if it is on the ground, is where this measured pose says, so that the steps after
  // it are planned from where it landed. Ignored while f is in the air.
  void setMeasuredFoot(Foot f, const FootPose& measured) {
    measured_[static_cast<int>(f)] = measured;
    have_measured_[static_cast<int>(f)] = true;
  }
  // Closes the loop on the CoM (ours; the paper's MPC starts each sample from the state the
  // last one predicted): at the next sample the plan's CoM state (x, y and their rates) moves
  // toward this measured one by what the DCM error (c + dc/omega) exceeds com_feedback_band, so
  // that within the band the plan goes on as predicted and beyond it the QP plans the CoM and
  // the footsteps from where the robot is: a push moves the next steps.
  void setMeasuredCom(const Eigen::Vector2d& com, const Eigen::Vector2d& com_vel) {
    measured_com_ = com;
    measured_com_vel_ = com_vel;
    have_measured_com_ = true;
  }
  const VelocityCommand& command() const { return cmd_; }  // as asked
  const VelocityCommand& saturatedCommand() const { return aim_; }  // within referenceLimits()
  // as planned for at the last sample: the saturated command, approached at most as fast as
  // ref_accel and ref_yaw_accel allow
  const VelocityCommand& walkingCommand() const { return walk_; }
  bool saturated() const { return aim_.vx != cmd_.vx || aim_.vy != cmd_.vy || aim_.wz != cmd_.wz; }
  const ReferenceLimits& referenceLimits() const { return limits_; }
  // What the mean-velocity loop added to walkingCommand()'s (vx, vy) at the last sample: the
  // QP planned for their sum (walker/mpc/mean_velocity.h).
  const Eigen::Vector2d& meanVelocityCorrection() const { return mean_loop_.correction(); }
  // What the translation QP planned for at the last sample: walkingCommand() with that correction.
  VelocityCommand plannedCommand() const {
    return {walk_.vx + mean_loop_.correction().x(), walk_.vy + mean_loop_.correction().y(), walk_.wz};
  }
  const MeanVelocityLoop& meanVelocityLoop() const { return mean_loop_; }

  // Advance one control tick and return the reference for the new tick's time; the first
  // call returns t = 0.
  const WalkingReference& tick();

  const WalkingReference& reference() const { return ref_; }
  const MpcSample& lastSample() const { return stats_; }
  const std::vector<Footstep>& footsteps() const { return footsteps_; }
  // The first kMaxEvents events; those past it are only counted.
  const std::vector<WalkerEvent>& events() const { return events_; }
  int64_t eventsDropped() const { return events_dropped_; }
  // MPC samples whose translation QP had no solution (the previous plan was followed).
  int64_t qpFailures() const { return qp_failures_; }
  static constexpr size_t kMaxEvents = 1000;
  const SupportState& support() const { return support_; }
  // The footsteps the last MPC sample previewed (F-bar, eq. 13), in order, and their feet.
  const std::vector<FootPose>& previewedSteps() const { return sol_.steps; }
  const std::vector<Foot>& previewedFeet() const { return preview_.step_foot; }
  const Preview& preview() const { return preview_; }
  const OrientationPlan& orientation() const { return yaw_; }
  const TranslationQp& translation() const { return tqp_; }
  const OrientationPreview& orientationQp() const { return oqp_; }
  const CopPolygons& copPolygons() const { return cop_; }
  const FootPlacement& placement() const { return place_; }
  const WalkerParams& params() const { return p_; }
  const JerkIntegration& matrices() const { return m_; }
  // The CoM state (position, velocity, acceleration) at the last sample, per axis.
  const Eigen::Vector3d& comState(int axis) const { return c_[axis]; }
  // Wall time of the last translation QP solve [us] (diagnostics only; never traced).
  double lastQpMicroseconds() const { return qp_us_; }

 private:
  void runMpc(int64_t i);
  // the parts of runMpc, in their order
  void liftOff(int64_t now);
  TranslationInput translationInput(int64_t i, int64_t now, bool reference, const Eigen::Vector3d& sx,
                                    const Eigen::Vector3d& sy);
  void recordStats(int64_t i, bool reference);
  void followSolution(int64_t now);
  void reaimSwing(const TranslationInput& in, int64_t now, const Eigen::Vector3d& sx, const Eigen::Vector3d& sy);
  void prepareStart();
  double takeMeasuredCom();
  double measuredComError(Eigen::Vector2d& ep, Eigen::Vector2d& ev) const;
  void landEarlyIfPushed(int64_t i, int64_t now);
  void liftLateIfPushed(int64_t i, int64_t now);
  double measuredDcmBeyond(Foot f) const;
  Eigen::Vector3d swingZ(int64_t n) const;
  int64_t touchTick() const { return support_.touch * tps_; }  // the swing's touch-down, a sample instant
  void interpolate(int64_t n);
  FootPose stanceBeside(Foot stance) const;
  void event(double t, std::string what);

  const WalkerParams p_;
  const JerkIntegration m_;
  const SupportFsm fsm_;
  const CopPolygons cop_;
  const FootPlacement place_;
  const ReferenceLimits limits_;
  OrientationPreview oqp_;
  TranslationQp tqp_;
  MeanVelocityLoop mean_loop_;

  VelocityCommand cmd_, aim_, walk_;  // as asked, saturated, and as followed at the last sample
  int64_t n_ = 0;  // next tick to produce
  int tps_;        // ticks per sample
  SupportState support_;
  Preview preview_;
  OrientationPlan yaw_;
  TranslationSolution sol_;
  MpcSample stats_;

  // state at the last sample t_i, and the jerks on [t_i, t_{i+1})
  Eigen::Vector3d c_[2];        // CoM x, y
  double jerk_[2] = {0, 0};
  Eigen::Vector3d trunk_{0, 0, 0};
  double trunk_jerk_ = 0;
  Eigen::Vector3d footyaw_[2];  // (yaw, rate, acc) of each foot
  double foot_jerk_[2] = {0, 0};
  Eigen::VectorXd prev_u_;      // the last good translation plan (fallback)
  int fallback_age_ = 0;
  double qp_us_ = 0.0;

  // feet on the ground, and the swing foot
  FootPose ground_[2];
  FootPose measured_[2];         // setMeasuredFoot, taken at the next sample
  bool have_measured_[2] = {false, false};
  Eigen::Vector2d measured_com_{0, 0}, measured_com_vel_{0, 0};  // setMeasuredCom, taken at the next sample
  bool have_measured_com_ = false;
  FootPose anchored_from_[2];    // the sole reference before the last re-anchoring
  static constexpr int64_t kNever = std::numeric_limits<int64_t>::min() / 2;
  int64_t anchored_tick_[2] = {kNever, kNever};  // the tick of the last re-anchoring
  bool swinging_ = false;
  Foot swing_ = Foot::Right;
  int64_t lift_tick_ = 0;      // the swing's lift-off; it lands at touchTick()
  Quintic qx_, qy_;
  int64_t plan_tick_ = 0;       // tick at which the quintics start
  Quintic qz_;                  // the height after an early touch-down's re-plan (landEarlyIfPushed)
  int64_t zplan_tick_ = 0;      // tick at which qz_ starts
  bool z_replanned_ = false;    // this swing's height follows qz_, not swingHeight()
  // a lift-off held down (liftLateIfPushed, SupportFsm::heldDown): its CoP polygon, between both
  // soles, in the stance foot's frame, and its centre
  ConvexPolygon held_poly_;
  Eigen::Vector2d held_centre_{0, 0};
  Eigen::Vector2d target_{0, 0};

  WalkingReference ref_;
  std::vector<Footstep> footsteps_;
  std::vector<WalkerEvent> events_;
  int64_t events_dropped_ = 0, qp_failures_ = 0;
};

}  // namespace walker
