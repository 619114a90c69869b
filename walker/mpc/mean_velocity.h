#pragma once
// The mean-velocity loop (ours, not the paper's): over whole gait periods the CoM should move
// at the reference on average (paper Fig. 7: "only the desired mean value of the lateral CoM
// speed can be maintained"). The QP (15) alone falls short when the motion must sway -- walking
// sideways or turning: its instantaneous term (alpha) penalises a sway that grows with the
// speed, and the terminal capturability rows slow the end of each plan, so the plan trades
// mean speed for less sway (vy = 0.1 walked 0.0865, vx = 0.2 turning at 0.3 rad/s 0.185). This
// loop measures the walker's own mean CoM velocity over the last two steps (one gait period)
// in the trunk frame, and once the reference has been steady for a whole period, integrates
// its shortfall into a correction of the reference the QP plans for. The correction starts
// from zero at every change of the command and at a stop, is at most `max` per axis, and never
// takes the planned reference beyond the walker's limits (no wind-up at saturation).
#include <vector>

#include <Eigen/Core>

#include "walker/mpc/reference_limits.h"
#include "walker/mpc/types.h"

namespace walker {

class MeanVelocityLoop {
 public:
  // window: MPC samples in a gait period (two steps); gain [1/s] per axis (trunk x, y): 0
  // switches it off; max [m/s].
  MeanVelocityLoop(int window, const Eigen::Vector2d& gain, double max)
      : v_(window, Eigen::Vector2d::Zero()), gain_(gain), max_(max) {}

  // Once per MPC sample of length T: aim is the saturated command, walk the ramped one planned
  // for, v the CoM velocity now in the trunk frame. Returns what to add to walk's (vx, vy).
  const Eigen::Vector2d& update(const VelocityCommand& aim, const VelocityCommand& walk, bool walking,
                                const Eigen::Vector2d& v, double T, const ReferenceLimits& limits) {
    if (!walking || aim.vx != aim_.vx || aim.vy != aim_.vy || aim.wz != aim_.wz) {
      aim_ = aim;
      correction_.setZero();
      steady_ = 0;
      limited_x_ = limited_y_ = false;
    }
    if (gain_.isZero() || !walking) return correction_;
    v_[next_] = v;
    next_ = (next_ + 1) % v_.size();
    steady_ = walk.vx == aim.vx && walk.vy == aim.vy && walk.wz == aim.wz ? steady_ + 1 : 0;
    if (steady_ >= static_cast<int>(v_.size())) {  // a whole period at the reference
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& s : v_) mean += s;
      mean /= static_cast<double>(v_.size());
      const Eigen::Vector2d wanted = correction_ + T * gain_.cwiseProduct(Eigen::Vector2d(aim.vx, aim.vy) - mean);
      correction_ = wanted.cwiseMax(-max_).cwiseMin(max_);
      // within the walker's limits, as the command itself (ReferenceLimits::saturate): at their
      // edge the mean may stay short, and limited() says so
      const VelocityCommand planned = limits.saturate({walk.vx + correction_.x(), walk.vy + correction_.y(), walk.wz});
      correction_ = {planned.vx - walk.vx, planned.vy - walk.vy};
      const Eigen::Vector2d cut = (correction_ - wanted).cwiseAbs();
      limited_x_ = cut.x() > 1e-12;  // (not rounding)
      limited_y_ = cut.y() > 1e-12;
    }
    return correction_;
  }
  const Eigen::Vector2d& correction() const { return correction_; }
  // The last update wanted more than `max` or the walker's limits allow: the command is at
  // the edge of what the walker can do, and its mean may stay short.
  bool limited() const { return limited_x_ || limited_y_; }
  bool limitedX() const { return limited_x_; }  // forward: vx
  bool limitedY() const { return limited_y_; }  // sideways: vy

 private:
  std::vector<Eigen::Vector2d> v_;  // the last window's velocities, a ring
  size_t next_ = 0;
  int steady_ = 0;  // samples since the reference planned for reached the command
  Eigen::Vector2d gain_;
  double max_;
  VelocityCommand aim_;
  Eigen::Vector2d correction_ = Eigen::Vector2d::Zero();
  bool limited_x_ = false, limited_y_ = false;
};

}  // namespace walker
