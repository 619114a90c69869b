#pragma once
// Paper §II-A and §II-B: a piecewise-constant jerk integrated over N samples of length T.
//   C_{i+1}   = Sp c^_i + Up dddC_i      (2)
//   dC_{i+1}  = Sv c^_i + Uv dddC_i      (3)
//   ddC_{i+1} = Sa c^_i + Ua dddC_i      (4)
//   Z_{i+1}   = Sz c^_i + Uz dddC_i      (9)-(10), Sz = Sp - h/g Sa (11), Uz = Up - h/g Ua (12)
// with c^_i = (c, dc, ddc) at t_i (6).
#include <Eigen/Core>

namespace walker {

struct JerkIntegration {
  int N = 0;
  double T = 0.0;
  Eigen::MatrixXd Sp, Sv, Sa, Sz;  // N x 3
  Eigen::MatrixXd Up, Uv, Ua, Uz;  // N x N, lower triangular

  // h_over_g = (c^z - z^z) / g, the LIPM constant of (11)-(12).
  JerkIntegration(int N, double T, double h_over_g);
};

// One sample's exact integration: the state (c, dc, ddc) after time tau under constant jerk.
inline Eigen::Vector3d integrateJerk(const Eigen::Vector3d& s, double jerk, double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return {s[0] + s[1] * tau + s[2] * t2 / 2.0 + jerk * t3 / 6.0,
          s[1] + s[2] * tau + jerk * t2 / 2.0,
          s[2] + jerk * tau};
}

}  // namespace walker
