// Eq. (2)-(12): the integration matrices against step-by-step closed-form integration.
#include "walker/mpc/jerk_integration.h"

#include <random>

#include <gtest/gtest.h>

namespace walker {
namespace {

TEST(JerkIntegration, MatricesMatchClosedFormIntegration) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int N : {1, 5, 16, 33}) {
    const double T = 0.1, hg = 0.814 / 9.81;
    JerkIntegration m(N, T, hg);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::Vector3d s0(U(rng), U(rng), U(rng));
      Eigen::VectorXd J(N);
      for (int k = 0; k < N; ++k) J[k] = 10 * U(rng);
      const Eigen::VectorXd P = m.Sp * s0 + m.Up * J, V = m.Sv * s0 + m.Uv * J, A = m.Sa * s0 + m.Ua * J;
      const Eigen::VectorXd Z = m.Sz * s0 + m.Uz * J;
      Eigen::Vector3d s = s0;
      for (int k = 0; k < N; ++k) {
        // integrate the k-th interval in 10 sub-steps: the result must not depend on it
        for (int q = 0; q < 10; ++q) s = integrateJerk(s, J[k], T / 10);
        EXPECT_NEAR(P[k], s[0], 1e-11);
        EXPECT_NEAR(V[k], s[1], 1e-11);
        EXPECT_NEAR(A[k], s[2], 1e-11);
        EXPECT_NEAR(Z[k], s[0] - hg * s[2], 1e-11);  // (7)-(8) at constant height
      }
    }
  }
}

TEST(JerkIntegration, StructureOfTheMatrices) {
  JerkIntegration m(16, 0.1, 0.083);
  for (int r = 0; r < 16; ++r)
    for (int c = r + 1; c < 16; ++c) {
      EXPECT_EQ(m.Up(r, c), 0.0);  // causality: a jerk cannot act before it is applied
      EXPECT_EQ(m.Uz(r, c), 0.0);
    }
  EXPECT_NEAR(m.Up(0, 0), 0.1 * 0.1 * 0.1 / 6, 1e-15);
  EXPECT_NEAR(m.Uv(0, 0), 0.1 * 0.1 / 2, 1e-15);
  EXPECT_NEAR(m.Ua(0, 0), 0.1, 1e-15);
}

}  // namespace
}  // namespace walker
