// End-to-end properties of the walker on every shipped session: the constraints of the
// paper hold, every QP solution is optimal, and the behaviours of §VII are reproduced.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <random>

#include <gtest/gtest.h>

#include "app/session.h"
#include "tests/kkt.h"
#include "tests/wild_sessions.h"
#include "walker/mpc/params_fields.h"
#include "walker/mpc/pattern_generator.h"

namespace walker {
namespace {

const std::string kSessions = std::string(WALKSIM_SOURCE_DIR) + "/assets/sessions/";

struct Tick {
  WalkingReference r;
  VelocityCommand cmd;
};

struct Walk {
  std::vector<Tick> ticks;
  std::vector<Footstep> steps;
  double worst_kkt = 0.0;
  double worst_kkt_relative = 0.0;  // relative to the multipliers' size (KktResiduals::worstRelative)
  double worst_cop_sample = -1.0;   // at sample instants, in the polygon the QP enforced
  double worst_cop_between = -1.0;  // at every tick, in the hull of the feet on the ground
  int solves = 0, failures = 0;
  std::vector<int> iterations;  // of the translation QP, per sample
  std::vector<bool> factor_hit;  // its Hessian's factor was cached, per sample
  int structured = 0, structurable = 0;  // solves on the two-axis path, of those that could be
  double worst_dense_gap = 0.0;          // |x - x of the dense path on the same QP|, relative
  std::vector<WalkerEvent> events;
};

Walk walk(const walksim::Session& s, const WalkerParams& p = {}) {
  PatternGenerator pg(p);
  walksim::SessionPlayer player(s, p.control_dt);
  Walk w;
  const int64_t ticks = std::llround(s.duration / p.control_dt);
  const int tps = p.ticksPerSample();
  SupportState enforced;  // what the previous sample's preview assumed for this one
  bool have_enforced = false;
  FootPose enforced_foot;
  for (int64_t n = 0; n <= ticks; ++n) {
    const VelocityCommand cmd = player.commandAt(n * p.control_dt);
    pg.setCommand(cmd);
    const WalkingReference& r = pg.tick();
    w.ticks.push_back({r, cmd});
    w.worst_cop_between = std::max(w.worst_cop_between, r.copOutside(pg.copPolygons()));
    if (n % tps != 0) continue;
    ++w.solves;
    w.iterations.push_back(pg.lastSample().iterations);
    w.factor_hit.push_back(pg.translation().solverStats().factor_hit);
    const auto& res = pg.translation().result();
    if (res.status == QpStatus::Optimal) {
      const QpProblem& qp = pg.translation().problem();
      const test::KktResiduals k = test::kkt(qp, res);
      w.worst_kkt = std::max(w.worst_kkt, k.worst());
      w.worst_kkt_relative = std::max(w.worst_kkt_relative, k.worstRelative());
      w.structurable += qp.structured();
      w.structured += pg.translation().solverStats().structured;
      QpProblem plain = qp;  // the same QP, solved without the structure and cold
      plain.axes.used = false;
      QpSolver dense;
      QpResult d;
      dense.solve(plain, {}, d);
      if (d.status != QpStatus::Optimal) w.worst_dense_gap = 1e300;
      else w.worst_dense_gap = std::max(w.worst_dense_gap, (d.x - res.x).lpNorm<Eigen::Infinity>() /
                                                               (1.0 + d.x.lpNorm<Eigen::Infinity>()));
    } else {
      ++w.failures;
    }
    // the CoP now, in the polygon the last QP put it in (when the support is the one it previewed)
    const SupportState& now = pg.support();
    if (have_enforced && now.phase == enforced.phase && now.foot == enforced.foot) {
      const ConvexPolygon& poly = pg.copPolygons().of(enforced.phase, enforced.foot);
      const Eigen::Vector2d local =
          rot2(enforced_foot.yaw).transpose() * (r.cop - Eigen::Vector2d(enforced_foot.x, enforced_foot.y));
      w.worst_cop_sample = std::max(w.worst_cop_sample, poly.violation(local));
    }
    const Preview& pv = pg.preview();
    enforced = pv.state[1];
    const int f = static_cast<int>(enforced.foot);
    if (pv.column[1] == 0) {
      enforced_foot = {r.foot[static_cast<int>(now.foot)].x, r.foot[static_cast<int>(now.foot)].y,
                       pg.orientation().foot[f][1]};
    } else {
      const Eigen::VectorXd& x = res.x;
      const int N = p.N, m = pv.steps();
      enforced_foot = {x[N], x[2 * N + m], pg.orientation().foot[f][1]};
    }
    have_enforced = res.status == QpStatus::Optimal;
  }
  w.steps = pg.footsteps();
  w.events = pg.events();
  return w;
}

class EverySession : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySession, PaperConstraintsHoldAndEveryQpIsOptimal) {
  const walksim::Session s = walksim::loadSession(kSessions + GetParam());
  const WalkerParams p;
  const Walk w = walk(s, p);
  EXPECT_EQ(w.failures, 0);
  EXPECT_LT(w.worst_kkt, 1e-8) << "KKT residual of the translation QP";
  // the translation QP declares its two-axis structure on every sample (all but the soft
  // terminal's, which has one more variable), the solver takes it, and it changes nothing
  EXPECT_GT(w.structurable, w.solves * 9 / 10);
  EXPECT_EQ(w.structured, w.structurable);
  EXPECT_LT(w.worst_dense_gap, 1e-8) << "the two-axis and the dense path disagree";
  EXPECT_LT(w.worst_cop_sample, 1e-6) << "CoP outside its polygon at a sample instant";
  EXPECT_LT(w.worst_cop_between, 0.01) << "CoP more than 1 cm outside the feet between samples";
  {
    int most = 0, total = 0;
    const int period = 2 * p.samplesPerStep();
    for (size_t i = 0; i < w.iterations.size(); ++i) {
      total += w.iterations[i];
      if (static_cast<int>(i) >= period) most = std::max(most, w.iterations[i]);
    }
    // the hot start's guess (the last set shifted, or the one of a period ago) is good after
    // command changes and steps too: once the first period is walked, no QP needs more than
    // 16 iterations (they needed up to 29, the shifted set missing the rows of the samples
    // entering the horizon and the periodic one following the old command), 2.5 on average
    EXPECT_LE(most, 16) << "translation QP iterations after the first gait period";
    EXPECT_LE(total, 2.5 * static_cast<double>(w.iterations.size())) << "translation QP iterations on average";
  }
  for (const Tick& t : w.ticks) {
    ASSERT_TRUE(t.r.com.allFinite() && t.r.cop.allFinite());
    // orientation limits (30)-(31), checked at every tick with a small interpolation slack
    const double l = t.r.foot[0].yaw, r = t.r.foot[1].yaw, c = t.r.trunk_yaw;
    EXPECT_LE(std::abs(r - l), p.feet_angle_max + 1e-3) << "t=" << t.r.t;
    EXPECT_LE(l - c, p.foot_trunk_angle_out + 1e-3);
    EXPECT_GE(l - c, -p.foot_trunk_angle_in - 1e-3);
    EXPECT_LE(r - c, p.foot_trunk_angle_in + 1e-3);
    EXPECT_GE(r - c, -p.foot_trunk_angle_out - 1e-3);
  }
  // footsteps inside the placement polygon of the foot that supported during their swing
  const FootPlacement place(p);
  for (size_t k = 2; k < w.steps.size(); ++k) {
    const Footstep& st = w.steps[k];
    const Footstep* support = nullptr;
    for (size_t q = 0; q < k; ++q)
      if (w.steps[q].foot != st.foot && w.steps[q].t_touchdown <= st.t_liftoff + 1e-9) support = &w.steps[q];
    ASSERT_NE(support, nullptr);
    const Eigen::Vector2d rel =
        rot2(support->yaw).transpose() * Eigen::Vector2d(st.x - support->x, st.y - support->y);
    EXPECT_LT(place.of(st.foot).violation(rel), 1e-6) << "footstep " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Sessions, EverySession,
                         ::testing::Values("paper-fig3.yaml", "paper-fig4-slow.yaml", "paper-fig4-medium.yaml",
                                           "paper-fig4-fast.yaml", "paper-fig5-orientation.yaml",
                                           "paper-fig6-turn-in-place.yaml", "paper-fig7-lateral.yaml",
                                           "stand.yaml", "push-forward.yaml", "push-backward.yaml",
                                           "push-sideways.yaml"),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.size() - 5);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(WalkerBehaviour, TracksTwentyCentimetresPerSecondExactly) {
  const Walk w = walk(walksim::loadSession(kSessions + "paper-fig4-slow.yaml"));
  // the mean speed over every two-step window of steady walking (from 3 s on)
  const int window = 1600;
  int checked = 0;
  for (size_t n = 3000; n + window < w.ticks.size(); n += 10) {
    const double v = (w.ticks[n + window].r.com[0] - w.ticks[n].r.com[0]) / 1.6;
    EXPECT_NEAR(v, 0.2, 0.2 * 0.02) << "t=" << w.ticks[n].r.t;
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(WalkerBehaviour, TheFirstStepsFromRestNeedFewQpIterations) {
  // The start of a walk, where the hot start has no gait period to look back on: the shifted
  // guess carries over the first sample's CoP edge, which holds most of the right rows off
  // (negative multipliers). Dropping the most negative one first cost 18-20 iterations at the
  // first step (QPs 3-4) in every session that starts walking from rest; the freeing drop
  // takes the wrong row out first.
  for (const char* session : {"paper-fig3.yaml", "paper-fig4-slow.yaml", "paper-fig4-fast.yaml", "push-forward.yaml",
                              "paper-fig6-turn-in-place.yaml"}) {
    const Walk w = walk(walksim::loadSession(kSessions + session));
    const int period = 2 * WalkerParams{}.samplesPerStep();
    ASSERT_GT(static_cast<int>(w.iterations.size()), period);
    for (int i = 1; i < period; ++i) EXPECT_LE(w.iterations[i], 11) << session << ": QP " << i;
  }
}

TEST(WalkerBehaviour, AFreshWalkerFindsTheFactorsOfStandingAndOfTheFirstStepsMadeAlready) {
  // standing and a walk's first gait period go through the same support patterns whatever the
  // command: the walker makes their factors when it is made (PatternGenerator::prepareStart),
  // so that none of these QPs makes one in the control loop -- sessions that walk at once, and
  // ones that stand first and start later
  for (const char* session : {"paper-fig3.yaml", "paper-fig6-turn-in-place.yaml", "teleop-tour.yaml",
                              "servo-approach.yaml", "stand.yaml"}) {
    const Walk w = walk(walksim::loadSession(kSessions + session));
    const int period = 2 * WalkerParams{}.samplesPerStep();
    ASSERT_GT(static_cast<int>(w.factor_hit.size()), period);
    for (int i = 0; i < period; ++i) EXPECT_TRUE(w.factor_hit[i]) << session << ": QP " << i;
  }
}

TEST(WalkerBehaviour, SaturatesAnUnreachableSpeedSafely) {
  const Walk w = walk(walksim::loadSession(kSessions + "paper-fig4-fast.yaml"));
  const double v = (w.ticks[9000].r.com[0] - w.ticks[5000].r.com[0]) / 4.0;
  EXPECT_LT(v, 0.5);   // 0.6 m/s cannot be reached with 0.28 m steps every 0.8 s
  EXPECT_GT(v, 0.3);   // but the robot walks as fast as it can
}

TEST(WalkerBehaviour, StopsInDoubleSupportWithTheFeetSideBySide) {
  walksim::Session s = walksim::loadSession(kSessions + "paper-fig3.yaml");
  s.duration = 40.0;  // long enough after the stop at 17 s for the CoM to settle
  const Walk w = walk(s);
  const WalkingReference& r = w.ticks.back().r;
  EXPECT_EQ(r.phase, Phase::Double);
  const Eigen::Vector2d d = rot2(r.trunk_yaw).transpose() *
                            Eigen::Vector2d(r.foot[1].x - r.foot[0].x, r.foot[1].y - r.foot[0].y);
  EXPECT_LT(std::abs(d.x()), 0.005) << "along-track gap between the feet";
  EXPECT_NEAR(std::abs(d.y()), WalkerParams{}.feet_distance, 1e-6);
  EXPECT_LT(std::abs(r.foot[1].yaw - r.foot[0].yaw), 0.5 * M_PI / 180);
  EXPECT_LT(r.com_vel.head<2>().norm(), 0.001) << "CoM speed after the stop";
  // and the robot did walk the paper's path: about 22 steps, turned right overall
  EXPECT_GT(w.steps.size(), 20u);
  EXPECT_LT(r.trunk_yaw, -0.5);
}

TEST(WalkerBehaviour, TurningInPlaceKeepsTheComNearWhereItWas) {
  const Walk w = walk(walksim::loadSession(kSessions + "paper-fig6-turn-in-place.yaml"));
  const Eigen::Vector2d c0 = w.ticks.front().r.com.head<2>();
  // Stepping in place sways the CoM by about 4.5 cm toward each stance foot; turning adds
  // to it (measured: 4.2 cm at 0.15 rad/s, 5.1 cm at 0.2, 6.8 cm at 0.3).
  double worst = 0.0;
  for (const Tick& t : w.ticks) worst = std::max(worst, (t.r.com.head<2>() - c0).norm());
  EXPECT_LT(worst, 0.05);
  // the feet stay under the CoM while turning: it never leaves the hull of the two soles' centres by much
  for (const Tick& t : w.ticks) {
    const Eigen::Vector2d mid((t.r.foot[0].x + t.r.foot[1].x) / 2, (t.r.foot[0].y + t.r.foot[1].y) / 2);
    EXPECT_LT((t.r.com.head<2>() - mid).norm(), 0.2);
  }
  EXPECT_GT(std::abs(w.ticks.back().r.trunk_yaw), 1.2);  // it did turn (1.8 rad asked)
}

TEST(WalkerBehaviour, TheTrunkTurnsSlowerWhenTheFeetCannotFollow) {
  const Walk w = walk(walksim::loadSession(kSessions + "paper-fig5-orientation.yaml"));
  double fastest = 0.0;
  for (const Tick& t : w.ticks)
    if (t.r.t > 4.0 && t.r.t < 9.0) fastest = std::max(fastest, -t.r.trunk_rate);
  EXPECT_LT(fastest, 0.99);  // asked for 1.0 rad/s, limited by (31)-(33)
  EXPECT_GT(fastest, 0.3);
}

// The mean CoM velocity in the trunk frame over the ticks of [t0, t1) of a walk.
Eigen::Vector2d meanTrunkVelocity(const Walk& w, double t0, double t1) {
  Eigen::Vector2d sum(0, 0);
  int n = 0;
  for (const Tick& t : w.ticks)
    if (t.r.t >= t0 - 1e-9 && t.r.t < t1 - 1e-9) sum += rot2(-t.r.trunk_yaw) * t.r.com_vel.head<2>(), ++n;
  return sum / n;
}

TEST(WalkerBehaviour, LateralWalkKeepsTheMeanSpeedAsInThePapersFigSeven) {
  // the paper: "only the desired mean value of the lateral CoM speed can be maintained" --
  // over the four whole gait periods 2.0-8.4 s of Fig. 7 (vy = 0.1 m/s)
  const walksim::Session s = walksim::loadSession(kSessions + "paper-fig7-lateral.yaml");
  const Eigen::Vector2d v = meanTrunkVelocity(walk(s), 2.0, 8.4);
  EXPECT_NEAR(v.y(), 0.1, 0.002);
  EXPECT_NEAR(v.x(), 0.0, 0.002);
  // the QP (15) alone, without the mean-velocity loop, falls 14% short: the loop is what keeps it
  WalkerParams paper;
  paper.mean_velocity_gain = paper.mean_velocity_gain_y = 0.0;
  EXPECT_LT(meanTrunkVelocity(walk(s, paper), 2.0, 8.4).y(), 0.09);
}

TEST(WalkerBehaviour, TheMeanVelocityOverWholeGaitPeriodsIsTheReferenceOverAGrid) {
  // Open loop, 20 s at each (vx, vy, wz) of the grid: over the nine whole gait periods from
  // 5.2 s (gait periods start at 0.4 + 1.6 k s) the mean CoM velocity in the trunk frame is
  // off the reference by at most 2% of its magnitude or 2 mm/s -- unless the walker says the
  // command is beyond it (its mean-velocity loop hit the limits). The reference is the command
  // as the walker saturates it (ReferenceLimits::saturate: 20 of the 36 are beyond its limits).
  int checked = 0, beyond = 0;
  for (double vx : {-0.2, 0.0, 0.2, 0.3})
    for (double vy : {-0.1, 0.0, 0.1})
      for (double wz : {-0.3, 0.0, 0.3}) {
        walksim::Session s;
        s.duration = 20.0;
        walksim::SessionEvent e;
        e.vx = vx, e.vy = vy, e.wz = wz;
        s.events.push_back(e);
        WalkerParams p;
        PatternGenerator pg(p);
        pg.setCommand({vx, vy, wz});
        Eigen::Vector2d sum(0, 0);
        int n = 0;
        for (int k = 0; k < 20000; ++k) {
          const WalkingReference& r = pg.tick();
          if (r.t >= 5.2 - 1e-9 && r.t < 19.6 - 1e-9) sum += rot2(-r.trunk_yaw) * r.com_vel.head<2>(), ++n;
        }
        // the reference: the command, or within the walker's limits the command saturated to
        const VelocityCommand& ref = pg.saturatedCommand();
        const Eigen::Vector2d err = sum / n - Eigen::Vector2d(ref.vx, ref.vy);
        const double tol = std::max(0.02 * std::hypot(ref.vx, ref.vy), 0.002);
        if (err.norm() >= tol) {  // short: only where the walker says it cannot do more
          EXPECT_TRUE(pg.meanVelocityLoop().limited())
              << "vx " << vx << " vy " << vy << " wz " << wz << ": mean " << (sum / n).transpose();
          ++beyond;
          continue;
        }
        if (vy == 0.0 && wz == 0.0) {
          EXPECT_LT(err.norm(), 0.001) << "sagittal vx " << vx;  // as exact as ever
        }
        ++checked;
      }
  EXPECT_EQ(checked + beyond, 36);
  // measured: 24 -- the 20 beyond the walker's limits, whose saturated command lies on the edge
  // of its ball where the loop has no room, and 4 at 0.2 diagonally, turning towards their side
  EXPECT_LE(beyond, 24);
  EXPECT_GE(checked, 12);
}

TEST(MeanVelocityLoop, IntegratesTheShortfallOnlyOnceAWholePeriodIsSteadyAndStartsAfreshAtEveryChange) {
  const WalkerParams p;
  const ReferenceLimits lim = ReferenceLimits::of(p);
  MeanVelocityLoop loop(16, {0.5, 0.25}, 0.05);
  const VelocityCommand aim{0.2, 0.1, 0.0};
  const Eigen::Vector2d short_of(0.18, 0.08);  // a walker 2 cm/s short on each axis
  for (int k = 0; k < 15; ++k) EXPECT_TRUE(loop.update(aim, aim, true, short_of, 0.1, lim).isZero()) << k;
  // the 16th steady sample completes the window: one integration step, gain x T x shortfall
  Eigen::Vector2d c = loop.update(aim, aim, true, short_of, 0.1, lim);
  EXPECT_NEAR(c.x(), 0.5 * 0.1 * 0.02, 1e-12);
  EXPECT_NEAR(c.y(), 0.25 * 0.1 * 0.02, 1e-12);
  for (int k = 0; k < 1000; ++k) c = loop.update(aim, aim, true, short_of, 0.1, lim);
  // clamped: at most 0.05 a axis, and the command with its correction within the walker's
  // limits (on the surface of their ball, ReferenceLimits::saturate)
  EXPECT_LE(c.x(), 0.05 + 1e-12);
  EXPECT_LE(c.y(), 0.05 + 1e-12);
  EXPECT_NEAR(std::pow((0.2 + c.x()) / lim.vx_forward, 2) + std::pow((0.1 + c.y()) / lim.vy, 2), 1.0, 1e-12);
  EXPECT_TRUE(loop.limited());
  // a new command, a ramp still under way, a stop: no correction
  const VelocityCommand other{0.2, -0.1, 0.0}, ramp{0.1, -0.05, 0.0};
  EXPECT_TRUE(loop.update(other, ramp, true, short_of, 0.1, lim).isZero());
  EXPECT_FALSE(loop.limited());
  for (int k = 0; k < 40; ++k) EXPECT_TRUE(loop.update(other, ramp, true, short_of, 0.1, lim).isZero());
  for (int k = 0; k < 20; ++k) c = loop.update(other, other, true, Eigen::Vector2d(0.2, -0.1), 0.1, lim);
  EXPECT_TRUE(c.isZero());  // on the reference: nothing to correct
  EXPECT_TRUE(loop.update(VelocityCommand{}, VelocityCommand{}, false, short_of, 0.1, lim).isZero());
}

TEST(WalkerBehaviour, Deterministic) {
  const walksim::Session s = walksim::loadSession(kSessions + "paper-fig3.yaml");
  const Walk a = walk(s), b = walk(s);
  ASSERT_EQ(a.ticks.size(), b.ticks.size());
  for (size_t n = 0; n < a.ticks.size(); ++n) {
    ASSERT_EQ(a.ticks[n].r.com, b.ticks[n].r.com);
    ASSERT_EQ(a.ticks[n].r.cop, b.ticks[n].r.cop);
  }
}

TEST(WalkerBehaviour, ASubMillimetreFootShiftAtTheFastestSpeedMovesThePlanByAboutAMillimetre) {
  // At the fastest forward reference the walker can take (0.6 m/s asked, saturated to
  // 0.35) the plan sits near the edge of what is feasible: the stance foot measured 0.19 mm
  // behind where the plan had it must not leave it without a QP solution, and if the
  // constraints give way it is by 0.5 mm, never the capturability rows (dropping them once
  // let the CoM run ahead until the robot fell). The plan stays next to the unshifted one.
  const auto run = [](bool shift, std::vector<WalkerEvent>& events) {
    PatternGenerator pg{WalkerParams{}};
    VelocityCommand c;
    c.vx = 0.6;
    pg.setCommand(c);
    EXPECT_TRUE(pg.saturated());
    EXPECT_NEAR(pg.saturatedCommand().vx, 0.35, 1e-12);
    std::vector<Eigen::Vector2d> com;
    for (int n = 0; n <= 3000; ++n) {
      if (n == 1000) {  // ramped up by then (0.7 s)
        EXPECT_NEAR(pg.walkingCommand().vx, 0.35, 1e-12);
      }
      if (shift && n == 500) pg.setMeasuredFoot(Foot::Left, {-1.9e-4, 0.1, 0.0});
      com.push_back(pg.tick().com.head<2>());
      EXPECT_FALSE(pg.lastSample().fallback) << n;
    }
    events = pg.events();
    return com;
  };
  std::vector<WalkerEvent> ev0, ev1;
  const auto a = run(false, ev0), b = run(true, ev1);
  EXPECT_TRUE(ev0.empty());
  for (const auto& e : ev1) {
    EXPECT_NE(e.what.find("loosened by 0.5 mm"), std::string::npos) << e.t << ": " << e.what;
    EXPECT_EQ(e.what.find("terminal"), std::string::npos) << e.t << ": " << e.what;
  }
  double worst = 0;
  for (size_t n = 0; n < a.size(); ++n) worst = std::max(worst, (a[n] - b[n]).norm());
  EXPECT_LT(worst, 0.002);
}

TEST(WalkerBehaviour, AnyWeightAtZeroLeavesEveryQpSolved) {
  // a weight of 0 (the paper's terms switched off one by one) never leaves a QP unsolved:
  // the jerk weight epsilon (which validate keeps positive) and the least footstep weight keep
  // the translation QP strictly convex
  for (const char* name : {"alpha", "beta", "gamma", "gamma_double", "com_centring", "alpha_yaw", "beta_yaw", "gamma_yaw"})
    for (const char* session : {"paper-fig4-slow.yaml", "paper-fig7-lateral.yaml", "paper-fig6-turn-in-place.yaml"}) {
      WalkerParams p;
      forEachParam(p, [&](const char* n, auto& v) {
        if (std::string(n) == name) v = 0;
      });
      const Walk w = walk(walksim::loadSession(kSessions + session), p);
      EXPECT_EQ(w.failures, 0) << name << " = 0, " << session;
      EXPECT_LT(w.worst_kkt, 1e-8) << name << " = 0, " << session;
    }
}

TEST(WalkerBehaviour, WithoutCopCentringEveryQpIsStillSolved) {
  // gamma = 0 (and in double support too): nothing weighs a footstep but the constraints, and
  // the QP is only semidefinite without the least footstep weight the walker adds
  WalkerParams p;
  p.gamma = 0.0;
  p.gamma_double = 0.0;
  const walksim::Session s = walksim::loadSession(kSessions + "paper-fig3.yaml");
  const Walk w = walk(s, p);
  EXPECT_EQ(w.failures, 0);
  EXPECT_EQ(w.solves, 201);
  EXPECT_LT(w.worst_kkt, 1e-8);
  EXPECT_EQ(w.steps.size(), walk(s).steps.size());  // as many steps as with centring
}

TEST(WalkerBehaviour, ARestartAroundTheLastLandingOfAStopIsPlannedWithoutFailure) {
  // walk, stop, and a new command from 0.3 s before to 0.2 s after the stop's last landing:
  // every translation QP solved (KKT), none relaxed, the CoP in its polygon
  int cases = 0;
  for (const char* walk_cmd : {"vx: 0.3", "vy: -0.1", "wz: 0.5", "vx: -0.15, wz: 0.3"})
    for (const char* again : {"vx: 0.01", "vx: 0.3", "vy: 0.1", "wz: -0.5", "vx: -0.15, wz: -0.4"}) {
      const std::string head = std::string("duration: 3.0\nevents:\n  - {t: 0.0, set: {") + walk_cmd +
                               "}}\n  - {t: 2.0, stop: {}}\n";
      const Walk stopped = walk(walksim::parseSession("duration: 6.0\nevents:\n  - {t: 0.0, set: {" +
                                                          std::string(walk_cmd) + "}}\n  - {t: 2.0, stop: {}}\n",
                                                      "stop.yaml"));
      const double last = stopped.steps.back().t_touchdown;
      for (int ms = -300; ms <= 200; ms += 50) {
        char ev[160];
        std::snprintf(ev, sizeof ev, "  - {t: %.3f, set: {%s}}\n", last + ms * 1e-3, again);
        std::string text = head + ev;
        text.replace(text.find("3.0"), 3, "8.0");
        const Walk w = walk(walksim::parseSession(text, "restart.yaml"));
        SCOPED_TRACE(testing::Message() << walk_cmd << ", stop, " << again << " " << ms << " ms after the last landing");
        EXPECT_EQ(w.failures, 0);
        EXPECT_LT(w.worst_kkt_relative, 1e-7);  // rounding; a wrong active set is 1e-3 or more
        EXPECT_LT(w.worst_cop_sample, 1e-6);
        for (const auto& e : w.events) ADD_FAILURE() << e.t << ": " << e.what;
        EXPECT_GT(w.steps.size(), stopped.steps.size()) << "it walks again";
        ++cases;
      }
    }
  EXPECT_EQ(cases, 4 * 5 * 11);
}

TEST(WalkerBehaviour, TwoHundredWildSessionsArePlannedWithoutAFailure) {
  // every translation QP optimal (KKT) and unrelaxed, the CoP in its polygon: before the FSM
  // stood again when a reference vanished within the start's double support, 13 of the 200 had
  // relaxed or infeasible QPs (the walk began a sample after plans that had brought the CoM back)
  int failures = 0, relaxed = 0, equal_yaw_dropped = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const Walk w = walk(walksim::parseSession(walksim_test::wildSession(seed), "wild-" + std::to_string(seed) + ".yaml"));
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    EXPECT_EQ(w.failures, 0);
    EXPECT_LT(w.worst_kkt_relative, 1e-7);
    EXPECT_LT(w.worst_cop_sample, 1e-6);
    failures += w.failures;
    for (const auto& e : w.events) {
      // the orientation QP's own soft part: the stop's equal yaws given up, every limit (30)-(33) kept
      if (e.what == "orientation QP relaxed to level 1") {
        ++equal_yaw_dropped;
        continue;
      }
      ++relaxed;
      ADD_FAILURE() << e.t << ": " << e.what;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(relaxed, 0);
  EXPECT_LE(equal_yaw_dropped, 12);  // measured: 6, in 4 of the 200
}

TEST(WalkerBehaviour, AStopSettlesBetweenTheFeetWithinOneAndAHalfSeconds) {
  // whatever the walk that stops, within 1.5 s of the last landing the planned CoM is within
  // 5 mm of the feet's middle and slower than 1 mm/s, and stays so
  const WalkerParams p;
  int cases = 0;
  for (double vx : {-0.2, 0.0, 0.2, 0.3})
    for (double vy : {-0.1, 0.0, 0.1})
      for (double wz : {-0.3, 0.0, 0.3}) {
        if (vx == 0 && vy == 0 && wz == 0) continue;
        PatternGenerator pg(p);
        double last_landing = -1;
        double worst_off = 0, worst_speed = 0;
        for (int64_t n = 0; n <= 16000; ++n) {
          const double t = n * p.control_dt;
          pg.setCommand(t < 8.0 ? VelocityCommand{vx, vy, wz} : VelocityCommand{});
          const WalkingReference& r = pg.tick();
          if (r.phase == Phase::Double && t > 8.0) last_landing = std::max(last_landing, pg.footsteps().back().t_touchdown);
          if (last_landing > 0 && t >= last_landing + 1.5 && pg.footsteps().back().t_touchdown == last_landing) {
            const Eigen::Vector2d mid(0.5 * (r.foot[0].x + r.foot[1].x), 0.5 * (r.foot[0].y + r.foot[1].y));
            worst_off = std::max(worst_off, (r.com.head<2>() - mid).norm());
            worst_speed = std::max(worst_speed, r.com_vel.head<2>().norm());
          }
        }
        SCOPED_TRACE(testing::Message() << "vx " << vx << " vy " << vy << " wz " << wz);
        ASSERT_GT(last_landing, 8.0);
        ASSERT_LT(last_landing, 14.5);  // it stopped, and was watched for at least 1.5 s
        EXPECT_LT(worst_off, 0.005);
        EXPECT_LT(worst_speed, 0.001);
        ++cases;
      }
  EXPECT_EQ(cases, 35);
}

}  // namespace
}  // namespace walker
