// The convex-polygon helpers against each other and against hand-made cases.
#include "walker/mpc/polygon.h"

#include <random>

#include <gtest/gtest.h>

#include "walker/mpc/cop_constraints.h"

namespace walker {
namespace {

TEST(Polygon, HullViolationAgreesWithTheHullPolygon) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Eigen::Vector2d, 16> pts;
    const size_t n = 3 + trial % 14;
    std::vector<Eigen::Vector2d> v;
    for (size_t k = 0; k < n; ++k) v.push_back(pts[k] = Eigen::Vector2d(U(rng), U(rng)));
    const ConvexPolygon hull = convexHull(v);
    for (int q = 0; q < 10; ++q) {
      const Eigen::Vector2d p(1.5 * U(rng), 1.5 * U(rng));
      std::array<Eigen::Vector2d, 16> copy = pts;
      EXPECT_NEAR(hullViolation(copy, n, p), hull.violation(p), 1e-12) << trial;
    }
  }
}

TEST(Polygon, OutsideSupportOfFeetSideBySide) {
  const ConvexPolygon sole = ConvexPolygon::rectangle(-0.07, 0.07, -0.03, 0.03);
  const FootPose feet[2] = {{0.0, 0.1, 0.0}, {0.0, -0.1, 0.0}};
  const bool both[2] = {true, true}, left[2] = {true, false};
  EXPECT_NEAR(outsideSupport(sole, feet, both, {0.0, 0.0}), -0.07, 1e-12);  // between the feet: inside the hull
  EXPECT_NEAR(outsideSupport(sole, feet, left, {0.0, 0.0}), 0.07, 1e-12);   // 7 cm off the left sole
  EXPECT_NEAR(outsideSupport(sole, feet, both, {0.1, 0.0}), 0.03, 1e-12);   // ahead of the toes
}

}  // namespace
}  // namespace walker
