// The static joint torques and the planned ground reaction they balance: checked against the
// Jacobian form of the equations of motion, against the floating base's equilibrium, and in
// Bullet (the servo's sag under the robot's weight).
#include "walker/robot/static_torques.h"

#include <random>

#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"
#include "physics/humanoid.h"

namespace walker {
namespace {

struct Fixture {
  walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  RobotData d{r.model};
  StaticTorques statics{r.model, 9.81};

  // Half-sitting: the kinematics in d, both soles in s; returns the CoM.
  Eigen::Vector3d standing(SoleOnGround s[2]) {
    forwardKinematics(r.model, r.half_sitting_base, r.half_sitting, d);
    soles(s);
    return centerOfMass(r.model, d);
  }
  // Both soles where the configuration puts them.
  void soles(SoleOnGround s[2]) {
    for (int f = 0; f < 2; ++f) s[f] = r.sole(f, d);
  }
  // The generalized force of gravity and the contacts, -(sum_b J_b^T m_b g + sum_c J_c^T f_c),
  // from the model's Jacobians: its base rows are what the floating base lacks to stand still,
  // its joint rows the torques that hold the joints.
  Eigen::VectorXd generalized(const ContactForce* c, int n) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(r.model.nv());
    for (size_t b = 0; b < r.model.links().size(); ++b) {
      const auto& l = r.model.links()[b];
      if (l.mass == 0) continue;
      frameJacobian(r.model, d, static_cast<int>(b), l.com);
      tau -= d.J.topRows<3>().transpose() * Eigen::Vector3d(0, 0, -9.81 * l.mass);
    }
    for (int k = 0; k < n; ++k) {
      frameJacobian(r.model, d, c[k].link, d.pose[c[k].link].inverse() * c[k].point);
      tau -= d.J.topRows<3>().transpose() * c[k].force;
    }
    return tau;
  }
};

TEST(StaticTorques, AreTheJointRowsOfTheJacobianForm) {
  Fixture fx;
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = fx.r.half_sitting;
    for (int k = 0; k < fx.r.model.nq(); ++k) q[k] += 0.3 * N(rng);
    Eigen::Isometry3d base = fx.r.half_sitting_base;
    base.linear() = (Eigen::AngleAxisd(N(rng), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2 * N(rng), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    base.translation() += Eigen::Vector3d(N(rng), N(rng), 0.1 * N(rng));
    forwardKinematics(fx.r.model, base, q, fx.d);
    ContactForce c[2];
    for (int f = 0; f < 2; ++f) {
      c[f].link = fx.r.feet[f].link_index;
      c[f].point = fx.d.pose[c[f].link] * (fx.r.feet[f].center + Eigen::Vector3d(0.05 * N(rng), 0.05 * N(rng), 0));
      c[f].force = Eigen::Vector3d(50 * N(rng), 50 * N(rng), 300 + 100 * N(rng));
    }
    const Eigen::VectorXd tau = fx.statics.compute(fx.d, c, 2);
    const Eigen::VectorXd ref = fx.generalized(c, 2);
    EXPECT_LT((tau - ref.tail(fx.r.model.nq())).lpNorm<Eigen::Infinity>(), 1e-9 * (1 + ref.lpNorm<Eigen::Infinity>()))
        << trial;
  }
}

TEST(StaticTorques, TheGroundReactionUnderTheComHoldsTheFloatingBaseStill) {
  // At rest on both soles, the planned reaction balances the weight: what the floating base
  // lacks (the base rows of the generalized force) is the weight's moment about the CoP, zero
  // when the CoP is below the CoM.
  Fixture fx;
  SoleOnGround s[2];
  const Eigen::Vector3d com = fx.standing(s);
  const bool both[2] = {true, true};
  const Eigen::Vector3d weight(0, 0, -9.81 * fx.r.model.mass());
  for (const Eigen::Vector2d& off : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.01, 0.03), Eigen::Vector2d(-0.02, -0.06)}) {
    const Eigen::Vector2d cop = com.head<2>() + off;
    ContactForce c[2];
    ASSERT_EQ(groundReaction(fx.r.model.mass(), 9.81, Eigen::Vector3d::Zero(), cop, s, both, c), 2);
    const Eigen::VectorXd g = fx.generalized(c, 2);
    EXPECT_LT(g.head<3>().norm(), 1e-9);  // the forces balance
    const Eigen::Vector3d lever = com - Eigen::Vector3d(cop.x(), cop.y(), s[0].pose.translation().z());
    EXPECT_LT((g.segment<3>(3) + lever.cross(weight)).norm(), 1e-7) << off.transpose();
    if (off.isZero()) {
      EXPECT_LT(g.head<6>().norm(), 1e-7);
    }
  }
}

