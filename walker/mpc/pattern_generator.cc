#include "walker/mpc/pattern_generator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace walker {

namespace {
const WalkerParams& validated(const WalkerParams& p) {
  validate(p);
  return p;
}
}  // namespace

namespace {
// Whether the foot now in the air lands as footstep 1 of the preview: in single support, when
// the first previewed footstep begins where the present support ends
bool swingLandsAsStep1(const SupportState& now, const Preview& pv, int64_t i) {
  return now.phase == SupportPhase::Single && pv.steps() >= 1 && i + pv.step_begin[0] == now.end;
}

StartPose sideBySide(const WalkerParams& p) {
  StartPose s;
  s.feet[0] = {0.0, p.feet_distance / 2.0, 0.0};
  s.feet[1] = {0.0, -p.feet_distance / 2.0, 0.0};
  return s;
}
}  // namespace

PatternGenerator::PatternGenerator(const WalkerParams& p) : PatternGenerator(p, sideBySide(p)) {}

PatternGenerator::PatternGenerator(const WalkerParams& p, const StartPose& start)
    : p_(validated(p)),
      m_(p.N, p.T, p.com_height / p.g),
      fsm_(p),
      cop_(p),
      place_(p),
      limits_(ReferenceLimits::of(p_)),
      oqp_(p_, m_),
      tqp_(p_, m_, cop_, place_),
      mean_loop_(2 * p_.samplesPerStep(), {p_.mean_velocity_gain, p_.mean_velocity_gain_y}, p_.mean_velocity_correction_max),
      tps_(p.ticksPerSample()) {
  ground_[0] = start.feet[0];
  ground_[1] = start.feet[1];
  support_.phase = SupportPhase::Double;
  support_.foot = other(p.first_swing);
  for (int a = 0; a < 2; ++a) {
    c_[a] = Eigen::Vector3d(start.com[a], 0.0, 0.0);
    footyaw_[a] = Eigen::Vector3d(start.feet[a].yaw, 0.0, 0.0);
  }
  trunk_ = Eigen::Vector3d(0.5 * (start.feet[0].yaw + start.feet[1].yaw), 0.0, 0.0);
  footsteps_.reserve(1024);
  for (int f = 0; f < 2; ++f) {
    Footstep s;
    s.index = f;
    s.foot = static_cast<Foot>(f);
    s.x = ground_[f].x;
    s.y = ground_[f].y;
    footsteps_.push_back(s);
  }
  prev_u_ = Eigen::VectorXd::Zero(2 * p.N);
  prepareStart();
}

// Standing, and the support patterns a walk from rest goes through in its first gait period,
// are the same for any command (the FSM's, from the first sample with a reference): their QP
// factors are made now, so that the first steps find them cached instead of making each the first time
// (4-10 us in the control loop). runMpc's inputs as far as the factor depends on them.
void PatternGenerator::prepareStart() {
  SupportState s = support_;
  Preview pv;
  OrientationPlan yaw;
  yaw.trunk = yaw.trunk_rate = yaw.foot[0] = yaw.foot[1] = Eigen::VectorXd::Zero(p_.N + 1);
  TranslationInput in;
  in.support = ground_[static_cast<int>(s.foot)];
  in.stopping = true;
  pv.build(fsm_, s, 0, p_.N, false);  // standing, before any reference
  tqp_.prepare(pv, yaw, in);
  in.stopping = false;
  const int period = 2 * p_.samplesPerStep();
  for (int64_t i = 0; i < period; ++i) {
    fsm_.advance(s, i, true);
    pv.build(fsm_, s, i, p_.N, true);
    in.swing_lands_as_step1 = swingLandsAsStep1(s, pv, i);
    in.time_to_touchdown =
        s.phase == SupportPhase::Single ? static_cast<double>(s.start + fsm_.swingSamples() - i) * p_.T : 0.0;
    tqp_.prepare(pv, yaw, in);
  }
}

void PatternGenerator::event(double t, std::string what) {
  if (events_.size() < kMaxEvents) events_.push_back({t, std::move(what)});
  else ++events_dropped_;
}

