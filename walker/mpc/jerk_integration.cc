#include "walker/mpc/jerk_integration.h"

namespace walker {

JerkIntegration::JerkIntegration(int n, double t, double h_over_g)
    : N(n), T(t), Sp(n, 3), Sv(n, 3), Sa(n, 3), Sz(n, 3),
      Up(Eigen::MatrixXd::Zero(n, n)), Uv(Eigen::MatrixXd::Zero(n, n)),
      Ua(Eigen::MatrixXd::Zero(n, n)), Uz(Eigen::MatrixXd::Zero(n, n)) {
  const double T2 = T * T, T3 = T2 * T;
  for (int r = 0; r < N; ++r) {
    const double tr = (r + 1) * T;  // row r is the instant t_{i+r+1}
    Sp.row(r) << 1.0, tr, tr * tr / 2.0;
    Sv.row(r) << 0.0, 1.0, tr;
    Sa.row(r) << 0.0, 0.0, 1.0;
    for (int c = 0; c <= r; ++c) {
      const double d = r - c;  // whole samples between the end of jerk interval c and t_{i+r+1}
      Up(r, c) = (1.0 + 3.0 * d + 3.0 * d * d) * T3 / 6.0;
      Uv(r, c) = (1.0 + 2.0 * d) * T2 / 2.0;
      Ua(r, c) = T;
    }
  }
  Sz = Sp - h_over_g * Sa;  // (11)
  Uz = Up - h_over_g * Ua;  // (12)
}

}  // namespace walker
