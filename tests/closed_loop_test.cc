// What closes the loop between the walker and a robot: the DCM stabiliser and the foot
// feedback (PatternGenerator::setMeasuredFoot).
#include <cmath>

#include <gtest/gtest.h>

#include "walker/control/dcm_stabilizer.h"
#include "walker/mpc/pattern_generator.h"
#include "tests/kkt.h"

namespace walker {
namespace {

TEST(DcmStabilizer, OnThePlanItDoesNothingAheadOfItItPullsBackClamped) {
  DcmStabilizerParams p;  // gain 0.6, clamp 5 cm
  DcmStabilizer on(p, 0.81, 9.81), ahead(p, 0.81, 9.81), far(p, 0.81, 9.81);
  const double dt = 0.001, omega = std::sqrt(9.81 / 0.81);
  const Eigen::Vector2d c(0.1, 0.02), v(0.2, -0.05);
  Eigen::Vector2d d_on, d_ahead, d_far;
  for (int k = 0; k < 200; ++k) {  // long enough for the velocity filter (10 ms) to settle
    d_on = on.offset(c, v, c, v, dt);
    d_ahead = ahead.offset(c + Eigen::Vector2d(0.01, 0), v + Eigen::Vector2d(0, 0.02), c, v, dt);
    d_far = far.offset(c + Eigen::Vector2d(0.5, 0.5), v, c, v, dt);
  }
  EXPECT_LT(d_on.norm(), 1e-8);  // what is left of the filter's start from rest
  // the DCM error is (0.01, 0.02 / omega): the offset is -gain times it
  EXPECT_NEAR(d_ahead.x(), -0.6 * 0.01, 1e-9);
  EXPECT_NEAR(d_ahead.y(), -0.6 * 0.02 / omega, 1e-9);
  EXPECT_NEAR(d_far.norm(), p.max_offset, 1e-12);
  EXPECT_GT(0.0, d_far.x());
}

TEST(DcmStabilizer, OneTickOfContactChatterInTheVelocityIsFiltered) {
  DcmStabilizerParams p;
  DcmStabilizer s(p, 0.81, 9.81);
  const Eigen::Vector2d z(0, 0);
  const Eigen::Vector2d d = s.offset(z, Eigen::Vector2d(1.0, 0), z, z, 0.001);  // a 1 m/s spike
  // through the low-pass: dt / (tau + dt) of it, about 9%
  EXPECT_NEAR(d.x(), -0.6 * (0.001 / 0.011) * 1.0 / std::sqrt(9.81 / 0.81), 1e-12);
}

// The vertical strategy: the CoM target rises by lift_gain per metre of DCM error beyond
// lift_deadband, up to max_lift, through a first-order low-pass of lift_time; within the band, or
// with max_lift at its default 0, it never rises, and it comes back down with the error.
TEST(DcmStabilizer, TheCoMRisesOnlyBeyondItsBandByItsGainUpToItsCapAndComesBackDown) {
  DcmStabilizerParams p;
  EXPECT_EQ(p.max_lift, 0.0);  // off unless the robot description sets it
  DcmStabilizer off(p, 0.81, 9.81);
  p.max_lift = 0.04;
  DcmStabilizer inside(p, 0.81, 9.81), beyond(p, 0.81, 9.81), far(p, 0.81, 9.81);
  const double dt = 0.001, a = dt / (p.lift_time + dt);
  const Eigen::Vector2d c(0.1, 0.02), z(0, 0);
  // the first tick: the low-pass's first step toward gain x (error - band)
  beyond.offset(c + Eigen::Vector2d(0.1, 0), z, c, z, dt);
  EXPECT_NEAR(beyond.lift(), a * 0.2 * (0.1 - 0.03), 1e-15);
  for (int k = 1; k < 1000; ++k) {  // 20 time constants
    off.offset(c + Eigen::Vector2d(1.0, 0), z, c, z, dt);
    inside.offset(c + Eigen::Vector2d(0.0, 0.029), z, c, z, dt);
    beyond.offset(c + Eigen::Vector2d(0.1, 0), z, c, z, dt);
    far.offset(c + Eigen::Vector2d(1.0, 1.0), z, c, z, dt);
  }
  EXPECT_EQ(off.lift(), 0.0);
  EXPECT_EQ(inside.lift(), 0.0);
  EXPECT_NEAR(beyond.lift(), 0.2 * (0.1 - 0.03), 1e-9);
  EXPECT_NEAR(far.lift(), p.max_lift, 1e-9);
  for (int k = 0; k < 1000; ++k) far.offset(c, z, c, z, dt);  // back on the plan
  EXPECT_LT(far.lift(), 1e-9);
  EXPECT_GE(far.lift(), 0.0);
}

struct Walk {
  std::vector<WalkingReference> refs;
  std::vector<Footstep> steps;
};

// Walks forward 3 s; at `at` (a sample tick) tells the walker `foot` is at its planned pose
// moved by `shift`.
Walk walk(int64_t at, Foot foot, const FootPose& shift) {
  const WalkerParams p;
  PatternGenerator pg(p);
  pg.setCommand({0.2, 0.0, 0.0});
  Walk r;
  for (int64_t n = 0; n <= 3000; ++n) {
    if (n == at) {
      const FootReference& f = pg.reference().foot[static_cast<int>(foot)];
      pg.setMeasuredFoot(foot, {f.x + shift.x, f.y + shift.y, f.yaw + shift.yaw});
    }
    r.refs.push_back(pg.tick());
    EXPECT_EQ(pg.lastSample().status, QpStatus::Optimal) << "tick " << n;
  }
  r.steps = pg.footsteps();
  return r;
}

TEST(FootFeedback, AStanceSoleGlidesToItsMeasuredPoseAndTheNextStepsArePlannedFromThere) {
  const WalkerParams p;
  const int tps = p.ticksPerSample();
  const Walk plain = walk(-1, Foot::Left, {});
  // find a sample inside a single support, and its stance foot
  int64_t at = -1;
  for (int64_t n = tps; n < 3000 && at < 0; n += tps)
    if (plain.refs[n - 1].phase != Phase::Double && plain.refs[n].phase != Phase::Double &&
        n > 1000)
      at = n;
  ASSERT_GT(at, 0);
  const Foot stance = plain.refs[at].phase == Phase::Left ? Foot::Left : Foot::Right;
  const int f = static_cast<int>(stance);
  const FootPose shift{0.01, -0.006, 0.02};
  const Walk moved = walk(at, stance, shift);
  // nothing changes before the sample that takes the measurement
  for (int64_t n = 0; n < at; ++n) EXPECT_EQ(moved.refs[n].com, plain.refs[n].com) << n;
  // the sole glides there over one sample period, without a jump, and stays
  double worst_step = 0;
  for (int64_t n = at; n < at + tps; ++n) {
    const auto& a = moved.refs[n].foot[f];
    const auto& b = moved.refs[n + 1].foot[f];
    worst_step = std::max(worst_step, std::hypot(b.x - a.x, b.y - a.y));
  }
  const double dist = std::hypot(shift.x, shift.y);
  EXPECT_LT(worst_step, 2.0 * dist / tps);  // a smoothstep peaks at 1.5 times the mean rate
  const auto& settled = moved.refs[at + tps].foot[f];
  const auto& before = plain.refs[at + tps].foot[f];
  EXPECT_NEAR(settled.x, before.x + shift.x, 1e-9);
  EXPECT_NEAR(settled.y, before.y + shift.y, 1e-9);
  EXPECT_NEAR(settled.yaw, before.yaw + shift.yaw, 1e-9);
  EXPECT_TRUE(settled.contact);
  // the steps after it are planned from the moved stance: the planned CoP stays in the moved
  // sole until the next touch-down, and the next landing is not the one planned before
  size_t next = 0;
  while (next < plain.steps.size() && plain.steps[next].t_touchdown * 1000 <= at) ++next;
  ASSERT_LT(next, moved.steps.size());
  const CopPolygons cop(p);
  for (int64_t n = at + tps; n < std::llround(moved.steps[next].t_touchdown * 1000); ++n)
    EXPECT_LT(moved.refs[n].copOutside(cop), 1e-6) << n;
  EXPECT_GT(std::hypot(moved.steps[next].x - plain.steps[next].x, moved.steps[next].y - plain.steps[next].y), 1e-5);
}

TEST(FootFeedback, AMeasurementOfTheFootInTheAirIsIgnored) {
  const WalkerParams p;
  const int tps = p.ticksPerSample();
  const Walk plain = walk(-1, Foot::Left, {});
  int64_t at = -1;
  for (int64_t n = 1000; n < 3000 && at < 0; n += tps)
    if (plain.refs[n].phase != Phase::Double && plain.refs[n + tps].phase != Phase::Double) at = n;
  ASSERT_GT(at, 0);
  const Foot swing = plain.refs[at].phase == Phase::Left ? Foot::Right : Foot::Left;
  const Walk moved = walk(at, swing, {0.05, 0.05, 0.1});
  for (size_t n = 0; n < plain.refs.size(); ++n) {
    EXPECT_EQ(moved.refs[n].com, plain.refs[n].com) << n;
    EXPECT_EQ(moved.refs[n].foot[static_cast<int>(swing)].x, plain.refs[n].foot[static_cast<int>(swing)].x) << n;
  }
}

}  // namespace
}  // namespace walker

