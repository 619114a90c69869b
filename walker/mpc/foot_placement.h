#pragma once
// Paper §V, eq. (34)-(35) and Fig. 1: each previewed footstep lies inside a 5-edge polygon
// attached to the previous support foot and rotated by its yaw; eq. (36): the landing point
// of the foot in the air moves no faster than the foot can follow.
#include "walker/mpc/params.h"
#include "walker/mpc/polygon.h"

namespace walker {

struct FootPlacement {
  ConvexPolygon right_from_left;  // landing region of the right foot, left support frame (Fig. 1)
  ConvexPolygon left_from_right;  // the same, mirrored in y
  explicit FootPlacement(const WalkerParams& p);
  // Region of the foot `landing` relative to the other foot, in that foot's frame.
  const ConvexPolygon& of(Foot landing) const {
    return landing == Foot::Right ? right_from_left : left_from_right;
  }
};

// Eq. (36): |landing - swing foot now| <= (t_touchdown - t) * vmax per axis (B = +-I in the
// world axes). Returns the allowed displacement per axis.
inline Eigen::Vector2d swingReach(const WalkerParams& p, double time_to_touchdown) {
  const double t = std::max(0.0, time_to_touchdown);
  return {t * p.swing_vmax_x, t * p.swing_vmax_y};
}
// The landing point stops moving this close to touch-down, so the swing foot lands where
// its trajectory was last aimed.
inline bool landingFrozen(const WalkerParams& p, double time_to_touchdown) {
  return time_to_touchdown <= p.swing_freeze + 1e-9;
}

}  // namespace walker