void PatternGenerator::setCommand(const VelocityCommand& c) {
  if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.wz))
    throw std::invalid_argument("velocity command: expected finite vx, vy and wz");
  cmd_ = c;
  aim_ = limits_.saturate(c);
}

FootPose PatternGenerator::stanceBeside(Foot stance) const {
  const FootPose& s = ground_[static_cast<int>(stance)];
  const Eigen::Vector2d o = rot2(footyaw_[static_cast<int>(stance)][0]) *
                            Eigen::Vector2d(0.0, -side(stance) * p_.feet_distance);
  return {s.x + o.x(), s.y + o.y(), footyaw_[static_cast<int>(stance)][0]};
}

const WalkingReference& PatternGenerator::tick() {
  const int64_t n = n_;
  ref_.replanned = false;
  if (n % tps_ == 0) {
    if (n > 0) {  // the state at the new sample, exactly as (2)-(4) predicted it
      for (int a = 0; a < 2; ++a) {
        c_[a] = integrateJerk(c_[a], jerk_[a], p_.T);
        footyaw_[a] = integrateJerk(footyaw_[a], foot_jerk_[a], p_.T);
      }
      trunk_ = integrateJerk(trunk_, trunk_jerk_, p_.T);
    }
    if (swinging_ && n == touchTick()) {  // touch-down, always on a sample instant
      const int f = static_cast<int>(swing_);
      footyaw_[f][1] = footyaw_[f][2] = 0.0;  // (29) made these zero up to rounding
      ground_[f] = {target_.x(), target_.y(), footyaw_[f][0]};
      swinging_ = false;
      Footstep s;
      s.index = static_cast<int>(footsteps_.size());
      s.foot = swing_;
      s.t_liftoff = lift_tick_ * p_.control_dt;
      s.t_touchdown = n * p_.control_dt;
      s.x = target_.x();
      s.y = target_.y();
      s.yaw = footyaw_[f][0];
      footsteps_.push_back(s);
    }
    for (int f = 0; f < 2; ++f)
      if (have_measured_[f]) {
        have_measured_[f] = false;
        if (!(swinging_ && f == static_cast<int>(swing_))) {
          // the measured yaw, unwrapped next to the planned one (which may have turned past pi)
          const double yaw = footyaw_[f][0] + std::remainder(measured_[f].yaw - footyaw_[f][0], 2.0 * M_PI);
          // the plan moves at once; the sole reference glides over one sample period (a jump
          // in the IK's target would kick the robot)
          anchored_from_[f] = {ground_[f].x, ground_[f].y, footyaw_[f][0]};
          anchored_tick_[f] = n;
          ground_[f] = {measured_[f].x, measured_[f].y, yaw};
          footyaw_[f] = {yaw, 0.0, 0.0};  // a foot on the ground does not turn
        }
      }
    const int64_t i = n / tps_;
    landEarlyIfPushed(i, n);  // before the plan takes the measured CoM: their DCMs differ
    liftLateIfPushed(i, n);
    const double moved = takeMeasuredCom();
    runMpc(i);
    stats_.com_correction = moved;
    ref_.replanned = moved > 0;
  }
  interpolate(n);
  ++n_;
  return ref_;
}

// setMeasuredCom's state into the plan's, beyond the dead band: the excess of the DCM error
// over com_feedback_band, taken as the same fraction of the position and velocity errors (so a
// state on the band's edge is left alone, and the correction grows from zero). Returns it [m].
double PatternGenerator::takeMeasuredCom() {
  if (!have_measured_com_) return 0.0;
  have_measured_com_ = false;
  Eigen::Vector2d ep, ev;
  const double dcm = measuredComError(ep, ev);
  if (!(dcm > p_.com_feedback_band)) return 0.0;  // (a NaN measurement is refused too)
  const double s = 1.0 - p_.com_feedback_band / dcm;
  for (int a = 0; a < 2; ++a) {
    c_[a][0] += s * ep[a];
    c_[a][1] += s * ev[a];
  }
  return dcm - p_.com_feedback_band;
}