namespace walker {
namespace {

// Walks forward 0.2 m/s for 3 s; at tick `at` (a sample) the CoM is measured at `plan`'s state
// there, off by (dp, dv) in x; the references, the footsteps, and the sample's correction.
struct ComWalk {
  std::vector<WalkingReference> refs;
  double correction = 0;
  std::vector<Footstep> steps;
  int64_t failures = 0;
};
// The band's arithmetic at a 1 cm band, the footsteps' timing kept (early_touchdown off).
WalkerParams bandParams() {
  WalkerParams p;
  p.com_feedback_band = 0.01;
  p.early_touchdown = false;
  return p;
}
ComWalk comWalk(const ComWalk* plan, int64_t at, double dp, double dv) {
  const WalkerParams p = bandParams();
  PatternGenerator pg(p);
  ComWalk w;
  for (int64_t n = 0; n < 3000; ++n) {
    pg.setCommand({0.2, 0.0, 0.0});
    if (plan && n == at) {
      const WalkingReference& r = plan->refs[static_cast<size_t>(at)];  // the plan's state at the sample
      pg.setMeasuredCom({r.com.x() + dp, r.com.y()}, {r.com_vel.x() + dv, r.com_vel.y()});
    }
    w.refs.push_back(pg.tick());
    if (n == at) w.correction = pg.lastSample().com_correction;
  }
  w.steps = pg.footsteps();
  w.failures = pg.qpFailures();
  return w;
}

TEST(ComFeedback, WithinItsBandThePlanKeepsItsOwnStateBeyondItMovesByTheExcessAndSaysSo) {
  const WalkerParams p = bandParams();
  const int64_t at = 15 * p.ticksPerSample();
  const ComWalk plain = comWalk(nullptr, -1, 0, 0);
  // within the dead band (a DCM error of 0.5 cm, band 1 cm): nothing changes, bit for bit
  const ComWalk small = comWalk(&plain, at, 0.005, 0.0);
  EXPECT_EQ(small.correction, 0.0);
  for (size_t n = 0; n < plain.refs.size(); ++n) ASSERT_EQ(small.refs[n].com, plain.refs[n].com) << n;
  for (const WalkingReference& r : small.refs) EXPECT_FALSE(r.replanned);
  // beyond it (a push: +0.1 m/s, a DCM error of 0.1 / omega): the plan's state takes the excess,
  // leaving exactly the band's error behind, and says so on that tick alone
  const double omega = std::sqrt(p.g / p.com_height), dcm = 0.1 / omega;
  const ComWalk pushed = comWalk(&plain, at, 0.0, 0.1);
  EXPECT_NEAR(pushed.correction, dcm - p.com_feedback_band, 1e-9);
  for (size_t n = 0; n < pushed.refs.size(); ++n) EXPECT_EQ(pushed.refs[n].replanned, n == static_cast<size_t>(at)) << n;
  const double moved_v = pushed.refs[at].com_vel.x() - plain.refs[at].com_vel.x();
  EXPECT_NEAR(moved_v, 0.1 * (1.0 - p.com_feedback_band / dcm), 1e-12);
  for (int64_t n = 0; n < at; ++n) ASSERT_EQ(pushed.refs[n].com, plain.refs[n].com) << n;
  // and the footsteps after it move forward, the planned CoP in the soles but for what the
  // translation QP's relaxation gives (its rows loosened by at most 8 mm), no QP failing
  const CopPolygons cop(p);
  EXPECT_EQ(pushed.failures, 0);
  for (const WalkingReference& r : pushed.refs) EXPECT_LT(r.copOutside(cop), 0.008) << r.t;
  size_t next = 0;
  while (next < plain.steps.size() && plain.steps[next].t_touchdown * 1000 <= at) ++next;
  ASSERT_LT(next, pushed.steps.size());
  EXPECT_GT(pushed.steps[next].x - plain.steps[next].x, 0.005);
}

}  // namespace
}  // namespace walker

