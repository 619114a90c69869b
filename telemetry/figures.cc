#include "telemetry/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "telemetry/plots.h"
#include "walker/mpc/types.h"

namespace telemetry {
namespace {

// A world-frame vector (x, y) in the frame turned by yaw.
Eigen::Vector2d inFrame(double yaw, double x, double y) { return walker::rot2(yaw).transpose() * Eigen::Vector2d(x, y); }

Series line(const std::vector<double>& x, const std::vector<double>& y, unsigned char b, unsigned char g,
            unsigned char r, const std::string& label, int thickness) {
  return {x, y, b, g, r, label, thickness};
}

void topView(const std::string& dir, const std::string& title, const RunSeries& s, const std::vector<FrameStep>& steps,
             const FigureParams& p) {
  std::vector<FootRect> feet;
  for (const FrameStep& st : steps) {
    if (st.measured) feet.push_back({st.meas_x, st.meas_y, st.meas_yaw, st.left, true});
    feet.push_back({st.x, st.y, st.yaw, st.left, false});
  }
  std::vector<Series> top = {line(s.cop_x, s.cop_y, 0, 0, 0, "CoP", 1), line(s.com_x, s.com_y, 30, 30, 220, "CoM", 2)};
  if (s.measured) top.push_back(line(s.meas_com_x, s.meas_com_y, 0, 150, 255, "measured CoM", 1));
  plotTopView(dir + "/topview.png",
              title + ": CoM (red" + (s.measured ? ", measured orange" : "") + "), CoP (black), footsteps" +
                  (s.measured ? " (measured filled)" : ""),
              top, feet, p.foot_length, p.foot_width);
}

void velocityAndYaw(const std::string& dir, const std::string& title, const RunSeries& s) {
  const size_t n = s.t.size();
  std::vector<double> rvx(n), rvy(n);
  for (size_t k = 0; k < n; ++k) {  // the trunk-frame reference in the world frame
    const Eigen::Vector2d v = walker::rot2(s.trunk_yaw[k]) * Eigen::Vector2d(s.ref_vx[k], s.ref_vy[k]);
    rvx[k] = v.x();
    rvy[k] = v.y();
  }
  std::vector<Series> vel = {line(s.t, rvx, 220, 120, 30, "ref vx", 1), line(s.t, rvy, 140, 200, 90, "ref vy", 1),
                             line(s.t, s.com_vx, 30, 30, 220, "com vx", 2), line(s.t, s.com_vy, 30, 140, 240, "com vy", 2)};
  std::vector<Series> yaw = {line(s.t, s.trunk_yaw, 30, 30, 220, "trunk", 2),
                             line(s.t, s.foot_yaw[0], 200, 140, 60, "left foot", 2),
                             line(s.t, s.foot_yaw[1], 60, 160, 60, "right foot", 2)};
  if (s.measured) {
    vel.push_back(line(s.t, s.meas_vx, 140, 140, 255, "measured vx", 1));
    vel.push_back(line(s.t, s.meas_vy, 140, 210, 255, "measured vy", 1));
    yaw.push_back(line(s.t, s.meas_yaw, 0, 0, 0, "measured trunk", 1));
  }
  plotLines(dir + "/velocity.png", title + ": CoM velocity and reference (world frame)", "t [s]", "m/s", vel);
  plotLines(dir + "/orientation.png", title + ": yaw of trunk and feet", "t [s]", "rad", yaw);
}

// Fig. 4 and Fig. 7: the CoM speed in the trunk frame, forward and sideways.
void trunkFrameSpeeds(const std::string& dir, const std::string& title, const RunSeries& s, const FigureParams& p) {
  const size_t n = s.t.size();
  std::vector<double> fwd(n), lat(n), mfwd, mlat;
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d v = inFrame(s.trunk_yaw[k], s.com_vx[k], s.com_vy[k]);
    fwd[k] = v.x();
    lat[k] = v.y();
  }
  if (s.measured) {
    mfwd.resize(n);
    mlat.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d v = inFrame(s.meas_yaw[k], s.meas_vx[k], s.meas_vy[k]);
      mfwd[k] = v.x();
      mlat[k] = v.y();
    }
  }
  std::vector<Series> f4 = {line(s.t, s.ref_vx, 200, 80, 30, "reference", 2), line(s.t, s.walk_vx, 200, 170, 120, "planned for", 1),
                            line(s.t, fwd, 30, 30, 220, "CoM", 2)};
  if (s.measured) f4.push_back(line(s.t, mfwd, 0, 150, 255, "measured CoM", 1));
  plotLines(dir + "/fig4-forward-speed.png", title + ": forward speed of the CoM (trunk frame)", "t [s]", "m/s", f4);
  // the mean lateral speed over the prediction horizon starting at each row
  std::vector<double> mt, mean;
  std::vector<double> prefix(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + lat[k];
  for (size_t a = 0, b = 0; a < n; ++a) {
    while (b < n && s.t[b] < s.t[a] + p.horizon - 1e-9) ++b;
    if (b >= n) break;
    mt.push_back(s.t[a]);
    mean.push_back((prefix[b] - prefix[a]) / static_cast<double>(b - a));
  }
  std::vector<Series> f7 = {line(s.t, lat, 30, 30, 220, "CoM", 2), line(mt, mean, 150, 150, 150, "mean over horizon", 2),
                            line(s.t, s.ref_vy, 200, 80, 30, "reference", 2), line(s.t, s.walk_vy, 200, 170, 120, "planned for", 1)};
  if (s.measured) f7.push_back(line(s.t, mlat, 0, 150, 255, "measured CoM", 1));
  plotLines(dir + "/fig7-lateral-speed.png", title + ": lateral speed of the CoM (trunk frame)", "t [s]", "m/s", f7);
}

// Along the stance sole over each single support: where the CoP travels from heel to toe.
void copInSole(const std::string& dir, const std::string& title, const RunSeries& s, const FigureParams& p) {
  std::vector<Series> curves;
  const size_t n = s.t.size();
  bool first = true;
  for (size_t a = 0; a < n;) {
    if (s.phase[a] == 0) {
      ++a;
      continue;
    }
    size_t b = a;
    while (b < n && s.phase[b] == s.phase[a]) ++b;
    const int f = s.phase[a] - 1;
    const double t0 = s.t[a], t1 = s.t[b - 1];
    if (t1 > t0) {
      Series plan = line({}, {}, 0, 0, 0, first ? "planned CoP" : "", 1);
      Series meas = line({}, {}, 200, 40, 200, first && s.measured ? "measured CoP" : "", 1);
      for (size_t k = a; k < b; ++k) {
        plan.x.push_back((s.t[k] - t0) / (t1 - t0));
        plan.y.push_back(inFrame(s.foot_yaw[f][k], s.cop_x[k] - s.foot_x[f][k], s.cop_y[k] - s.foot_y[f][k]).x());
        if (s.measured) {
          meas.x.push_back(plan.x.back());
          meas.y.push_back(
              inFrame(s.foot_yaw[f][k], s.meas_cop_x[k] - s.foot_x[f][k], s.meas_cop_y[k] - s.foot_y[f][k]).x());
        }
      }
      if (s.measured) curves.push_back(meas);
      curves.push_back(plan);
      first = false;
    }
    a = b;
  }
  const double h = p.foot_length / 2;
  curves.push_back(line({0, 1}, {h, h}, 120, 120, 120, "toe and heel", 1));
  curves.push_back(line({0, 1}, {-h, -h}, 120, 120, 120, "", 1));
  plotLines(dir + "/cop-in-sole.png", title + ": CoP along the stance sole (heel -, toe +) over each single support",
            "fraction of the single support", "m", curves);
}

void copMeasured(const std::string& dir, const std::string& title, const RunSeries& s) {
  if (!s.measured) return;
  plotLines(dir + "/cop-measured.png", title + ": measured CoP against the planned one", "t [s]", "m",
            {line(s.t, s.cop_x, 0, 0, 0, "planned x", 2), line(s.t, s.meas_cop_x, 200, 40, 200, "measured x", 1),
             line(s.t, s.cop_y, 120, 120, 120, "planned y", 2), line(s.t, s.meas_cop_y, 40, 160, 40, "measured y", 1)});
}

}  // namespace