// How far the measured CoM (setMeasuredCom) lies from the plan's at this sample: in position ep
// and velocity ev, and in DCM terms, |ep + ev / omega| (returned) [m].
double PatternGenerator::measuredComError(Eigen::Vector2d& ep, Eigen::Vector2d& ev) const {
  ep = measured_com_ - Eigen::Vector2d(c_[0][0], c_[1][0]);
  ev = measured_com_vel_ - Eigen::Vector2d(c_[0][1], c_[1][1]);
  return (ep + ev / p_.omega()).norm();
}

// The step timing that adapts (ours): the measured DCM beyond the stance sole and away from the
// plan's (a push) leaves no landing at the planned time that catches it, as the DCM runs away
// from any CoP at e^(omega t) ((7)-(8)); so the swing, in the air long enough to have cleared the
// ground, lands early_touchdown_lead from now instead. The support ends there (the preview, the
// CoP rows and the QP's reach of the swing all follow), the swing's x and y are re-aimed from
// where they are as at every sample, and its height glides down from where it is.
void PatternGenerator::landEarlyIfPushed(int64_t i, int64_t now) {
  if (!p_.early_touchdown || !have_measured_com_ || !swinging_ || support_.phase != SupportPhase::Single) return;
  const int64_t soon = i + p_.earlyLeadSamples();
  if (i - support_.start < p_.earlyAfterSamples() || support_.touch <= soon) return;
  Eigen::Vector2d ep, ev;
  if (!(measuredComError(ep, ev) > p_.early_touchdown_dcm_error)) return;  // (a NaN is refused too)
  const double beyond = measuredDcmBeyond(support_.foot);
  if (!(beyond > p_.early_touchdown_margin)) return;
  const Eigen::Vector3d z = swingZ(now);
  const int64_t planned_touch = support_.touch;
  support_.touch = soon;
  support_.end = soon + p_.dsSamples();
  qz_.plan(z[0], z[1], z[2], 0.0, (touchTick() - now) * p_.control_dt);
  zplan_tick_ = now;
  z_replanned_ = true;
  char what[160];
  std::snprintf(what, sizeof what,
                "early touch-down: the measured DCM %.1f cm beyond the stance sole; the swing lands at %.2f s, "
                "not %.2f s",
                100.0 * beyond, soon * p_.T, planned_touch * p_.T);
  event(now * p_.control_dt, what);
}

// How far the measured DCM (setMeasuredCom) lies beyond the sole of f on the ground: its distance
// to the sole's rectangle [m] (0 inside).
double PatternGenerator::measuredDcmBeyond(Foot f) const {
  const Eigen::Vector2d xi = measured_com_ + measured_com_vel_ / p_.omega();
  const FootPose& g = ground_[static_cast<int>(f)];
  const Eigen::Vector2d l = rot2(g.yaw).transpose() * (xi - Eigen::Vector2d(g.x, g.y));
  return std::hypot(std::max(0.0, std::abs(l.x()) - p_.foot_length / 2),
                    std::max(0.0, std::abs(l.y()) - p_.foot_width / 2));
}