namespace walker {
namespace {

// A push far beyond what two steps can catch (the CoM measured 0.4 m/s sideways in single
// support): the terminal capturability rows cannot hold, hard, loosened or soft, and are
// dropped; every QP after it is still solved (its KKT conditions, recomputed from the relaxed
// problem), the planned CoP stays in the soles, the walker says what it did, and no QP fails.
// Whether one of the walker's events says `what`.
bool said(const PatternGenerator& pg, const std::string& what) {
  for (const WalkerEvent& e : pg.events())
    if (e.what.find(what) != std::string::npos) return true;
  return false;
}

constexpr double kPush = 0.4;  // [m/s]: the hard, loosened and soft terminal rows all infeasible
TEST(ComFeedback, APushBeyondCaptureDropsTheTerminalRowsAndEveryQpIsStillSolved) {
  const WalkerParams p = bandParams();
  PatternGenerator pg(p);
  const CopPolygons cop(p);
  const int64_t at = 15 * p.ticksPerSample();
  double worst_kkt = 0;
  int dropped = 0;
  for (int64_t n = 0; n < 3000; ++n) {
    pg.setCommand({0.2, 0.0, 0.0});
    if (n == at) {
      const WalkingReference& r = pg.reference();
      pg.setMeasuredCom(r.com.head<2>(), {r.com_vel.x(), r.com_vel.y() + kPush});
    }
    const WalkingReference& r = pg.tick();
    EXPECT_LT(r.copOutside(cop), 0.008) << r.t;
    if (n % p.ticksPerSample() != 0) continue;
    ASSERT_EQ(pg.lastSample().status, QpStatus::Optimal) << r.t;
    worst_kkt = std::max(worst_kkt, test::kkt(pg.translation().problem(), pg.translation().result()).worstRelative());
    if (pg.translation().problem().mA() == 4 * p.N + 5 * pg.preview().steps()) ++dropped;
  }
  EXPECT_EQ(pg.qpFailures(), 0);
  EXPECT_GT(dropped, 0);
  EXPECT_LT(worst_kkt, 1e-6);
  EXPECT_TRUE(said(pg, "terminal capturability rows dropped"));
}

}  // namespace
}  // namespace walker

