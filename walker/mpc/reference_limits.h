#pragma once
// What the walker can do at most, from its own parameters: a step lasts step_period, lands
// inside the foot-placement polygon (§V, Fig. 1) and turns the feet apart by at most
// feet_angle_max (30). A velocity reference beyond these is saturated before the MPC sees it:
// the QP could not track it anyway, and a reference far out of reach drives the plan to the
// edge of what is feasible, where a quickly changing command can leave no feasible QP. And the
// reference planned for follows the saturated one at most ref_accel / ref_yaw_accel fast
// (approach(), once per MPC sample): a command reversed at once is a deceleration the legs
// can follow, where a jump stretched a leg to its knee limit and threw the robot.
#include <algorithm>
#include <cmath>

#include "walker/mpc/params.h"
#include "walker/mpc/types.h"

namespace walker {

struct ReferenceLimits {
  double vx_forward = 0, vx_backward = 0;  // [m/s], both >= 0
  double vy = 0;                           // sideways, either way [m/s]
  double wz = 0;                           // yaw rate, either way [rad/s]
  double accel = 0, yaw_accel = 0;         // rate of change of (vx, vy) and of wz; 0: unlimited

  // One step forward (or back) of the longest the polygon allows per step period; sideways,
  // a step out as wide as it allows and one in as narrow (two periods); a turn of
  // feet_angle_max per step.
  static ReferenceLimits of(const WalkerParams& p) {
    ReferenceLimits l;
    const double wide = -p.placement_y.minCoeff(), narrow = -p.placement_y.maxCoeff();
    l.vx_forward = std::max(0.0, p.placement_x.maxCoeff()) / p.step_period;
    l.vx_backward = std::max(0.0, -p.placement_x.minCoeff()) / p.step_period;
    l.vy = std::max(0.0, wide - narrow) / (2.0 * p.step_period);
    l.wz = p.feet_angle_max / p.step_period;
    l.accel = p.ref_accel;
    l.yaw_accel = p.ref_yaw_accel;
    return l;
  }
  // Each axis within its own limit.
  VelocityCommand clamp(const VelocityCommand& c) const {
    return {std::clamp(c.vx, -vx_backward, vx_forward), std::clamp(c.vy, -vy, vy), std::clamp(c.wz, -wz, wz)};
  }
  // What the walker walks at for command c.
  VelocityCommand saturate(const VelocityCommand& c) const {
    VelocityCommand s = clamp(c);
    // Each axis's limit is reachable alone, not all of them at once: a turn leaves less of the
    // polygon to the step, whose feet are turned against the trunk and each other, and a step
    // both forward and out reaches past the polygon's corner (full backward while turning at
    // full rate stretched the trailing leg to its knee limit at lift-off and threw the robot).
    // In units of each axis's limit the command is kept inside the unit ball, scaled down
    // along its own direction.
    const double r = std::sqrt(sq(unit(s.vx, vx_backward, vx_forward)) + sq(unit(s.vy, vy, vy)) + sq(unit(s.wz, wz, wz)));
    if (r > 1.0) s = {s.vx / r, s.vy / r, s.wz / r};
    return s;
  }
  // `from` moved towards `to` over dt at most as fast as accel and yaw_accel allow; (vx, vy)
  // along the straight line between them, so that a diagonal command keeps its direction.
  // Within rounding of the last step it lands on `to` exactly (a ramp takes a whole number of
  // steps, and a stop is a zero).
  VelocityCommand approach(const VelocityCommand& from, const VelocityCommand& to, double dt) const {
    constexpr double kRound = 1.0 + 1e-9;
    VelocityCommand r = to;
    if (accel > 0) {
      const double dx = to.vx - from.vx, dy = to.vy - from.vy, d = std::hypot(dx, dy), most = accel * dt;
      if (d > most * kRound) r.vx = from.vx + dx * (most / d), r.vy = from.vy + dy * (most / d);
    }
    const double most = yaw_accel * dt;
    if (yaw_accel > 0 && std::abs(to.wz - from.wz) > most * kRound) r.wz = from.wz + std::copysign(most, to.wz - from.wz);
    return r;
  }

 private:
  static double sq(double v) { return v * v; }
  // v as a fraction of its limit that way (0 where that limit is 0: the clamp made v 0)
  static double unit(double v, double back, double ahead) { return v > 0 ? v / ahead : v < 0 ? -v / back : 0.0; }
};

}  // namespace walker
