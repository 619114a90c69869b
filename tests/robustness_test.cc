// Safety prevails for any command: random teleoperation far beyond what the walker can do,
// changing every 50 ms to every 3 s, never makes the plan diverge, a QP fail or the planned
// CoP leave the sole by more than the relaxation's 8 mm; the MPC plans for the command
// saturated to what the walker can do; a non-finite command is refused.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/random_teleop.h"

namespace walker {
namespace {

TEST(ReferenceLimits, AreWhatTheStepTimingThePlacementPolygonAndTheFeetAngleAllow) {
  const ReferenceLimits l = ReferenceLimits::of(WalkerParams{});
  EXPECT_NEAR(l.vx_forward, 0.28 / 0.8, 1e-12);   // the longest step, once per step period
  EXPECT_NEAR(l.vx_backward, 0.28 / 0.8, 1e-12);
  EXPECT_NEAR(l.vy, (0.4 - 0.2) / 1.6, 1e-12);    // a wide step out, a narrow one in
  EXPECT_NEAR(l.wz, 0.35 / 0.8, 1e-12);           // feet_angle_max per step
  const VelocityCommand c = l.clamp({1e308, -0.05, -7.0});  // each axis alone
  EXPECT_EQ(c.vx, l.vx_forward);
  EXPECT_EQ(c.vy, -0.05);
  EXPECT_EQ(c.wz, -l.wz);
  // all at once: in units of each limit inside the unit ball, along the clamped command
  const VelocityCommand s = l.saturate({1e308, -0.05, -7.0});
  const double r = std::sqrt(1.0 + 0.4 * 0.4 + 1.0);
  EXPECT_NEAR(s.vx, l.vx_forward / r, 1e-15);
  EXPECT_NEAR(s.vy, -0.05 / r, 1e-15);
  EXPECT_NEAR(s.wz, -l.wz / r, 1e-15);
  const VelocityCommand back = l.saturate({-1.0, 0.0, 1.0});  // the command that threw the robot
  EXPECT_NEAR(back.vx, -l.vx_backward / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(back.wz, l.wz / std::sqrt(2.0), 1e-15);
  // inside the ball: as given, bit for bit
  for (const VelocityCommand& in : {VelocityCommand{0.25, 0.0, -0.15708}, VelocityCommand{0.35, 0.0, 0.0},
                                    VelocityCommand{0.0, -0.125, 0.0}, VelocityCommand{-0.2, 0.05, 0.3}}) {
    const VelocityCommand out = l.saturate(in);
    EXPECT_EQ(out.vx, in.vx);
    EXPECT_EQ(out.vy, in.vy);
    EXPECT_EQ(out.wz, in.wz);
  }
}

TEST(ReferenceLimits, TheWalkingReferenceRampsToTheSaturatedCommandAtItsAccelerations) {
  // commands flipping every 50 ms between extremes: the reference the MPC plans for changes
  // by at most ref_accel T in (vx, vy) and ref_yaw_accel T in wz per sample, along the line to
  // the saturated command (a diagonal keeps its direction), and meets it exactly when held
  const WalkerParams p;
  EXPECT_EQ(p.ref_accel, 0.5);
  EXPECT_EQ(p.ref_yaw_accel, 1.0);
  const ReferenceLimits l = ReferenceLimits::of(p);
  const VelocityCommand d = l.approach({0, 0, 0}, {0.3, 0.4, -2.0}, 0.1);
  EXPECT_NEAR(d.vx, 0.03, 1e-15);
  EXPECT_NEAR(d.vy, 0.04, 1e-15);
  EXPECT_NEAR(d.wz, -0.1, 1e-15);
  PatternGenerator pg(p);
  test::RandomTeleop s;
  s.seed = 11;
  VelocityCommand last = pg.walkingCommand();
  int moved = 0;
  for (int64_t n = 0; n <= 20000; ++n) {
    pg.setCommand(n < 15000 ? s.at(n, p.control_dt) : VelocityCommand{0.9, -0.9, 0.9});
    pg.tick();
    if (n % p.ticksPerSample() != 0) {
      ASSERT_EQ(pg.walkingCommand().vx, last.vx) << n;  // it changes at samples only
      continue;
    }
    const VelocityCommand& w = pg.walkingCommand();
    ASSERT_LE(std::hypot(w.vx - last.vx, w.vy - last.vy), p.ref_accel * p.T + 1e-12) << n;
    ASSERT_LE(std::abs(w.wz - last.wz), p.ref_yaw_accel * p.T + 1e-12) << n;
    moved += std::hypot(w.vx - last.vx, w.vy - last.vy) > 0.9 * p.ref_accel * p.T;
    last = w;
  }
  EXPECT_GT(moved, 50);  // the ramp was at its limit often, not idle
  const VelocityCommand& w = pg.walkingCommand(), &a = pg.saturatedCommand();
  EXPECT_EQ(w.vx, a.vx);  // held for 5 s: reached
  EXPECT_EQ(w.vy, a.vy);
  EXPECT_EQ(w.wz, a.wz);
  const VelocityCommand held = l.saturate({0.9, -0.9, 0.9});
  EXPECT_EQ(a.vx, held.vx);
  EXPECT_EQ(a.vy, held.vy);
  EXPECT_NEAR(std::pow(a.vx / l.vx_forward, 2) + std::pow(a.vy / l.vy, 2) + std::pow(a.wz / l.wz, 2), 1.0, 1e-12);
}

TEST(ReferenceLimits, ARampThroughZeroIsNoStop) {
  // 0.05 m/s forward, then as much back: the ramp (0.05 a sample) meets zero exactly at the
  // second sample on its way back, where the walker must go on walking (taking it for a stop
  // once restarted the gait in the middle of random teleop: QP failures and the CoP 8 cm out)
  const WalkerParams p;
  PatternGenerator pg(p);
  for (int n = 0; n <= 3000; ++n) {
    pg.setCommand({n < p.ticksPerSample() ? 0.05 : -0.05, 0.0, 0.0});
    pg.tick();
    if (n % p.ticksPerSample() != 0) continue;
    if (n == p.ticksPerSample()) {
      EXPECT_TRUE(pg.walkingCommand().isZero());
    }
    EXPECT_TRUE(pg.lastSample().walking) << n;
    EXPECT_FALSE(pg.lastSample().fallback) << n;
  }
  // a stop ramps down, walking until the reference is zero: -0.2 to 0 in four samples
  for (int n = 0; n < 10 * p.ticksPerSample(); ++n) {
    pg.setCommand({-0.2, 0.0, 0.0});
    pg.tick();
  }
  const auto sample = [&] {
    for (int n = 0; n < p.ticksPerSample(); ++n) pg.tick();
  };
  pg.setCommand({});
  for (int k = 1; k <= 3; ++k) {
    sample();
    EXPECT_NEAR(pg.walkingCommand().vx, -0.2 + 0.05 * k, 1e-12);
    EXPECT_TRUE(pg.lastSample().walking) << k;
  }
  sample();
  EXPECT_TRUE(pg.walkingCommand().isZero());
  EXPECT_FALSE(pg.lastSample().walking);
}

TEST(AnyCommand, ANonFiniteCommandIsRefused) {
  PatternGenerator pg{WalkerParams{}};
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(pg.setCommand({nan, 0, 0}), std::invalid_argument);
  EXPECT_THROW(pg.setCommand({0, inf, 0}), std::invalid_argument);
  EXPECT_THROW(pg.setCommand({0, 0, -inf}), std::invalid_argument);
  EXPECT_TRUE(pg.command().isZero());  // the refused command did not replace the last one
}

TEST(AnyCommand, AnAbsurdSpeedIsSaturatedAndThePlanStaysFinite) {
  WalkerParams p;
  PatternGenerator pg(p);
  pg.setCommand({1e308, -1e8, 1e300});
  EXPECT_TRUE(pg.saturated());
  for (int n = 0; n <= 5000; ++n) {
    const WalkingReference& r = pg.tick();
    ASSERT_TRUE(test::finite(r)) << n;
    ASSERT_LT(r.com_vel.head<2>().norm(), 1.0) << n;
    if (n % p.ticksPerSample() == 0) {
      ASSERT_FALSE(pg.lastSample().fallback) << n;
      ASSERT_TRUE(pg.lastSample().saturated) << n;
    }
  }
}

TEST(AnyCommand, ThreeOrdinaryCommandsThatOnceMadeThePlanDivergeAreWalked) {
  // -0.30/0.08/-0.34, then 0.01/-0.45/0.11, then 0.08/0.76/-0.50: the last one, sideways six
  // times faster than any step allows while turning, sent the CoM to 8.5e6 m/s
  WalkerParams p;
  PatternGenerator pg(p);
  double vmax = 0, cop = 0;
  for (int n = 0; n <= 8000; ++n) {
    const double t = n * p.control_dt;
    pg.setCommand(t < 1.0 ? VelocityCommand{-0.30, 0.08, -0.34}
                  : t < 2.0 ? VelocityCommand{0.01, -0.45, 0.11} : VelocityCommand{0.08, 0.76, -0.50});
    const WalkingReference& r = pg.tick();
    vmax = std::max(vmax, r.com_vel.head<2>().norm());
    cop = std::max(cop, r.copOutside(pg.copPolygons()));
    if (n % p.ticksPerSample() == 0) {
      ASSERT_FALSE(pg.lastSample().fallback) << t;
    }
  }
  EXPECT_LT(vmax, 0.5);
  EXPECT_LT(cop, 0.008);
  EXPECT_GT(pg.footsteps().size(), 8u);  // it walks on
}

// 200 sessions of 20 s: a new command every 50 ms, 200 ms, 1 s or 3 s, vx and vy in
// [-1, 1] m/s, wz in [-1.5, 1.5] rad/s. (bench_robustness runs 10,000.)
class RandomTeleopSessions : public ::testing::TestWithParam<int> {};

TEST_P(RandomTeleopSessions, NeverDivergeNeverFailAQpAndKeepTheCopInTheSole) {
  const double holds[] = {0.05, 0.2, 1.0, 3.0};
  for (int k = 0; k < 25; ++k) {
    test::RandomTeleop s;
    s.seed = static_cast<uint64_t>(GetParam() * 25 + k + 1);
    s.hold = holds[s.seed % 4];
    const test::Outcome o = test::drive(s);
    SCOPED_TRACE("seed " + std::to_string(s.seed) + ", a command every " + std::to_string(s.hold) + " s");
    EXPECT_EQ(o.nonfinite, 0);
    EXPECT_EQ(o.qp_failures, 0);
    EXPECT_EQ(o.samples, 201);
    EXPECT_LT(o.max_com_speed, 1.0);      // twice the fastest the walker goes
    EXPECT_LE(o.max_cop_outside, 0.008);  // the relaxation's most
    EXPECT_LT(o.worst_kkt, 1e-6);
    EXPECT_TRUE(o.within_limits);
  }
}
INSTANTIATE_TEST_SUITE_P(EightBatches, RandomTeleopSessions, ::testing::Range(0, 8));

}  // namespace
}  // namespace walker
