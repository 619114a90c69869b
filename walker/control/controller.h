#pragma once
// The robot's controller: what turns the walker's reference into servo targets, and what it
// tells the walker back of the robot. Per control tick:
//   walker reference --> DCM stabiliser (the CoM target moved against the measured DCM error)
//   --> whole-body IK (CoM, trunk, both soles --> base pose and joint positions)
//   --> servo targets: the IK's joint positions, their finite-difference velocities fed
//       forward, and the static torques of the planned ground reaction (eq. (7)-(8)'s LIPM force
//       at the planned CoP, shared by the soles on the ground).
// Foot feedback: one sample into each single support the walker re-anchors the stance sole
// where the robot's is. Plain Eigen in and out: no physics here, so it is tested on the model
// alone and any front end (or a real robot) can use it.
#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/robot/robot_description.h"
#include "walker/control/dcm_stabilizer.h"
#include "walker/robot/ik.h"
#include "walker/mpc/pattern_generator.h"
#include "walker/robot/static_torques.h"

namespace walksim {

// The most a sole's measured height at lift-off is held [m]: the rocking of a double support
// lifts a sole by 0.1-0.3 mm; beyond that the sole's centre rises because the foot rolls on its
// toe or heel while it still carries weight.
inline constexpr double kLiftOffHold = 0.0005;

struct ControllerOptions {
  bool stabilizer = true;     // the DCM stabiliser (when the robot description enables it)
  bool foot_feedback = true;  // the walker plans from the measured soles on the ground
  bool feedforward = true;    // the servo adds the static torques of the planned ground reaction
  bool com_feedback = true;   // the walker's MPC starts each sample from the robot's CoM state
                              // (beyond its dead band, walker::WalkerParams::com_feedback_band)
};

// What the servo is asked to do until the next tick.
struct ServoTargets {
  Eigen::VectorXd q;    // joint positions [rad or m]
  Eigen::VectorXd dq;   // feed-forward joint velocities
  Eigen::VectorXd tau;  // feed-forward joint torques (zero without feedforward) [Nm]
};

class WholeBodyController {
 public:
  // params: the walker's (com_height for the stabiliser's omega). The description must outlive it.
  WholeBodyController(const RobotDescription& robot, const walker::WalkerParams& params, const ControllerOptions& o);

  // What the foot feedback hands the walker before its tick n: at the first sample of a single
  // support, the stance foot (landed a sample ago, now carrying the robot) where `sole` measures
  // it (x, y, yaw); at any other tick, or switched off, nothing. The walker is only read.
  struct FootFeedback {
    walker::Foot foot;
    walker::FootPose measured;
  };
  std::optional<FootFeedback> footFeedback(const walker::PatternGenerator& pg, int64_t n,
                                           const Eigen::Vector4d sole[2]) const;
  // The soles' measured poses (x, y, z, yaw), before track(): for the lift-off hold.
  void measureSoles(const Eigen::Vector4d sole[2]) {
    for (int f = 0; f < 2; ++f) measured_sole_z_[f] = sole[f][2];
  }
  // The reference of this tick becomes servo targets; com and com_vel: the measured CoM.
  const ServoTargets& track(const walker::WalkingReference& r, const Eigen::Vector3d& com,
                            const Eigen::Vector3d& com_vel, double dt);
  // Until the walker drives the robot, the servo holds the half-sitting posture.
  const ServoTargets& hold();

  const ServoTargets& targets() const { return out_; }
  const walker::IkResult& ikResult() const { return ik_result_; }
  // The IK's last solution: base pose and joints, and their kinematics.
  const Eigen::Isometry3d& ikBase() const { return ik_base_; }
  const walker::RobotData& ikData() const { return ik_->data(); }
  // Which loops run (the stabiliser also needs the robot description to enable it).
  bool stabilizing() const { return stabilizer_ != nullptr; }
  // How far the stabiliser raised the CoM target above the plan's at the last track() [m].
  double comLift() const { return stabilizer_ ? stabilizer_->lift() : 0.0; }
  // The IK's CoM target of the last track(): the plan's, moved by the stabiliser and a re-plan's
  // glide; tracking(): the last tick was a track(), not a hold().
  const Eigen::Vector3d& comTarget() const { return targets_.com; }
  bool tracking() const { return tracked_; }
  const ControllerOptions& options() const { return o_; }

 private:
  const RobotDescription& r_;
  const ControllerOptions o_;
  const double g_;  // WalkerParams::g
  std::unique_ptr<walker::WholeBodyIk> ik_;
  std::unique_ptr<walker::DcmStabilizer> stabilizer_;  // null: switched off
  walker::StaticTorques statics_;
  // the IK's solution (warm start of the next tick) and the previous joint target
  Eigen::Isometry3d ik_base_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd ik_q_, q_prev_;
  walker::IkTargets targets_;
  walker::IkResult ik_result_;
  ServoTargets out_;
  // the lift-off hold: a sole off the ground when its swing starts keeps its measured height
  // (up to kLiftOffHold) as its target until the swing trajectory rises past it
  double measured_sole_z_[2] = {0, 0};
  double lift_hold_[2] = {0, 0};
  bool in_contact_[2] = {true, true};  // the plan's, at the last tick
  // the CoM target glides over kGlideTicks from where it was when the walker replanned from
  // the measured CoM (walker::WalkingReference::replanned): the plan jumps there, and the
  // stabiliser's offset vanishes with the error it answered
  static constexpr int kGlideTicks = 100;
  Eigen::Vector2d last_com_target_{0, 0}, glide_{0, 0};
  int glide_tick_ = kGlideTicks;
  bool tracked_ = false;
};

}  // namespace walksim
