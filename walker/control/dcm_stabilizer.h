#pragma once
// DCM stabiliser: closes the loop the paper leaves open between the planned and the measured
// centre of mass. The divergent component of motion xi = c + c'/omega (omega = sqrt(g/h), the
// unstable mode of eq. (7)-(8)'s cart-table) is what a fall grows in; when the measured xi runs
// ahead of the planned one, the CoM target handed to the IK is moved back against the error, so
// that the position-controlled body accelerates the other way and its real CoP moves to where
// the LIPM needs it. The planned trajectory itself is untouched: the MPC keeps planning from its
// own state, and this correction stays small (clamped) and local.
// The vertical strategy: a DCM error beyond a band also raises the CoM target. With a height
// that moves, (7)-(8)'s ground reaction pushes the CoM by (g + z'')/z (c - p): raised at once
// after a push, while the CoM still lies well inside the CoP on the sole's edge, it is pulled
// back harder, and the rise's deceleration comes later, when c - p has shrunk. Within the band
// nothing rises, so an unpushed walk keeps its height.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "walker/robot/stabilizer_params.h"

namespace walker {

class DcmStabilizer {
 public:
  DcmStabilizer(const DcmStabilizerParams& p, double com_height, double gravity)
      : p_(p), omega_(std::sqrt(gravity / com_height)) {}

  // Offset of the CoM target (xy) from the measured CoM and velocity and the planned ones.
  Eigen::Vector2d offset(const Eigen::Vector2d& com, const Eigen::Vector2d& com_vel, const Eigen::Vector2d& ref,
                         const Eigen::Vector2d& ref_vel, double dt) {
    vel_ += dt / (p_.velocity_filter + dt) * (com_vel - vel_);  // contact chatter rides on the velocity
    const Eigen::Vector2d error = (com + vel_ / omega_) - (ref + ref_vel / omega_);
    const double lift = std::clamp(p_.lift_gain * (error.norm() - p_.lift_deadband), 0.0, p_.max_lift);
    lift_ += dt / (p_.lift_time + dt) * (lift - lift_);
    Eigen::Vector2d d = -p_.gain * error;
    const double n = d.norm();
    if (n > p_.max_offset) d *= p_.max_offset / n;
    return d;
  }
  // How far the CoM target is raised above the plan's, as of the last offset() [m].
  double lift() const { return lift_; }

 private:
  DcmStabilizerParams p_;
  double omega_;
  Eigen::Vector2d vel_{0, 0};  // filtered measured CoM velocity
  double lift_ = 0.0;          // the CoM target's rise, low-passed
};

}  // namespace walker