// The step timing that adapts, at lift-off (ours): once the foot due to lift is up, the other
// carries the robot alone, so a measured DCM far beyond that other sole (a push toward the stance
// side tips the robot over its stance sole's outer edge, the swing landing in the air) would drop
// the robot. At the sample before the lift-off (the last over which the plan could move its CoP
// onto the other sole, the CoP rows constraining t_{i+1}) the double support is made
// late_liftoff_hold longer, its CoP rows those of both soles (translationInput): the plan brings
// the CoM over between the feet, the stabiliser's CoP with it, and the preview and the steps
// after it all follow. The hold's length is fixed when it begins, so that every plan made during
// it knows when the foot lifts.
void PatternGenerator::liftLateIfPushed(int64_t i, int64_t now) {
  // the last sample of a step that a next one follows (not the last of a stop), its swing landed
  if (!p_.late_liftoff || !have_measured_com_ || fsm_.heldDown(support_) || support_.phase != SupportPhase::Single ||
      i != support_.end - 1 || i < support_.touch || (support_.steps_left == 0 && !support_.resumed))
    return;
  const double beyond = measuredDcmBeyond(other(support_.foot));
  if (!(beyond > p_.late_liftoff_margin)) return;  // (a NaN is refused too)
  support_.end += p_.lateHoldSamples();
  // the parallelogram of both soles' outer edges, shrunk by the CoP margin, in the stance foot's
  // frame (the other sole taken at the stance sole's yaw): inside their convex hull, and four
  // edges as a sole's (the QP's rows per sample). Made once: a foot on the ground re-anchored
  // during the hold moves by millimetres.
  const FootPose& s = ground_[static_cast<int>(support_.foot)];
  const FootPose& o = ground_[static_cast<int>(other(support_.foot))];
  const Eigen::Vector2d d = rot2(s.yaw).transpose() * Eigen::Vector2d(o.x - s.x, o.y - s.y);
  const double hl = p_.foot_length / 2 - p_.cop_margin, hw = p_.foot_width / 2 - p_.cop_margin;
  const double sg = d.y() >= 0 ? 1.0 : -1.0;
  held_poly_ = ConvexPolygon::fromVertices(
      {{-hl, -sg * hw}, {hl, -sg * hw}, {d.x() + hl, d.y() + sg * hw}, {d.x() - hl, d.y() + sg * hw}});
  held_centre_ = d / 2;
  char what[160];
  std::snprintf(what, sizeof what,
                "late lift-off: the measured DCM %.1f cm beyond the sole that would carry the robot; the %s foot "
                "lifts at %.2f s, not %.2f s",
                100.0 * beyond, support_.foot == Foot::Left ? "left" : "right", support_.end * p_.T,
                (support_.end - p_.lateHoldSamples()) * p_.T);
  event(now * p_.control_dt, what);
}

// The swing foot's height, rate and acceleration at tick n: the swing's profile, or after an early
// touch-down its re-plan.
Eigen::Vector3d PatternGenerator::swingZ(int64_t n) const {
  if (z_replanned_) return qz_.at((n - zplan_tick_) * p_.control_dt);
  const double D = (touchTick() - lift_tick_) * p_.control_dt;
  return swingHeight(p_.swing_height, (n - lift_tick_) * p_.control_dt / D, D);
}

void PatternGenerator::runMpc(int64_t i) {
  walk_ = limits_.approach(walk_, aim_, p_.T);
  // walking while either is not zero: a ramp through zero on its way to the other side (a
  // reversal) is no stop, and a ramp down to a stop walks until it gets there
  const bool reference = !walk_.isZero() || !aim_.isZero();
  const int64_t now = i * tps_;
  fsm_.advance(support_, i, reference);
  if (support_.phase == SupportPhase::Single && support_.start == i) liftOff(now);
  preview_.build(fsm_, support_, i, p_.N, reference);

  // §IV first: the yaws of trunk and feet over the preview
  oqp_.solve(fsm_, preview_, trunk_, footyaw_, walk_.wz, yaw_);
  trunk_jerk_ = yaw_.jerk_trunk;
  foot_jerk_[0] = yaw_.jerk_foot[0];
  foot_jerk_[1] = yaw_.jerk_foot[1];

  // then §III/§V: CoM jerks and footsteps
  Eigen::Vector3d sx(target_.x(), 0, 0), sy(target_.y(), 0, 0);  // swing state now
  if (swinging_) {
    const double tq = (now - plan_tick_) * p_.control_dt;
    sx = qx_.at(tq);
    sy = qy_.at(tq);
  }
  const TranslationInput in = translationInput(i, now, reference, sx, sy);
  const auto t0 = std::chrono::steady_clock::now();
  tqp_.solve(preview_, yaw_, in, sol_);
  qp_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  recordStats(i, reference);
  followSolution(now);
  reaimSwing(in, now, sx, sy);
}

