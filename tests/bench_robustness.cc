// The random-teleop property test at scale: 10,000 sessions of 20 s (a new command every
// 50 ms, 200 ms, 1 s or 3 s, vx and vy in [-1, 1] m/s, wz in [-1.5, 1.5] rad/s), open loop.
// Counters: sessions with a divergence (non-finite, or the plan's CoM past 1 m/s), with a QP
// failure, the worst planned CoP outside the sole [m] and the worst CoM speed [m/s]. All of
// the first two must be 0. (`bench_robustness --benchmark_filter=/100$` for a quick look.)
// And in physics: sessions of 30 s of the same commands (a new one every 50 ms) with the
// humanoid walking in Bullet; counters: falls, QP failures, divergences.
#include <cmath>
#include <cstdio>

#include <benchmark/benchmark.h>

#include "app/robot_description.h"
#include "sim/simulation.h"
#include "tests/random_teleop.h"

namespace {

void RandomTeleop(benchmark::State& st) {
  const int sessions = static_cast<int>(st.range(0));
  const double holds[] = {0.05, 0.2, 1.0, 3.0};
  int diverged = 0, failed = 0;
  double cop = 0, speed = 0;
  for (auto _ : st) {
    for (int k = 1; k <= sessions; ++k) {
      walker::test::RandomTeleop s;
      s.seed = static_cast<uint64_t>(100000 + k);  // not the property test's seeds
      s.hold = holds[s.seed % 4];
      const walker::test::Outcome o = walker::test::drive(s);
      diverged += o.nonfinite > 0 || o.max_com_speed >= 1.0;
      failed += o.qp_failures > 0;
      cop = std::max(cop, o.max_cop_outside);
      speed = std::max(speed, o.max_com_speed);
    }
  }
  st.counters["sessions"] = sessions;
  st.counters["diverged"] = diverged;
  st.counters["qp_failed"] = failed;
  st.counters["worst_cop_outside_m"] = cop;
  st.counters["worst_com_speed"] = speed;
}
BENCHMARK(RandomTeleop)->Arg(100)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond);

void PhysicsRandomTeleop(benchmark::State& st) {
  const int sessions = static_cast<int>(st.range(0));
  const walksim::RobotDescription robot = walksim::loadRobot(walksim::defaultRobotPath());
  walker::WalkerParams p;
  walksim::adaptToRobot(robot, p, {});
  int falls = 0, failed = 0, diverged = 0;
  double sim_s = 0;
  for (auto _ : st) {
    for (int k = 1; k <= sessions; ++k) {
      walker::test::RandomTeleop s;
      s.seed = static_cast<uint64_t>(k);
      s.duration = 30.0;
      walksim::Simulation sim(&robot, p);
      bool qp_failed = false;
      const int64_t ticks = std::llround(s.duration / p.control_dt);
      for (int64_t n = 0; n <= ticks && !sim.fallen() && !sim.diverged(); ++n) {
        const walksim::Tick& t = sim.step(s.at(n, p.control_dt));
        qp_failed = qp_failed || (t.sample && sim.walker().lastSample().fallback);
      }
      falls += sim.fallen();
      diverged += sim.diverged();
      failed += qp_failed;
      sim_s += sim.last().t;
      if (sim.fallen()) std::fprintf(stderr, "physics session %d fell at %.2f s\n", k, sim.fallTime());
    }
  }
  st.counters["sessions"] = sessions;
  st.counters["falls"] = falls;
  st.counters["qp_failed"] = failed;
  st.counters["diverged"] = diverged;
  st.counters["simulated_s"] = sim_s;
}
BENCHMARK(PhysicsRandomTeleop)->Arg(10)->Arg(100)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
