// Whole-body IK: reachable targets are met, unreachable ones degrade gracefully.
#include "walker/robot/ik.h"

#include <random>

#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"

namespace walker {
namespace {

struct Fixture {
  walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  std::array<int, 2> feet = r.footLinks();
  std::array<Eigen::Vector3d, 2> soles = r.soleCenters();
  WholeBodyIk ik{r.model, r.trunk_index, feet.data(), soles.data()};
  RobotData d{r.model};

  IkTargets targetsAt(const Eigen::Isometry3d& base, const Eigen::VectorXd& q) {
    forwardKinematics(r.model, base, q, d);
    IkTargets t;
    t.com = centerOfMass(r.model, d);
    t.trunk = d.pose[r.trunk_index].linear();
    for (int f = 0; f < 2; ++f) t.sole[f] = r.sole(f, d).pose;
    return t;
  }
};

TEST(WholeBodyIk, MeetsRandomReachableTargetsFromHalfSitting) {
  Fixture fx;
  std::mt19937 rng(4);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    // a target made by the model itself: the half-sitting posture moved a little
    Eigen::VectorXd q = fx.r.half_sitting;
    for (int k : fx.ik.freeJoints()) {
      const auto& j = fx.r.model.qJoint(k);
      q[k] = std::clamp(q[k] + 0.15 * N(rng), j.lower + 0.05, j.upper - 0.05);
    }
    Eigen::Isometry3d base = fx.r.half_sitting_base;
    base.translation() += 0.05 * Eigen::Vector3d(N(rng), N(rng), N(rng));
    base.linear() = Eigen::AngleAxisd(0.2 * N(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const IkTargets t = fx.targetsAt(base, q);
    Eigen::Isometry3d b = fx.r.half_sitting_base;
    Eigen::VectorXd qs = fx.r.half_sitting;
    const IkResult res = fx.ik.solve(t, b, qs);
    EXPECT_TRUE(res.converged) << trial << " residual " << res.residual;
    EXPECT_LT(res.residual, 1e-6);
    EXPECT_LE(res.iterations, 10);
    // check the solution independently
    const IkTargets got = fx.targetsAt(b, qs);
    EXPECT_LT((got.com - t.com).norm(), 1e-6);
    for (int f = 0; f < 2; ++f) EXPECT_LT((got.sole[f].translation() - t.sole[f].translation()).norm(), 1e-6);
    EXPECT_LT(rotationVector(got.trunk * t.trunk.transpose()).norm(), 1e-6);
  }
}

TEST(WholeBodyIk, WarmStartedTrackingTakesOneOrTwoIterations) {
  Fixture fx;
  Eigen::Isometry3d b = fx.r.half_sitting_base;
  Eigen::VectorXd q = fx.r.half_sitting;
  IkTargets t = fx.targetsAt(b, q);
  int worst = 0;
  for (int n = 0; n < 200; ++n) {  // the CoM sways 2 cm sideways at 1 kHz
    t.com.y() = 0.02 * std::sin(2 * M_PI * n / 200.0);
    const IkResult r = fx.ik.solve(t, b, q);
    ASSERT_TRUE(r.converged);
    worst = std::max(worst, r.iterations);
  }
  EXPECT_LE(worst, 2);
}

TEST(WholeBodyIk, UnreachableTargetsDegradeGracefully) {
  Fixture fx;
  Eigen::Isometry3d b = fx.r.half_sitting_base;
  Eigen::VectorXd q = fx.r.half_sitting;
  IkTargets t = fx.targetsAt(b, q);
  t.sole[1].translation().x() += 2.0;  // two metres of stride
  const IkResult r = fx.ik.solve(t, b, q);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(std::isfinite(r.residual));
  EXPECT_TRUE(q.allFinite());
  EXPECT_TRUE(b.matrix().allFinite());
  EXPECT_TRUE(r.limited);  // the knee straightens against its limit
  for (int k = 0; k < fx.r.model.nq(); ++k) {
    EXPECT_GE(q[k], fx.r.model.qJoint(k).lower - 1e-12);
    EXPECT_LE(q[k], fx.r.model.qJoint(k).upper + 1e-12);
  }
  // the closest pose: the residual is smaller than doing nothing
  Eigen::Isometry3d b0 = fx.r.half_sitting_base;
  Eigen::VectorXd q0 = fx.r.half_sitting;
  const IkTargets start = fx.targetsAt(b0, q0);
  EXPECT_LT(r.residual, (start.sole[1].translation() - t.sole[1].translation()).norm());
}

}  // namespace
}  // namespace walker