// A step begins: the foot that is not the stance foot lifts off now.
void PatternGenerator::liftOff(int64_t now) {
  swing_ = other(support_.foot);
  swinging_ = true;
  z_replanned_ = false;
  lift_tick_ = now;
  const FootPose& g = ground_[static_cast<int>(swing_)];
  target_ = {g.x, g.y};
  qx_.plan(g.x, 0, 0, g.x, (touchTick() - now) * p_.control_dt);
  qy_.plan(g.y, 0, 0, g.y, (touchTick() - now) * p_.control_dt);
  plan_tick_ = now;
}

// What the translation QP starts from: the CoM, the support, the reference corrected by the
// mean-velocity loop, the swing foot's state (sx, sy: its x and y with their rates) and aim.
TranslationInput PatternGenerator::translationInput(int64_t i, int64_t now, bool reference, const Eigen::Vector3d& sx,
                                                    const Eigen::Vector3d& sy) {
  TranslationInput in;
  in.cx = c_[0];
  in.cy = c_[1];
  in.support = ground_[static_cast<int>(support_.foot)];
  // the CoM's velocity now in the trunk frame, for the mean-velocity loop
  const Eigen::Vector2d v = rot2(-trunk_[0]) * Eigen::Vector2d(c_[0][1], c_[1][1]);
  in.vref = Eigen::Vector2d(walk_.vx, walk_.vy) + mean_loop_.update(aim_, walk_, reference, v, p_.T, limits_);
  in.stopping = !reference;
  in.swing_lands_as_step1 = swingLandsAsStep1(support_, preview_, i);
  in.swing_pos = {sx[0], sy[0]};
  in.swing_target = swinging_ ? target_ : Eigen::Vector2d(ground_[static_cast<int>(swing_)].x,
                                                            ground_[static_cast<int>(swing_)].y);
  in.time_to_touchdown = swinging_ ? (touchTick() - now) * p_.control_dt : 0.0;
  if (fsm_.heldDown(support_)) {  // a lift-off held down (liftLateIfPushed): the CoP between both soles
    in.held = &held_poly_;
    in.held_centre = held_centre_;
  }
  return in;
}

void PatternGenerator::recordStats(int64_t i, bool reference) {
  stats_.sample = i;
  stats_.status = sol_.status;
  stats_.iterations = sol_.iterations;
  stats_.active = sol_.active;
  stats_.yaw_status = yaw_.status;
  stats_.yaw_iterations = yaw_.iterations;
  stats_.yaw_relaxed = yaw_.relaxed;
  stats_.fallback = sol_.status != QpStatus::Optimal;
  stats_.saturated = saturated();
  stats_.short_x = mean_loop_.limitedX();
  stats_.short_y = mean_loop_.limitedY();
  stats_.walking = reference;
}

// The QP's jerks, or on a failure the last feasible plan's, shifted by the samples since it was
// made; an event for each failure and relaxation.
void PatternGenerator::followSolution(int64_t now) {
  const int N = p_.N;
  if (!stats_.fallback) {
    const Eigen::VectorXd& u = tqp_.result().x;
    const int m = preview_.steps();
    prev_u_.head(N) = u.head(N);
    prev_u_.tail(N) = u.segment(N + m, N);
    fallback_age_ = 0;
    jerk_[0] = sol_.jerk_x;
    jerk_[1] = sol_.jerk_y;
  } else {
    // keep following the last feasible plan, shifted by the samples since it was made
    ++fallback_age_;
    ++qp_failures_;
    const bool have = fallback_age_ < N;
    jerk_[0] = have ? prev_u_[fallback_age_] : 0.0;
    jerk_[1] = have ? prev_u_[N + fallback_age_] : 0.0;
    event(now * p_.control_dt, std::string("translation QP ") + toString(sol_.status) + ": following the previous plan");
  }
  if (sol_.relaxed && !stats_.fallback) {
    const auto mm = [](double m) {
      char b[32];
      std::snprintf(b, sizeof b, "%.1f", m * 1000);
      return std::string(b);
    };
    std::string what = "translation QP relaxed: every constraint loosened by " + mm(sol_.loosened) + " mm";
    if (sol_.soft_terminal)
      what = "translation QP relaxed: the terminal capturability rows soft (the DCM " + mm(sol_.terminal_excess) +
             " mm outside), every other constraint loosened by " + mm(sol_.loosened) + " mm";
    if (sol_.no_terminal)
      what = "translation QP relaxed: the terminal capturability rows dropped (no plan brings the DCM back "
             "within the horizon), every other constraint loosened by " + mm(sol_.loosened) + " mm";
    if (sol_.unplaced_swing)
      what += "; the swing foot's placement rows dropped (no point of its polygon within its reach)";
    event(now * p_.control_dt, what);
  }
  if (yaw_.relaxed > 0)
    event(now * p_.control_dt, "orientation QP relaxed to level " + std::to_string(yaw_.relaxed));
}

