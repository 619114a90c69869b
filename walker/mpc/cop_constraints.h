#pragma once
// Paper §III-B, eq. (22)-(26): the CoP stays inside the support polygon of the foot on the
// ground, rotated by that foot's yaw; and §VI: while standing, starting and stopping, inside
// the rectangle that covers both feet side by side (s in {L, R, D}).
#include "walker/mpc/params.h"
#include "walker/mpc/polygon.h"
#include "walker/mpc/support_fsm.h"

namespace walker {

struct CopPolygons {
  ConvexPolygon single;        // one sole shrunk by the security margin, in the foot frame
  ConvexPolygon double_left;   // both soles, in the frame of a left stance foot (right beside it)
  ConvexPolygon double_right;  // both soles, in the frame of a right stance foot (left beside it)
  explicit CopPolygons(const WalkerParams& p);

  // The polygon for a support state, in the stance foot's frame (eq. 22's d_s, b).
  const ConvexPolygon& of(SupportPhase phase, Foot stance) const {
    if (phase == SupportPhase::Single) return single;
    return stance == Foot::Left ? double_left : double_right;
  }
  // Where the CoP is centred (eq. 15's gamma term), in the stance foot's frame: the sole
  // centre in single support, midway between the feet in double support.
  Eigen::Vector2d centre(SupportPhase phase, Foot stance) const {
    if (phase == SupportPhase::Single) return Eigen::Vector2d::Zero();
    return {0.0, -side(stance) * feet_distance / 2.0};
  }
  double feet_distance;
};

// How far the point p lies outside the feet on the ground (<= 0 inside): the sole polygon
// `sole` (foot frame) placed at each foot whose `contact` is set, and the convex hull of both
// when both are down. Allocates nothing.
inline double outsideSupport(const ConvexPolygon& sole, const FootPose feet[2], const bool contact[2],
                             const Eigen::Vector2d& p) {
  std::array<Eigen::Vector2d, 16> pts;
  size_t n = 0;
  for (int f = 0; f < 2; ++f) {
    if (!contact[f]) continue;
    const Eigen::Matrix2d R = rot2(feet[f].yaw);
    for (const auto& v : sole.vertices)
      if (n < pts.size()) pts[n++] = Eigen::Vector2d(feet[f].x, feet[f].y) + R * v;
  }
  return n >= 3 ? hullViolation(pts, n, p) : 1e300;
}

}  // namespace walker