TEST(GroundReaction, SharesTheWeightByWhereTheCopIs) {
  Fixture fx;
  SoleOnGround s[2];
  fx.standing(s);
  const double M = fx.r.model.mass();
  const Eigen::Vector3d acc(0.4, -0.2, 0.0);
  const bool both[2] = {true, true}, left[2] = {true, false}, right[2] = {false, true};
  const Eigen::Vector2d cl = s[0].pose.translation().head<2>(), cr = s[1].pose.translation().head<2>();
  ContactForce c[2];
  for (double a = -0.2; a <= 1.2; a += 0.05) {
    const Eigen::Vector2d cop = cr + a * (cl - cr) + Eigen::Vector2d(0.02, 0.0);
    ASSERT_EQ(groundReaction(M, 9.81, acc, cop, s, both, c), 2);
    // together: the LIPM's reaction, acting at the CoP
    const Eigen::Vector3d F = c[0].force + c[1].force;
    EXPECT_LT((F - M * (acc + Eigen::Vector3d(0, 0, 9.81))).norm(), 1e-9);
    const Eigen::Vector2d p = (c[0].force.z() * c[0].point.head<2>() + c[1].force.z() * c[1].point.head<2>()) / F.z();
    EXPECT_LT((p - cop).norm(), 1e-9) << a;
    // a CoP on one sole puts all the weight on it
    if (s[0].distance(cop) == 0) {
      EXPECT_NEAR(c[1].force.z(), 0.0, 1e-9) << a;
    }
    if (s[1].distance(cop) == 0) {
      EXPECT_NEAR(c[0].force.z(), 0.0, 1e-9) << a;
    }
    EXPECT_GE(c[0].force.z(), 0.0);
    EXPECT_GE(c[1].force.z(), 0.0);
  }
  ASSERT_EQ(groundReaction(M, 9.81, acc, cl, s, left, c), 1);
  EXPECT_EQ(c[0].link, s[0].link);
  ASSERT_EQ(groundReaction(M, 9.81, acc, cr, s, right, c), 1);
  EXPECT_EQ(c[0].link, s[1].link);
  const bool none[2] = {false, false};
  EXPECT_EQ(groundReaction(M, 9.81, acc, cr, s, none, c), 0);
}

TEST(StaticTorques, AreWhatBulletsServoEndsUpApplyingAtRest) {
  // The robot standing on both soles in Bullet with the torque PD alone (no implicit damping,
  // which would hold the joints by itself): once it has settled (3 s: the solver's contact
  // impulses, warm-started from step to step, converge over the steps), each joint's PD torque is
  // the static torque of its posture with the CoP below the CoM, up to the few millimetres the
  // settled posture and its real CoP differ from the model's.
  Fixture fx;
  SoleOnGround s[2];
  const Eigen::Vector3d com = fx.standing(s);
  const bool both[2] = {true, true};
  ContactForce c[2];
  groundReaction(fx.r.model.mass(), walker::kStandardGravity, Eigen::Vector3d::Zero(), com.head<2>(), s, both, c);
  const Eigen::VectorXd tau = fx.statics.compute(fx.d, c, 2);
  physics::PhysicsParams pd = fx.r.physics;
  pd.motor_damping = 0;
  const auto links = fx.r.footLinks();
  physics::Humanoid h(fx.r.model, links.data(), pd, fx.r.half_sitting_base, fx.r.half_sitting);
  h.setTargets(fx.r.half_sitting, Eigen::VectorXd::Zero(fx.r.model.nq()));
  for (int k = 0; k < 3000; ++k) h.step();
  EXPECT_GT(tau.lpNorm<Eigen::Infinity>(), 30.0);  // the knees carry the robot
  for (int k = 0; k < fx.r.model.nq(); ++k)
    EXPECT_NEAR(h.torques()[k], tau[k], 1.5) << fx.r.model.qJoint(k).name;
}

}  // namespace
}  // namespace walker
