#include "walker/mpc/foot_placement.h"

namespace walker {

FootPlacement::FootPlacement(const WalkerParams& p) {
  std::vector<Eigen::Vector2d> r, l;
  for (int k = 0; k < p.placement_x.size(); ++k) {
    r.emplace_back(p.placement_x[k], p.placement_y[k]);
    l.emplace_back(p.placement_x[k], -p.placement_y[k]);
  }
  right_from_left = ConvexPolygon::fromVertices(r);
  left_from_right = ConvexPolygon::fromVertices(l);
}

}  // namespace walker