void RunSeries::halve() {
  auto keepEven = [](auto& v) {
    size_t w = 0;
    for (size_t k = 0; k < v.size(); k += 2) v[w++] = v[k];
    v.resize(w);
  };
  for (auto* v : {&t, &ref_vx, &ref_vy, &ref_wz, &walk_vx, &walk_vy, &trunk_yaw, &com_x, &com_y, &com_vx, &com_vy, &cop_x, &cop_y,
                  &foot_x[0], &foot_x[1], &foot_y[0], &foot_y[1], &foot_yaw[0], &foot_yaw[1], &meas_com_x, &meas_com_y,
                  &meas_vx, &meas_vy, &meas_yaw, &meas_cop_x, &meas_cop_y, &next_x[0], &next_x[1], &next_y[0], &next_y[1],
                  &next_yaw[0], &next_yaw[1]})
    keepEven(*v);
  keepEven(phase);
  keepEven(next_left[0]);
  keepEven(next_left[1]);
  stride_ *= 2;
}

void RunSeries::add(const FrameState& f) {
  if (seen_++ % stride_ != 0) return;
  if (t.size() >= kMaxRows) {
    halve();
    if ((seen_ - 1) % stride_ != 0) return;
  }
  t.push_back(f.t);
  ref_vx.push_back(f.ref.x());
  ref_vy.push_back(f.ref.y());
  ref_wz.push_back(f.ref.z());
  walk_vx.push_back(f.walk.x());
  walk_vy.push_back(f.walk.y());
  trunk_yaw.push_back(f.trunk_yaw);
  com_x.push_back(f.com.x());
  com_y.push_back(f.com.y());
  com_vx.push_back(f.com_vel.x());
  com_vy.push_back(f.com_vel.y());
  cop_x.push_back(f.cop.x());
  cop_y.push_back(f.cop.y());
  for (int k = 0; k < 2; ++k) {
    foot_x[k].push_back(f.foot[k].x);
    foot_y[k].push_back(f.foot[k].y);
    foot_yaw[k].push_back(f.foot[k].yaw);
  }
  phase.push_back(static_cast<int>(f.phase));  // 0 double, 1 left, 2 right
  for (int k = 0; k < 2; ++k) {
    const bool have = k < f.next_count;
    next_x[k].push_back(have ? f.next[k].x : NAN);
    next_y[k].push_back(have ? f.next[k].y : NAN);
    next_yaw[k].push_back(have ? f.next[k].yaw : NAN);
    next_left[k].push_back(have && f.next[k].left);
  }
  measured = f.measured;
  if (!f.measured) return;
  meas_com_x.push_back(f.meas_com.x());
  meas_com_y.push_back(f.meas_com.y());
  meas_vx.push_back(f.meas_com_vel.x());
  meas_vy.push_back(f.meas_com_vel.y());
  meas_yaw.push_back(f.meas_trunk_yaw);
  meas_cop_x.push_back(f.meas_cop.x());
  meas_cop_y.push_back(f.meas_cop.y());
}

