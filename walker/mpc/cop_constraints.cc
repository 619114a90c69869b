#include "walker/mpc/cop_constraints.h"

namespace walker {

CopPolygons::CopPolygons(const WalkerParams& p) : feet_distance(p.feet_distance) {
  const double hx = p.foot_length / 2.0 - p.cop_margin;
  const double hy = p.foot_width / 2.0 - p.cop_margin;
  single = ConvexPolygon::rectangle(-hx, hx, -hy, hy);
  double_left = ConvexPolygon::rectangle(-hx, hx, -p.feet_distance - hy, hy);
  double_right = ConvexPolygon::rectangle(-hx, hx, -hy, p.feet_distance + hy);
}

}  // namespace walker
