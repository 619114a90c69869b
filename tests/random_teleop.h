#pragma once
// Random teleoperation, as careless as a user can be: a new velocity command every `hold`
// seconds, vx and vy uniform in [-1, 1] m/s, wz in [-1.5, 1.5] rad/s (several times what the
// walker can do), and what the walker did with it, open loop.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "tests/kkt.h"
#include "walker/mpc/pattern_generator.h"

namespace walker::test {

struct RandomTeleop {
  uint64_t seed = 1;
  double duration = 20.0;  // [s]
  double hold = 0.05;      // a new command this often [s]
  double max_vx = 1.0, max_vy = 1.0, max_wz = 1.5;

  // The command in force at tick n (a pure function of the seed and n; drawn once per hold,
  // not per tick: seeding the generator is the costly part).
  VelocityCommand at(int64_t n, double control_dt) const {
    const int64_t k = static_cast<int64_t>(std::floor(n * control_dt / hold + 1e-9));
    if (k == drawn_) return last_;
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(k));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    last_.vx = max_vx * u(rng);
    last_.vy = max_vy * u(rng);
    last_.wz = max_wz * u(rng);
    drawn_ = k;
    return last_;
  }

 private:
  mutable int64_t drawn_ = -1;  // the hold last_ was drawn for
  mutable VelocityCommand last_;
};

struct Outcome {
  int samples = 0;
  int qp_failures = 0;            // samples whose translation QP gave no solution
  int nonfinite = 0;              // ticks with a non-finite number in the reference
  double max_com_speed = 0.0;     // of the plan [m/s]
  double max_cop_outside = 0.0;   // planned CoP outside the soles on the ground [m]
  double worst_kkt = 0.0;         // of every translation QP solution (KktResiduals::worstRelative)
  bool within_limits = true;      // every command the MPC planned for within referenceLimits()
};

inline bool finite(const WalkingReference& r) {
  return r.com.allFinite() && r.com_vel.allFinite() && r.com_acc.allFinite() && r.cop.allFinite() &&
         std::isfinite(r.trunk_yaw) && std::isfinite(r.trunk_rate) && std::isfinite(r.foot[0].x) &&
         std::isfinite(r.foot[0].y) && std::isfinite(r.foot[1].x) && std::isfinite(r.foot[1].y) &&
         std::isfinite(r.foot[0].yaw) && std::isfinite(r.foot[1].yaw);
}

inline Outcome drive(const RandomTeleop& s, const WalkerParams& p = {}) {
  PatternGenerator pg(p);
  Outcome o;
  const int64_t ticks = std::llround(s.duration / p.control_dt);
  const int tps = p.ticksPerSample();
  for (int64_t n = 0; n <= ticks; ++n) {
    pg.setCommand(s.at(n, p.control_dt));
    const WalkingReference& r = pg.tick();
    if (!finite(r)) {
      ++o.nonfinite;
      break;
    }
    o.max_com_speed = std::max(o.max_com_speed, r.com_vel.head<2>().norm());
    o.max_cop_outside = std::max(o.max_cop_outside, r.copOutside(pg.copPolygons()));
    const VelocityCommand& w = pg.walkingCommand();
    const ReferenceLimits& l = pg.referenceLimits();
    o.within_limits = o.within_limits && w.vx <= l.vx_forward && w.vx >= -l.vx_backward && std::abs(w.vy) <= l.vy &&
                      std::abs(w.wz) <= l.wz;
    if (n % tps == 0) {
      ++o.samples;
      if (pg.lastSample().fallback) ++o.qp_failures;
      else o.worst_kkt = std::max(o.worst_kkt, kkt(pg.translation().problem(), pg.translation().result()).worstRelative());
    }
  }
  return o;
}

}  // namespace walker::test
