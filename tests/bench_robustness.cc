// The random-teleop property test at scale: 10,000 sessions of 20 s (a new command every
// 50 ms, 200 ms, 1 s or 3 s, vx and vy in [-1, 1] m/s, wz in [-1.5, 1.5] rad/s), open loop.
// Counters: sessions with a divergence (non-finite, or the plan's CoM past 1 m/s), with a QP
// failure, the worst planned CoP outside the sole [m] and the worst CoM speed [m/s]. All of
// the first two must be 0. (`bench_robustness --benchmark_filter=/100$` for a quick look.)
// And in physics: sessions of 30 s of the same commands (a new one every 50 ms) with the
// humanoid walking in Bullet (counters: falls, QP failures, divergences; seeds 1-100, or
// `--benchmark_filter='PhysicsRandomTeleop/50/1/'` and `/50/51/` for its halves); and a simulated hour
// of feasible teleop in physics, its memory sampled every simulated minute.
#include <cmath>
#include <cstdio>

#include <unistd.h>

#include <benchmark/benchmark.h>

#include "walker/robot/description_reader.h"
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
  const int first = static_cast<int>(st.range(1));
  int falls = 0, failed = 0, diverged = 0;
  double sim_s = 0;
  for (auto _ : st) {
    for (int k = first; k < first + sessions; ++k) {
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
// sessions, first seed: the 100, or its halves to run side by side on two cores
BENCHMARK(PhysicsRandomTeleop)->Args({10, 1})->Args({100, 1})->Args({50, 1})->Args({50, 51})->Iterations(1)->Unit(benchmark::kSecond);

// The resident set size now [MB] (not the high-water mark).
double rssMb() {
  long pages = 0, resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1048576.0);
}

// A simulated hour in physics of feasible random teleop (a new command every 2 s within
// 0.25 m/s forward or back, 0.1 m/s sideways, 0.3 rad/s), the loop as `walksim run` drives it
// but without outputs: memory is sampled every simulated minute. Counters: falls, the RSS after
// the first minute and its growth to the end [MB].
void PhysicsHour(benchmark::State& st) {
  const walksim::RobotDescription robot = walksim::loadRobot(walksim::defaultRobotPath());
  walker::WalkerParams p;
  walksim::adaptToRobot(robot, p, {});
  double first = 0, last = 0, most = 0;
  bool fell = false;
  for (auto _ : st) {
    walker::test::RandomTeleop s;
    s.seed = 7;
    s.hold = 2.0;
    s.duration = 3600.0;
    s.max_vx = 0.25;
    s.max_vy = 0.1;
    s.max_wz = 0.3;
    walksim::Simulation sim(&robot, p);
    const int64_t ticks = std::llround(s.duration / p.control_dt), minute = std::llround(60.0 / p.control_dt);
    for (int64_t n = 0; n <= ticks && !sim.fallen(); ++n) {
      sim.step(s.at(n, p.control_dt));
      if (n % minute == 0 && n > 0) {
        last = rssMb();
        if (n == minute) first = last;
        most = std::max(most, last);
      }
    }
    fell = sim.fallen();
    if (fell) std::fprintf(stderr, "the hour fell at %.2f s\n", sim.fallTime());
  }
  st.counters["fell"] = fell;
  st.counters["rss_after_1min_mb"] = first;
  st.counters["rss_growth_mb"] = most - first;
  st.counters["rss_end_mb"] = last;
}
BENCHMARK(PhysicsHour)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