namespace walker {
namespace {

// The stance sole measured 50 cm out with 0.2 s of swing left (a robot rolling over its edge, a
// sole that slid): no point of the swing foot's placement polygon around it lies within the
// swing's reach in the time left, whatever else gives way. Its placement rows go, the landing
// stays within reach, and every QP is still solved (KKT, recomputed on the relaxed problem);
// the walker says so. (Without that last level the QP was infeasible: 5 failures in 48 pushed
// runs with --com-feedback and a 5 cm band, all in the 0.5 s before a fall.)
TEST(FootFeedback, AStanceSoleMeasuredBeyondTheSwingsReachDropsThatFootstepsPlacementRowsAndNoQpFails) {
  const WalkerParams p;
  PatternGenerator pg(p);
  double worst_kkt = 0;
  bool unplaced = false;
  for (int64_t n = 0; n < 2500; ++n) {
    pg.setCommand({0.2, 0.0, 0.0});
    const SupportState& s = pg.support();
    // the first sample 0.5 s into a single support after the walk has started (0.2 s of swing left)
    if (!unplaced && n > 1500 && n % p.ticksPerSample() == 0 && s.phase == SupportPhase::Single &&
        n / p.ticksPerSample() == s.start + 5) {
      const FootReference& g = pg.reference().foot[static_cast<int>(s.foot)];
      pg.setMeasuredFoot(s.foot, {g.x, g.y + (s.foot == Foot::Left ? 0.5 : -0.5), g.yaw});
      unplaced = true;
    }
    const WalkingReference& r = pg.tick();
    if (n % p.ticksPerSample() != 0) continue;
    ASSERT_EQ(pg.lastSample().status, QpStatus::Optimal) << r.t;
    worst_kkt = std::max(worst_kkt, test::kkt(pg.translation().problem(), pg.translation().result()).worstRelative());
  }
  ASSERT_TRUE(unplaced);
  EXPECT_EQ(pg.qpFailures(), 0);
  EXPECT_LT(worst_kkt, 1e-6);
  EXPECT_TRUE(said(pg, "placement rows dropped"));
}

}  // namespace
}  // namespace walker