// The first push's recovery, from a second before it to 2.5 s after: seen from above, and over
// time along the direction pushed. The footsteps "planned before" are the MPC's preview on the
// last row before the push; "after", its preview 0.25 s later (two or three samples on).
void pushRecovery(const std::string& dir, const std::string& title, const RunSeries& s, const std::vector<FrameStep>& steps,
                  const FigureParams& p) {
  if (!s.measured || p.pushes.empty() || !(p.omega > 0) || s.t.empty()) return;
  const FigureParams::Push& push = p.pushes.front();
  const double tp = push.t, t0 = tp - 1.0, t1 = tp + 2.5;
  size_t before = 0, after = s.t.size() - 1;
  for (size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] < tp) before = k;
  for (size_t k = s.t.size(); k-- > 0;)
    if (s.t[k] >= tp + 0.25) after = k;
  std::vector<FootRect> feet;
  for (const FrameStep& st : steps)
    if (st.measured && st.t_touchdown >= t0 - 0.8 && st.t_touchdown <= t1) feet.push_back({st.meas_x, st.meas_y, st.meas_yaw, st.left, true});
  for (const size_t row : {before, after})
    for (int k = 0; k < 2; ++k)
      if (std::isfinite(s.next_x[k][row]))
        feet.push_back({s.next_x[k][row], s.next_y[k][row], s.next_yaw[k][row], s.next_left[k][row] != 0, false, row == before});
  Series com = line({}, {}, 30, 30, 220, "planned CoM", 2), meas = line({}, {}, 0, 150, 255, "measured CoM", 2),
         dcm = line({}, {}, 160, 40, 160, "measured DCM", 1);
  // over time, along the push (from where the CoM was as it began)
  const double c0 = push.dx * s.meas_com_x[before] + push.dy * s.meas_com_y[before];
  const auto along = [&](double x, double y) { return push.dx * x + push.dy * y - c0; };
  Series t_dcm = line({}, {}, 160, 40, 160, "measured DCM", 2), t_pdcm = line({}, {}, 220, 160, 220, "planned DCM", 2),
         t_cop = line({}, {}, 0, 0, 0, "measured CoP", 1), t_pcop = line({}, {}, 150, 150, 150, "planned CoP", 1),
         t_mark = line({tp, tp}, {}, 40, 40, 220, "the push", 1);
  double lo = 0, hi = 0;
  for (size_t k = 0; k < s.t.size(); ++k) {
    if (s.t[k] < t0 || s.t[k] > t1) continue;
    const double xi_x = s.meas_com_x[k] + s.meas_vx[k] / p.omega, xi_y = s.meas_com_y[k] + s.meas_vy[k] / p.omega;
    com.x.push_back(s.com_x[k]), com.y.push_back(s.com_y[k]);
    meas.x.push_back(s.meas_com_x[k]), meas.y.push_back(s.meas_com_y[k]);
    dcm.x.push_back(xi_x), dcm.y.push_back(xi_y);
    const double v[4] = {along(xi_x, xi_y), along(s.com_x[k] + s.com_vx[k] / p.omega, s.com_y[k] + s.com_vy[k] / p.omega),
                         along(s.meas_cop_x[k], s.meas_cop_y[k]), along(s.cop_x[k], s.cop_y[k])};
    Series* to[4] = {&t_dcm, &t_pdcm, &t_cop, &t_pcop};
    for (int j = 0; j < 4; ++j) {
      to[j]->x.push_back(s.t[k]), to[j]->y.push_back(v[j]);
      lo = std::min(lo, v[j]), hi = std::max(hi, v[j]);
    }
  }
  t_mark.y = {lo, hi};
  char when[160];
  std::snprintf(when, sizeof when, "%s, push at %.2f s: steps planned before (grey), after (outlined), landed (filled)",
                title.c_str(), tp);
  plotTopView(dir + "/push-recovery.png", when, {com, meas, dcm}, feet, p.foot_length, p.foot_width);
  std::snprintf(when, sizeof when, "%s, push at %.2f s: DCM and CoP along the push, from the CoM at the push", title.c_str(), tp);
  plotLines(dir + "/push-recovery-dcm.png", when, "t [s]", "m", {t_mark, t_pcop, t_cop, t_pdcm, t_dcm});
}

void drawFigures(const std::string& dir, const std::string& title, const RunSeries& s,
                 const std::vector<FrameStep>& steps, const FigureParams& p) {
  pushRecovery(dir, title, s, steps, p);
  topView(dir, title, s, steps, p);
  velocityAndYaw(dir, title, s);
  trunkFrameSpeeds(dir, title, s, p);
  copInSole(dir, title, s, p);
  copMeasured(dir, title, s);
}

}  // namespace telemetry
