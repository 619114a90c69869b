#include "walker/control/controller.h"

#include <algorithm>

namespace walksim {

WholeBodyController::WholeBodyController(const RobotDescription& robot, const walker::WalkerParams& params,
                                         const ControllerOptions& o)
    : r_(robot), o_(o), g_(params.g), statics_(robot.model, params.g) {
  const auto feet = r_.footLinks();
  const auto soles = r_.soleCenters();
  ik_ = std::make_unique<walker::WholeBodyIk>(r_.model, r_.trunk_index, feet.data(), soles.data());
  if (o_.stabilizer && r_.stabilizer.enabled)
    stabilizer_ = std::make_unique<walker::DcmStabilizer>(r_.stabilizer, params.com_height, params.g);
  ik_base_ = r_.half_sitting_base;
  ik_q_ = q_prev_ = r_.half_sitting;
  out_.q = r_.half_sitting;
  out_.dq = Eigen::VectorXd::Zero(r_.model.nq());
  out_.tau = Eigen::VectorXd::Zero(r_.model.nq());
}

std::optional<WholeBodyController::FootFeedback> WholeBodyController::footFeedback(const walker::PatternGenerator& pg,
                                                                                   int64_t n, const Eigen::Vector4d sole[2]) const {
  if (!o_.foot_feedback) return std::nullopt;
  const int tps = pg.params().ticksPerSample();
  const walker::SupportState& sup = pg.support();
  if (n % tps != 0 || sup.phase != walker::SupportPhase::Single || sup.start != n / tps - 1) return std::nullopt;
  const Eigen::Vector4d& so = sole[static_cast<int>(sup.foot)];
  return FootFeedback{sup.foot, {so[0], so[1], so[3]}};
}

const ServoTargets& WholeBodyController::track(const walker::WalkingReference& r, const Eigen::Vector3d& com,
                                               const Eigen::Vector3d& com_vel, double dt) {
  targets_.com = r.com;
  if (stabilizer_) {
    targets_.com.head<2>() +=
        stabilizer_->offset(com.head<2>(), com_vel.head<2>(), r.com.head<2>(), r.com_vel.head<2>(), dt);
    targets_.com.z() += stabilizer_->lift();
  }
  if (r.replanned && tracked_) {
    glide_ = last_com_target_ - targets_.com.head<2>();
    glide_tick_ = 0;
  }
  if (glide_tick_ < kGlideTicks) {
    const double s = static_cast<double>(glide_tick_++) / kGlideTicks, w = 1.0 - s * s * (3.0 - 2.0 * s);
    targets_.com.head<2>() += w * glide_;
  }
  last_com_target_ = targets_.com.head<2>();
  tracked_ = true;
  targets_.trunk = Eigen::AngleAxisd(r.trunk_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int f = 0; f < 2; ++f) {
    targets_.sole[f].linear() = Eigen::AngleAxisd(r.foot[f].yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // a sole that came off the ground before its swing starts (the double support's rocking)
    // is held where it is until the swing rises past it: pulled back down to the plan's
    // z = 0, it would strike the ground on the swing's first ticks and carry weight there
    double z = r.foot[f].z;
    if (in_contact_[f] && !r.foot[f].contact)
      lift_hold_[f] = std::min(measured_sole_z_[f] - r.foot[f].z, kLiftOffHold);
    if (r.foot[f].contact || !(z < lift_hold_[f])) lift_hold_[f] = 0.0;
    z = std::max(z, lift_hold_[f]);
    in_contact_[f] = r.foot[f].contact;
    targets_.sole[f].translation() = Eigen::Vector3d(r.foot[f].x, r.foot[f].y, z);
  }
  ik_result_ = ik_->solve(targets_, ik_base_, ik_q_);
  out_.q = ik_q_;
  out_.dq = (ik_q_ - q_prev_) / dt;
  q_prev_ = ik_q_;
  if (!o_.feedforward) {
    out_.tau.setZero();
    return out_;
  }
  // the planned ground reaction (the LIPM's, (7)-(8)) on the planned soles, held by the
  // static torques of the target configuration (whose kinematics the IK has computed)
  const walker::RobotData& target = ik_->data();
  walker::SoleOnGround soles[2];
  bool contact[2];
  for (int f = 0; f < 2; ++f) {
    soles[f] = r_.sole(f, target);
    contact[f] = r.foot[f].contact;
  }
  walker::ContactForce cf[2];
  const int nc = walker::groundReaction(r_.model.mass(), g_, r.com_acc, r.cop, soles, contact, cf);
  out_.tau = statics_.compute(target, cf, nc);
  return out_;
}

const ServoTargets& WholeBodyController::hold() {
  out_.q = r_.half_sitting;
  out_.dq.setZero();
  out_.tau.setZero();
  ik_result_ = {};
  tracked_ = false;
  return out_;
}

}  // namespace walksim
