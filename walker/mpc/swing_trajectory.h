#pragma once
// The foot in the air between two MPC samples: horizontally a quintic from its present
// position, velocity and acceleration to the landing point with zero velocity and
// acceleration, re-aimed at every sample as the MPC moves the landing point; vertically
// 64 h s^3 (1-s)^3, which leaves and meets the ground with zero velocity and acceleration
// and peaks at the swing height h halfway.
#include <Eigen/Core>

namespace walker {

class Quintic {
 public:
  // From (p0, v0, a0) at time 0 to (p1, 0, 0) at time D > 0.
  void plan(double p0, double v0, double a0, double p1, double D);
  // (position, velocity, acceleration) at time t in [0, D]; held at p1 after D.
  Eigen::Vector3d at(double t) const;

 private:
  double c_[6] = {0, 0, 0, 0, 0, 0};
  double D_ = 0.0;
};

// Height of the swing foot, its rate and its acceleration at phase s in [0, 1] of a swing of
// duration D: 64 h s^3 (1 - s)^3, from the ground to h halfway and back, at rest at both ends.
inline Eigen::Vector3d swingHeight(double h, double s, double D) {
  if (s <= 0.0 || s >= 1.0) return {0.0, 0.0, 0.0};
  const double u = 1.0 - s;
  return {64.0 * h * s * s * s * u * u * u, 64.0 * h * 3.0 * s * s * u * u * (u - s) / D,
          64.0 * h * 6.0 * s * u * (1.0 - 5.0 * s + 5.0 * s * s) / (D * D)};
}

}  // namespace walker
