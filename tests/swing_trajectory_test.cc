// The swing foot's trajectory (walker/mpc/swing_trajectory.h): the quintic meets its ends exactly --
// position, velocity and acceleration at the start, the landing point at rest at its end, held
// after -- and its velocity and acceleration are the derivatives of its position; the height
// leaves and meets the ground at rest and peaks at h halfway.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "walker/mpc/swing_trajectory.h"

namespace walker {
namespace {

TEST(Quintic, MeetsItsEndsAndItsRatesAreItsDerivatives) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 100; ++k) {
    const double p0 = u(rng), v0 = u(rng), a0 = 5 * u(rng), p1 = u(rng), D = 0.05 + 0.5 * (u(rng) + 1);
    Quintic q;
    q.plan(p0, v0, a0, p1, D);
    const Eigen::Vector3d s = q.at(0), e = q.at(D);
    EXPECT_NEAR(s[0], p0, 1e-12);
    EXPECT_NEAR(s[1], v0, 1e-12);
    EXPECT_NEAR(s[2], a0, 1e-12);
    EXPECT_NEAR(e[0], p1, 1e-9);
    EXPECT_NEAR(e[1], 0, 1e-8);
    EXPECT_NEAR(e[2], 0, 1e-6);
    EXPECT_EQ(q.at(D + 0.3)[0], q.at(D + 1.0)[0]);  // held
    EXPECT_NEAR(q.at(D + 0.3)[0], p1, 1e-9);
    for (double t = 0.01; t < D - 0.01; t += D / 7) {  // central differences
      const double h = 1e-6;
      EXPECT_NEAR((q.at(t + h)[0] - q.at(t - h)[0]) / (2 * h), q.at(t)[1], 1e-5) << t;
      EXPECT_NEAR((q.at(t + h)[1] - q.at(t - h)[1]) / (2 * h), q.at(t)[2], 1e-3) << t;
    }
  }
}

TEST(SwingHeight, LeavesAndMeetsTheGroundAtRestAndPeaksAtTheSwingHeightHalfway) {
  const double h = 0.07, D = 0.7;
  EXPECT_EQ(swingHeight(h, 0.0, D), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(swingHeight(h, 1.0, D), Eigen::Vector3d(0, 0, 0));
  EXPECT_NEAR(swingHeight(h, 0.5, D)[0], h, 1e-15);
  EXPECT_NEAR(swingHeight(h, 0.5, D)[1], 0, 1e-15);
  double top = 0;
  for (double s = 0.001; s < 1; s += 0.001) {
    const Eigen::Vector3d z = swingHeight(h, s, D);
    top = std::max(top, z[0]);
    EXPECT_GE(z[0], 0) << s;
    // the rate is d/dt of the height (s = t / D)
    const double ds = 1e-7;
    EXPECT_NEAR((swingHeight(h, s + ds, D)[0] - swingHeight(h, s - ds, D)[0]) / (2 * ds * D), z[1], 1e-6) << s;
    // and the acceleration d/dt of the rate (an early touch-down re-plans the height from all three)
    EXPECT_NEAR((swingHeight(h, s + ds, D)[1] - swingHeight(h, s - ds, D)[1]) / (2 * ds * D), z[2], 1e-5) << s;
  }
  EXPECT_LE(top, h + 1e-15);
  EXPECT_LT(swingHeight(h, 0.01, D)[0], 1e-4 * h);  // it leaves flat: 64 h s^3 at s = 0.01
}

}  // namespace
}  // namespace walker
