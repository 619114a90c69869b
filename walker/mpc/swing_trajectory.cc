#include "walker/mpc/swing_trajectory.h"

namespace walker {

void Quintic::plan(double p0, double v0, double a0, double p1, double D) {
  D_ = D;
  const double D2 = D * D, D3 = D2 * D, D4 = D3 * D, D5 = D4 * D;
  const double h = p1 - p0;
  c_[0] = p0;
  c_[1] = v0;
  c_[2] = a0 / 2.0;
  c_[3] = (20.0 * h - (12.0 * v0) * D - (3.0 * a0) * D2) / (2.0 * D3);
  c_[4] = (-30.0 * h + (16.0 * v0) * D + (3.0 * a0) * D2) / (2.0 * D4);
  c_[5] = (12.0 * h - (6.0 * v0) * D - a0 * D2) / (2.0 * D5);
}

Eigen::Vector3d Quintic::at(double t) const {
  if (t >= D_) t = D_;
  const double* c = c_;
  const double p = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
  const double v = c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5])));
  const double a = 2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5]));
  return {p, v, a};
}

}  // namespace walker