namespace walker {
namespace {

// A walk pushed once (the step timing that adapts): the references, the footsteps, and what the
// walker did.
struct PushedWalk {
  std::vector<WalkingReference> refs;
  std::vector<Footstep> steps;
  int64_t pushed_at = -1, failures = 0;
  Foot swing = Foot::Left;
  bool early = false, late = false;  // the walker said "early touch-down", "late lift-off"
  int64_t not_optimal_at = -1;       // the first sample whose translation QP was not optimal
  double worst_kkt = 0;              // of every translation QP, recomputed from its problem
};

// Walks forward 0.2 m/s for `ticks`; before each tick after 2.5 s until it has, push(pg, w, n)
// may measure the CoM (setMeasuredCom) and set w.pushed_at.
template <class Push>
PushedWalk pushedWalk(const WalkerParams& p, int64_t ticks, Push&& push) {
  PatternGenerator pg(p);
  PushedWalk w;
  for (int64_t n = 0; n < ticks; ++n) {
    pg.setCommand({0.2, 0.0, 0.0});
    if (w.pushed_at < 0 && n > 2500 && n % p.ticksPerSample() == 0) push(pg, w, n);
    w.refs.push_back(pg.tick());
    if (n % p.ticksPerSample() == 0) {
      if (w.not_optimal_at < 0 && pg.lastSample().status != QpStatus::Optimal) w.not_optimal_at = n;
      w.worst_kkt =
          std::max(w.worst_kkt, test::kkt(pg.translation().problem(), pg.translation().result()).worstRelative());
    }
  }
  w.steps = pg.footsteps();
  w.failures = pg.qpFailures();
  w.early = said(pg, "early touch-down");
  w.late = said(pg, "late lift-off");
  return w;
}

// PatternGenerator::landEarlyIfPushed. Walks forward 0.2 m/s; `at` ticks after the lift-off of
// the step after 2.5 s, the CoM is measured at the plan's state there but faster by dv forward
// (a push on the trunk).
PushedWalk earlyWalk(const WalkerParams& p, int64_t after_liftoff, double dv) {
  const PushedWalk w = pushedWalk(p, 5000, [&](PatternGenerator& pg, PushedWalk& w, int64_t n) {
    const SupportState& s = pg.support();
    if (s.phase != SupportPhase::Single || n != s.start * p.ticksPerSample() + after_liftoff) return;
    const WalkingReference& r = pg.reference();
    pg.setMeasuredCom(r.com.head<2>(), {r.com_vel.x() + dv, r.com_vel.y()});
    w.pushed_at = n;
    w.swing = other(s.foot);
  });
  EXPECT_EQ(w.not_optimal_at, -1);
  return w;
}

// The footstep of `w` whose swing was in the air at tick n.
const Footstep& stepAt(const PushedWalk& w, int64_t n) {
  for (const Footstep& s : w.steps)
    if (s.t_liftoff >= 0 && s.t_liftoff * 1000 <= n && n < s.t_touchdown * 1000 + 0.5) return s;
  ADD_FAILURE() << "no swing at tick " << n;
  return w.steps.front();
}

// 0.3 s into a 0.7 s swing (as soon as early_touchdown_after lets it) the DCM is measured
// 0.2 m ahead of the plan's (a push of 0.7 m/s, 40 N s on our 57 kg humanoid), far beyond the
// stance sole's toe: the swing lands early_touchdown_lead (0.2 s) later, 0.2 s before its time,
// where the QP put it; its foot goes on from where it was, its velocity
// continuous on every axis (no step of it in a tick above what 50 m/s^2 makes), never below the
// ground, and on the ground from its landing on; the support ends with it; every QP is solved,
// and the walker says what it did. (Open loop, a push far beyond what steps can catch, 0.9 m/s,
// leaves the plan's CoM to run away until its QP fails, metres on: a robot would have fallen.)
TEST(EarlyTouchdown, APushFarBeyondTheStanceSoleLandsTheSwingSoonerAndItsFootMovesOnSmoothly) {
  const WalkerParams p;
  const int64_t after = p.earlyAfterSamples() * p.ticksPerSample();
  const PushedWalk plain = earlyWalk(p, after, 0.0), pushed = earlyWalk(p, after, 0.7);
  ASSERT_GE(pushed.pushed_at, 0);
  const Footstep &was = stepAt(plain, pushed.pushed_at), &is = stepAt(pushed, pushed.pushed_at);
  EXPECT_NEAR(was.t_touchdown - was.t_liftoff, p.step_period - p.double_support, 1e-9);
  EXPECT_NEAR(is.t_touchdown, pushed.pushed_at * p.control_dt + p.early_touchdown_lead, 1e-9);
  EXPECT_NEAR(is.t_liftoff, was.t_liftoff, 1e-9);
  EXPECT_TRUE(pushed.early);
  EXPECT_FALSE(plain.early);
  EXPECT_EQ(pushed.failures, 0);
  // the support ends with it: the next step lifts off a double support after it, not as planned
  ASSERT_LT(static_cast<size_t>(is.index + 1), pushed.steps.size());
  EXPECT_NEAR(pushed.steps[is.index + 1].t_liftoff, is.t_touchdown + p.double_support, 1e-9);
  const int f = static_cast<int>(pushed.swing);
  const int64_t lift = static_cast<int64_t>(std::lround(is.t_liftoff * 1000)),
                touch = static_cast<int64_t>(std::lround(is.t_touchdown * 1000));
  const double dt = p.control_dt;
  double worst_dv = 0;
  for (int64_t n = lift + 1; n + 1 < touch + 50; ++n) {
    const FootReference &a = pushed.refs[n - 1].foot[f], &b = pushed.refs[n].foot[f], &c = pushed.refs[n + 1].foot[f];
    const Eigen::Vector3d pa(a.x, a.y, a.z), pb(b.x, b.y, b.z), pc(c.x, c.y, c.z);
    EXPECT_GE(b.z, 0.0) << n;
    worst_dv = std::max(worst_dv, ((pc - pb) - (pb - pa)).norm() / dt);
    if (n >= touch) {
      EXPECT_TRUE(b.contact) << n;
      EXPECT_EQ(b.z, 0.0) << n;
      EXPECT_NEAR(b.x, is.x, 1e-9) << n;
      EXPECT_NEAR(b.y, is.y, 1e-9) << n;
    } else {
      EXPECT_FALSE(b.contact) << n;
    }
  }
  EXPECT_LT(worst_dv, 0.05);
}

// Nothing changes the steps' timing where no push is: a DCM error within early_touchdown_dcm_error
// (8 of its 10 cm), or the push above with early_touchdown off.
TEST(EarlyTouchdown, WithoutAPushOrSwitchedOffEveryStepKeepsItsDuration) {
  WalkerParams p;
  const int64_t after = p.earlyAfterSamples() * p.ticksPerSample();
  const double omega = std::sqrt(p.g / p.com_height);
  const PushedWalk small = earlyWalk(p, after, 0.8 * p.early_touchdown_dcm_error * omega);
  p.early_touchdown = false;
  const PushedWalk off = earlyWalk(p, after, 0.7);
  for (const PushedWalk* w : {&small, &off}) {
    EXPECT_FALSE(w->early);
    EXPECT_EQ(w->failures, 0);
    for (const Footstep& s : w->steps) {
      if (s.t_liftoff >= 0) {
        EXPECT_NEAR(s.t_touchdown - s.t_liftoff, p.step_period - p.double_support, 1e-9) << s.index;
      }
    }
  }
}

// PatternGenerator::liftLateIfPushed. Walks forward 0.2 m/s; at the first sample after 2.5 s
// that is the last before a lift-off (its swing landed), the CoM is measured at the plan's state
// there but `dy` toward the foot due to lift (a push toward the stance side).
PushedWalk lateWalk(const WalkerParams& p, double dy) {
  return pushedWalk(p, 6000, [&](PatternGenerator& pg, PushedWalk& w, int64_t n) {
    const SupportState& s = pg.support();
    const int64_t i = n / p.ticksPerSample();
    if (s.phase != SupportPhase::Single || i != s.end - 1 || i < s.touch) return;
    const WalkingReference& r = pg.reference();
    pg.setMeasuredCom({r.com.x(), r.com.y() + side(s.foot) * dy}, r.com_vel.head<2>());
    w.pushed_at = n;
  });
}

// The footstep that lifts off first after tick n.
const Footstep& liftingAfter(const PushedWalk& w, int64_t n) {
  for (const Footstep& s : w.steps)
    if (s.t_liftoff * 1000 > n + 0.5) return s;
  ADD_FAILURE() << "no lift-off after tick " << n;
  return w.steps.front();
}

// The DCM measured 15 cm toward the stance foot as the swing has landed, far beyond the sole that
// would carry the robot alone: the foot stays down late_liftoff_hold longer, both feet on the
// ground meanwhile and the planned CoP within both soles, every QP solved (its KKT conditions
// recomputed on the held rows); the walker says so,
// and the swing that follows lasts as long as any.
TEST(LateLiftoff, APushTowardTheStanceSideHoldsTheDoubleSupportWithTheCopBetweenBothSoles) {
  const WalkerParams p;
  const PushedWalk plain = lateWalk(p, 0.0), pushed = lateWalk(p, 0.15);
  ASSERT_GE(pushed.pushed_at, 0);
  ASSERT_EQ(plain.pushed_at, pushed.pushed_at);
  EXPECT_TRUE(pushed.late);
  EXPECT_FALSE(plain.late);
  EXPECT_EQ(pushed.not_optimal_at, -1);
  EXPECT_LT(pushed.worst_kkt, 1e-6);
  EXPECT_EQ(pushed.failures, 0);
  const Footstep &was = liftingAfter(plain, pushed.pushed_at), &is = liftingAfter(pushed, pushed.pushed_at);
  EXPECT_NEAR(was.t_liftoff, pushed.pushed_at * p.control_dt + p.T, 1e-9);
  EXPECT_NEAR(is.t_liftoff, was.t_liftoff + p.late_liftoff_hold, 1e-9);
  EXPECT_NEAR(is.t_touchdown - is.t_liftoff, p.step_period - p.double_support, 1e-9);
  const CopPolygons cop(p);
  double worst = -1;
  for (int64_t n = pushed.pushed_at; n < std::lround(is.t_liftoff * 1000); ++n) {
    const WalkingReference& r = pushed.refs[static_cast<size_t>(n)];
    EXPECT_TRUE(r.foot[0].contact && r.foot[1].contact) << n;
    EXPECT_EQ(r.phase, Phase::Double) << n;
    if (n % p.ticksPerSample() == 0) worst = std::max(worst, r.copOutside(cop));  // the QP's rows hold at samples
  }
  EXPECT_LE(worst, 1e-9);
}

// Nothing holds a foot down where no push is: a DCM 5 cm off (within late_liftoff_margin's 8),
// or the push above with late_liftoff off; every double support lasts double_support. (Off, the
// plan lifts the foot under the measured CoM: its own CoM then runs away sideways, the terminal
// rows dropped, until its QP fails 1.6 s later; with the hold, above, none fails.)
TEST(LateLiftoff, WithoutAPushOrSwitchedOffEveryDoubleSupportKeepsItsDuration) {
  WalkerParams p;
  const PushedWalk small = lateWalk(p, 0.05);
  EXPECT_EQ(small.failures, 0);
  p.late_liftoff = false;
  const PushedWalk off = lateWalk(p, 0.15);
  for (const PushedWalk* w : {&small, &off}) {
    ASSERT_GE(w->pushed_at, 0);
    EXPECT_FALSE(w->late);
    for (size_t k = 3; k < w->steps.size(); ++k) {
      EXPECT_NEAR(w->steps[k].t_liftoff - w->steps[k - 1].t_touchdown, p.double_support, 1e-9) << k;
    }
  }
}

}  // namespace
}  // namespace walker
