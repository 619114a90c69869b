// The controller on the robot model alone (no physics): its servo targets put the model where
// the walker's reference says, the stabiliser moves the CoM target against the DCM error, the
// feed-forward torques are the statics of the planned ground reaction, and the foot feedback
// re-anchors the stance sole once per single support.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"
#include "walker/control/controller.h"
#include "walker/mpc/pattern_generator.h"

namespace walksim {
namespace {

struct Fixture : ::testing::Test {
  const RobotDescription robot = loadRobot(defaultRobotPath());
  walker::WalkerParams params = [this] {
    walker::WalkerParams p;
    adaptToRobot(robot, p, {});
    return p;
  }();
  static constexpr double dt = 0.001;
  static ControllerOptions withoutStabilizer() {
    ControllerOptions o;
    o.stabilizer = false;
    return o;
  }

  // The model's CoM on the controller's last solution.
  Eigen::Vector3d solvedCom(const WholeBodyController& c) const {
    walker::RobotData d(robot.model);
    walker::forwardKinematics(robot.model, c.ikBase(), c.targets().q, d);
    return walker::centerOfMass(robot.model, d);
  }
};

// Walks the walker forward open loop and checks every 10th tick of the first 2 s: the targets,
// put into the model by forward kinematics, meet the reference.
TEST_F(Fixture, TheTargetsPutTheModelWhereTheReferenceSays) {
  WholeBodyController c(robot, params, withoutStabilizer());
  walker::PatternGenerator pg(params, startPose(robot));
  pg.setCommand({0.2, 0.0, 0.1});
  walker::RobotData d(robot.model);
  Eigen::VectorXd q_prev = robot.half_sitting;
  for (int n = 0; n <= 2000; ++n) {
    const walker::WalkingReference& r = pg.tick();
    const ServoTargets& s = c.track(r, r.com, r.com_vel, dt);
    ASSERT_TRUE(c.ikResult().converged) << "tick " << n;
    // the feed-forward velocity is the change of the target over the tick
    for (int k = 0; k < robot.model.nq(); ++k) EXPECT_NEAR(s.dq[k], (s.q[k] - q_prev[k]) / dt, 1e-9);
    q_prev = s.q;
    if (n % 10) continue;
    walker::forwardKinematics(robot.model, c.ikBase(), s.q, d);
    EXPECT_LT((walker::centerOfMass(robot.model, d) - r.com).norm(), 1e-5) << n;
    EXPECT_NEAR(walksim::yawOf(d.pose[robot.trunk_index].linear()), r.trunk_yaw, 1e-5) << n;
    for (int f = 0; f < 2; ++f) {
      const Eigen::Isometry3d sole = robot.sole(f, d).pose;
      EXPECT_LT((sole.translation() - Eigen::Vector3d(r.foot[f].x, r.foot[f].y, r.foot[f].z)).norm(), 1e-5) << n;
      EXPECT_NEAR(walksim::yawOf(sole.linear()), r.foot[f].yaw, 1e-5) << n;
      EXPECT_NEAR(sole.linear()(2, 2), 1.0, 1e-9) << n;  // flat
    }
  }
  EXPECT_GT(pg.footsteps().size(), 3u);  // it walked
}

TEST_F(Fixture, ASoleAlreadyOffTheGroundAtLiftOffIsHeldThereUntilTheSwingRisesPastIt) {
  // Measured 0.3 mm above the ground when its swing starts, the swing sole's target stays at
  // 0.3 mm (not pulled back down to the plan's z = 0) until the swing trajectory passes it,
  // then follows the plan; measured 2 mm up (the foot rolling on its toe), the hold is 0.5 mm;
  // the stance sole always follows the plan.
  for (const double lifted : {0.0003, 0.002}) {
    WholeBodyController c(robot, params, withoutStabilizer());
    walker::PatternGenerator pg(params, startPose(robot));
    pg.setCommand({0.2, 0.0, 0.0});
    walker::RobotData d(robot.model);
    int swing = -1, held = 0, followed = 0;
    for (int n = 0; n <= 2000; ++n) {
      const walker::WalkingReference& r = pg.tick();
      Eigen::Vector4d sole[2];
      for (int f = 0; f < 2; ++f) sole[f] = Eigen::Vector4d(r.foot[f].x, r.foot[f].y, r.foot[f].z + lifted, r.foot[f].yaw);
      c.measureSoles(sole);
      const ServoTargets& s = c.track(r, r.com, r.com_vel, dt);
      if (swing < 0 && r.foot[0].contact != r.foot[1].contact) swing = r.foot[0].contact ? 1 : 0;
      if (swing < 0) continue;
      walker::forwardKinematics(robot.model, c.ikBase(), s.q, d);
      const double stance_z = robot.sole(1 - swing, d).pose.translation().z(), z = robot.sole(swing, d).pose.translation().z();
      EXPECT_NEAR(stance_z, r.foot[1 - swing].z, 1e-5) << n;
      if (r.foot[swing].contact) break;  // the first swing has landed
      const double hold = std::min(lifted, kLiftOffHold);
      if (r.foot[swing].z < hold - 1e-9 && followed == 0) {
        EXPECT_NEAR(z, hold, 1e-5) << n;
        ++held;
      } else {
        EXPECT_NEAR(z, r.foot[swing].z, 1e-5) << n;
        ++followed;
      }
    }
    EXPECT_GT(held, 5) << lifted;
    EXPECT_GT(followed, 100) << lifted;
  }
}

TEST_F(Fixture, TheStabiliserMovesTheComTargetBackAgainstTheDcmError) {
  WholeBodyController on(robot, params, {}), off(robot, params, {false, true, true});
  ASSERT_TRUE(on.stabilizing());
  ASSERT_FALSE(off.stabilizing());
  walker::PatternGenerator pg(params, startPose(robot));
  const walker::WalkingReference& r = pg.tick();  // at rest, in double support
  const Eigen::Vector3d ahead = r.com + Eigen::Vector3d(0.01, -0.004, 0.0);
  for (int n = 0; n < 50; ++n) {  // measured 1 cm ahead and 4 mm to the right, at rest
    on.track(r, ahead, Eigen::Vector3d::Zero(), dt);
    off.track(r, ahead, Eigen::Vector3d::Zero(), dt);
  }
  const Eigen::Vector3d moved = solvedCom(on) - r.com;
  EXPECT_NEAR(moved.x(), -robot.stabilizer.gain * 0.01, 1e-5);
  EXPECT_NEAR(moved.y(), robot.stabilizer.gain * 0.004, 1e-5);
  EXPECT_NEAR(moved.z(), 0.0, 1e-5);
  EXPECT_LT((solvedCom(off) - r.com).norm(), 1e-5);  // without it the plan is taken as it is
}

TEST_F(Fixture, TheFeedForwardIsTheStaticsOfThePlannedGroundReaction) {
  WholeBodyController ff(robot, params, {false, true, true}), pd(robot, params, {false, true, false});
  walker::PatternGenerator pg(params, startPose(robot));
  pg.setCommand({0.2, 0.0, 0.0});
  walker::StaticTorques statics(robot.model, walker::kStandardGravity);
  int single = 0;
  for (int n = 0; n <= 1500; ++n) {
    const walker::WalkingReference& r = pg.tick();
    const ServoTargets& a = ff.track(r, r.com, r.com_vel, dt);
    const ServoTargets& b = pd.track(r, r.com, r.com_vel, dt);
    EXPECT_EQ(a.q, b.q);  // the same posture, with or without the torques
    EXPECT_EQ(b.tau.norm(), 0.0);
    if (n % 50) continue;
    // the reaction M (c'' + g) at the planned CoP, on the soles the plan has on the ground
    walker::SoleOnGround soles[2] = {robot.sole(0, ff.ikData()), robot.sole(1, ff.ikData())};
    const bool contact[2] = {r.foot[0].contact, r.foot[1].contact};
    walker::ContactForce cf[2];
    const int nc = walker::groundReaction(robot.model.mass(), walker::kStandardGravity, r.com_acc, r.cop, soles, contact, cf);
    EXPECT_EQ(nc, contact[0] + contact[1]);
    single += nc == 1;
    EXPECT_LT((a.tau - statics.compute(ff.ikData(), cf, nc)).norm(), 1e-9) << n;
    // the stance knee carries the robot's weight: tens of newton-metres
    EXPECT_GT(a.tau.norm(), 10.0) << n;
  }
  EXPECT_GT(single, 5);
}

TEST_F(Fixture, HoldKeepsTheHalfSittingPostureWithNothingFedForward) {
  WholeBodyController c(robot, params, {});
  walker::PatternGenerator pg(params, startPose(robot));
  pg.setCommand({0.2, 0.0, 0.0});
  for (int n = 0; n < 300; ++n) c.track(pg.tick(), pg.reference().com, pg.reference().com_vel, dt);
  const ServoTargets& s = c.hold();
  EXPECT_EQ(s.q, robot.half_sitting);
  EXPECT_EQ(s.dq.norm(), 0.0);
  EXPECT_EQ(s.tau.norm(), 0.0);
  EXPECT_EQ(c.ikResult().residual, 0.0);
}

// The foot feedback: the walker's reference of the stance sole, after the sample that takes a
// measurement `shift` away from the plan, with and without the feedback.
struct FeedbackRun {
  std::vector<walker::WalkingReference> refs;
  std::vector<int64_t> taken;  // the ticks at which the feedback changed the plan
};

FeedbackRun walkWithFeedback(const RobotDescription& robot, const walker::WalkerParams& params, bool feedback,
                             const Eigen::Vector4d& shift) {
  ControllerOptions o;
  o.foot_feedback = feedback;
  const WholeBodyController c(robot, params, o);
  walker::PatternGenerator pg(params, startPose(robot));
  pg.setCommand({0.2, 0.0, 0.0});
  FeedbackRun run;
  for (int64_t n = 0; n <= 2500; ++n) {
    // the robot's soles measured where the plan has them, moved by `shift`
    const walker::WalkingReference& now = pg.reference();
    Eigen::Vector4d sole[2];
    for (int f = 0; f < 2; ++f)
      sole[f] = Eigen::Vector4d(now.foot[f].x, now.foot[f].y, now.foot[f].z, now.foot[f].yaw) + shift;
    const walker::SupportState before = pg.support();
    if (const auto fb = c.footFeedback(pg, n, sole)) pg.setMeasuredFoot(fb->foot, fb->measured);
    run.refs.push_back(pg.tick());
    if (n % params.ticksPerSample() == 0 && before.phase == walker::SupportPhase::Single &&
        before.start == n / params.ticksPerSample() - 1)
      run.taken.push_back(n);
  }
  return run;
}

TEST_F(Fixture, TheFootFeedbackReanchorsTheStanceSoleOncePerSingleSupport) {
  const Eigen::Vector4d shift(0.004, -0.003, 0.0, 0.01);
  const FeedbackRun plain = walkWithFeedback(robot, params, false, Eigen::Vector4d::Zero());
  const FeedbackRun off = walkWithFeedback(robot, params, false, shift);
  const FeedbackRun on = walkWithFeedback(robot, params, true, shift);
  // without it the measurement changes nothing
  for (size_t n = 0; n < plain.refs.size(); ++n) ASSERT_EQ(off.refs[n].com, plain.refs[n].com) << n;
  // with it: nothing changes before the first single support's first sample, which moves the
  // stance sole towards its measurement; the plan then differs
  ASSERT_GE(on.taken.size(), 3u);
  const int64_t first = on.taken.front();
  for (int64_t n = 0; n < first; ++n) ASSERT_EQ(on.refs[n].com, plain.refs[n].com) << n;
  const int tps = params.ticksPerSample();
  const walker::Phase phase = on.refs[first].phase;
  ASSERT_NE(phase, walker::Phase::Double);
  const int stance = phase == walker::Phase::Left ? 0 : 1;
  const auto& a = on.refs[first + tps].foot[stance];
  const auto& b = plain.refs[first + tps].foot[stance];
  EXPECT_NEAR(a.x - b.x, shift[0], 1e-9);
  EXPECT_NEAR(a.y - b.y, shift[1], 1e-9);
  EXPECT_NEAR(a.yaw - b.yaw, shift[3], 1e-9);
  // once per single support: the ticks taken are a step period apart
  const int64_t period = std::llround(params.step_period / params.control_dt);
  for (size_t k = 1; k < on.taken.size(); ++k) EXPECT_EQ(on.taken[k] - on.taken[k - 1], period);
}

// When the walker replans from the measured CoM (WalkingReference::replanned) its CoM jumps;
// the IK's target does not: it glides from where it was to the new plan over one sample period
// (100 ticks), and gets there.
TEST_F(Fixture, AReplannedCoMIsGlidedToNotJumpedTo) {
  WholeBodyController c(robot, params, withoutStabilizer());
  walker::PatternGenerator pg(params, startPose(robot));
  walker::WalkingReference r = pg.tick();
  c.track(r, r.com, r.com_vel, dt);
  const Eigen::Vector3d before = solvedCom(c);
  r.com.x() += 0.03;  // the plan, moved 3 cm at a replanning sample
  r.replanned = true;
  c.track(r, r.com, r.com_vel, dt);
  EXPECT_LT((solvedCom(c) - before).norm(), 1e-5);  // no jump on that tick
  r.replanned = false;
  double worst_step = 0;
  Eigen::Vector3d last = solvedCom(c);
  for (int n = 1; n < 100; ++n) {
    c.track(r, r.com, r.com_vel, dt);
    worst_step = std::max(worst_step, (solvedCom(c) - last).norm());
    last = solvedCom(c);
  }
  EXPECT_LT(worst_step, 1.6 * 0.03 / 100);  // a smoothstep's steepest, 1.5 times the mean
  c.track(r, r.com, r.com_vel, dt);
  EXPECT_LT((solvedCom(c) - r.com).norm(), 1e-5);  // there
}

}  // namespace
}  // namespace walksim