void PatternGenerator::reaimSwing(const TranslationInput& in, int64_t now, const Eigen::Vector3d& sx,
                                  const Eigen::Vector3d& sy) {
  // re-aim the swing foot at its landing point
  if (swinging_) {
    if (in.swing_lands_as_step1 && !stats_.fallback) {
      target_ = {sol_.steps[0].x, sol_.steps[0].y};
    } else {
      for (int j = 1; j <= p_.N; ++j)
        if (preview_.state[j].start != support_.start) {
          if (preview_.state[j].phase == SupportPhase::Double) {
            const FootPose b = stanceBeside(support_.foot);
            target_ = {b.x, b.y};
          }
          break;
        }
    }
    const double D = (touchTick() - now) * p_.control_dt;
    qx_.plan(sx[0], sx[1], sx[2], target_.x(), D);
    qy_.plan(sy[0], sy[1], sy[2], target_.y(), D);
    plan_tick_ = now;
  }
}

void PatternGenerator::interpolate(int64_t n) {
  const int64_t i = n / tps_;
  const double tau = (n - i * tps_) * p_.control_dt;
  ref_.tick = n;
  ref_.t = n * p_.control_dt;
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d s = integrateJerk(c_[a], jerk_[a], tau);
    ref_.com[a] = s[0];
    ref_.com_vel[a] = s[1];
    ref_.com_acc[a] = s[2];
  }
  ref_.com[2] = p_.com_height;
  ref_.com_vel[2] = ref_.com_acc[2] = 0.0;
  const Eigen::Vector3d tr = integrateJerk(trunk_, trunk_jerk_, tau);
  ref_.trunk_yaw = tr[0];
  ref_.trunk_rate = tr[1];
  const double hg = p_.com_height / p_.g;
  ref_.cop = {ref_.com[0] - hg * ref_.com_acc[0], ref_.com[1] - hg * ref_.com_acc[1]};  // (7)-(8)

  const bool in_air = swinging_ && n > lift_tick_ && n < touchTick();
  ref_.phase = !in_air ? Phase::Double : support_.foot == Foot::Left ? Phase::Left : Phase::Right;
  for (int f = 0; f < 2; ++f) {
    FootReference& fr = ref_.foot[f];
    fr.yaw = integrateJerk(footyaw_[f], foot_jerk_[f], tau)[0];
    if (in_air && f == static_cast<int>(swing_)) {
      const double tq = (n - plan_tick_) * p_.control_dt;
      fr.x = qx_.at(tq)[0];
      fr.y = qy_.at(tq)[0];
      fr.z = std::max(0.0, swingZ(n)[0]);  // (a re-planned descent may dip below the ground)
      fr.contact = false;
    } else {
      fr.x = ground_[f].x;
      fr.y = ground_[f].y;
      fr.z = 0.0;
      fr.contact = true;
      const int64_t k = n - anchored_tick_[f];
      if (k >= 0 && k < tps_) {  // gliding to a measured pose (setMeasuredFoot)
        const double s = static_cast<double>(k) / tps_, w = s * s * (3.0 - 2.0 * s);
        const FootPose& a = anchored_from_[f];
        fr.x = a.x + w * (fr.x - a.x);
        fr.y = a.y + w * (fr.y - a.y);
        fr.yaw = a.yaw + w * (fr.yaw - a.yaw);
      }
    }
  }
}

}  // namespace walker
