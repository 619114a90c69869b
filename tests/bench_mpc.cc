// One MPC sample of the walker (support FSM, orientation QP, translation QP assembly and
// solve) in steady walking at 0.2 m/s, straight and turning, for N = 16, 32, 64; and, as the floor, one dense
// Cholesky factorisation and solve of the same unconstrained translation Hessian.
// And the whole QP sequence of three shipped sessions (Fig. 3, Fig. 4 fast, Fig. 6), open loop,
// each QP hot-started as the walker does: median and p99 of the translation QP solve, of the
// whole MPC sample, and of a plain Cholesky solve of the same Hessian in the same run; and the
// same sessions with the loop closed (in physics, the MPC starting from the estimated state).
#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app/session.h"
#include "sim/simulation.h"
#include "walker/robot/description_reader.h"
#include "telemetry/timing_stats.h"

#include <Eigen/Cholesky>
#include <benchmark/benchmark.h>

#include "walker/mpc/pattern_generator.h"

namespace {

std::unique_ptr<walker::PatternGenerator> walking(int N, double wz = 0.0) {
  walker::WalkerParams p;
  p.N = N;
  auto pg = std::make_unique<walker::PatternGenerator>(p);
  pg->setCommand({0.2, 0.0, wz});
  for (int n = 0; n < 5000; ++n) pg->tick();  // into steady walking
  return pg;
}

void MpcSample(benchmark::State& st) {
  auto pgp = walking(static_cast<int>(st.range(0)), st.range(1) / 100.0);
  walker::PatternGenerator& pg = *pgp;
  const int tps = pg.params().ticksPerSample();
  int64_t iters = 0, n = 5000;
  for (auto _ : st) {
    // the ticks between samples are interpolation only: run them untimed
    while (n % tps != 0) {
      pg.tick();
      ++n;
    }
    const auto t0 = std::chrono::steady_clock::now();
    pg.tick();
    const auto t1 = std::chrono::steady_clock::now();
    ++n;
    st.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    iters += pg.lastSample().iterations;
  }
  st.counters["qp_iters"] = benchmark::Counter(static_cast<double>(iters), benchmark::Counter::kAvgIterations);
  st.counters["n_vars"] = pg.translation().problem().n();
}
// second argument: the yaw-rate reference in 1/100 rad/s (0: straight, where the orientation
// preview has nothing to turn and is skipped; 20: turning, where it is solved every sample)
BENCHMARK(MpcSample)
    ->ArgNames({"N", "wz_centi"})
    ->Args({16, 0})
    ->Args({16, 20})
    ->Args({32, 0})
    ->Args({32, 20})
    ->Args({64, 0})
    ->Args({64, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

void CholeskyFloor(benchmark::State& st) {
  auto pgp = walking(static_cast<int>(st.range(0)));
  walker::PatternGenerator& pg = *pgp;
  const Eigen::MatrixXd Q = pg.translation().problem().Q;
  const Eigen::VectorXd p = pg.translation().problem().p;
  Eigen::LLT<Eigen::MatrixXd> llt(Q.rows());
  Eigen::VectorXd x(p.size());
  for (auto _ : st) {
    llt.compute(Q);
    x = llt.solve(-p);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(CholeskyFloor)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);

// Each MPC sample's timings of a run, kept per QP index over the runs and pooled.
struct QpTimings {
  telemetry::TimingStats qp, mpc, llt_us, iters;  // pooled: exact below 8192 samples (30 runs of 201 QPs: 6030)
  std::vector<std::vector<double>> by_qp[3];     // per QP index: its timings over the runs (qp, mpc, llt)
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd x;
  // the same QP solved again at once by a second solver from the walker's guess, its caches
  // (and the code) warm from a first solve of it: what the QP itself costs, without the cold
  // caches the physics between two samples leaves (closed loop only: open loop the extra solves
  // would warm the walker's next one)
  telemetry::TimingStats hot;
  std::vector<std::vector<double>> hot_by_qp;
  walker::QpSolver hot_solver;
  walker::QpResult hot_result;

  // false: the second solver found another solution (then it did not time the walker's QP)
  bool addHot(size_t i, const walker::PatternGenerator& pg) {
    const walker::QpProblem& q = pg.translation().problem();
    const std::vector<int>& guess = pg.translation().guess();
    hot_solver.solve(q, guess, hot_result);
    const auto c0 = std::chrono::steady_clock::now();
    hot_solver.solve(q, guess, hot_result);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count();
    hot.add(us);
    if (hot_by_qp.size() <= i) hot_by_qp.emplace_back();
    hot_by_qp[i].push_back(us);
    const walker::QpResult& walker_result = pg.translation().result();
    return hot_result.status != walker::QpStatus::Optimal || walker_result.status != walker::QpStatus::Optimal ||
           (hot_result.x - walker_result.x).cwiseAbs().maxCoeff() <= 1e-8 * (1.0 + walker_result.x.cwiseAbs().maxCoeff());
  }

  // sample i of a run, its whole MPC tick having taken mpc_us
  void add(size_t i, const walker::PatternGenerator& pg, double mpc_us) {
    const walker::QpProblem& q = pg.translation().problem();
    const auto c0 = std::chrono::steady_clock::now();
    llt.compute(q.Q);
    x = llt.solve(-q.p);
    benchmark::DoNotOptimize(x.data());
    const double t[3] = {pg.lastQpMicroseconds(), mpc_us,
                         std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count()};
    qp.add(t[0]);
    mpc.add(t[1]);
    llt_us.add(t[2]);
    iters.add(pg.lastSample().iterations);
    for (int k = 0; k < 3; ++k) {
      if (by_qp[k].size() <= i) by_qp[k].emplace_back();
      by_qp[k][i].push_back(t[k]);
    }
  }

  void report(benchmark::State& st) {
    st.counters["qps"] = static_cast<double>(by_qp[0].size());
    const char* names[3] = {"qp", "mpc", "llt"};
    for (int k = 0; k < 3; ++k) {
      telemetry::TimingStats medians;
      for (std::vector<double>& v : by_qp[k]) {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        medians.add(v[v.size() / 2]);
      }
      const nlohmann::json j = medians.json();
      st.counters[std::string(names[k]) + "_median_us"] = j["median"].get<double>();
      st.counters[std::string(names[k]) + "_p99_us"] = j["p99"].get<double>();
    }
    if (!hot_by_qp.empty()) {
      telemetry::TimingStats medians;
      for (std::vector<double>& v : hot_by_qp) {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        medians.add(v[v.size() / 2]);
      }
      const nlohmann::json j = medians.json();
      st.counters["qp_hot_median_us"] = j["median"].get<double>();
      st.counters["qp_hot_p99_us"] = j["p99"].get<double>();
    }
    for (auto [name, stats] : {std::pair{"qp_pooled", &qp}, {"mpc_pooled", &mpc}, {"llt_pooled", &llt_us}, {"iters", &iters}}) {
      const nlohmann::json j = stats->json();
      const std::string unit = std::string(name) == "iters" ? "" : "_us";
      st.counters[std::string(name) + "_median" + unit] = j["median"].get<double>();
      st.counters[std::string(name) + "_p99" + unit] = j["p99"].get<double>();
    }
  }
};

walksim::Session shipped(const char* session) {
  return walksim::loadSession(std::string(WALKSIM_SOURCE_DIR) + "/assets/sessions/" + session + ".yaml");
}

// Two summaries of the same timings. Per QP (the measure, robust to a loaded
// machine): each QP of the session timed in every run, its median over the runs, then the
// median and p99 of those medians over the session's QPs. Pooled: every solve of every run in
// one distribution, the machine's own jitter (interrupts, another process) included.
void SessionQps(benchmark::State& st, const char* session) {
  const walksim::Session s = shipped(session);
  const walker::WalkerParams p;
  QpTimings timings;
  for (auto _ : st) {
    walker::PatternGenerator pg(p);
    walksim::SessionPlayer player(s, p.control_dt);
    const int64_t ticks = std::llround(s.duration / p.control_dt);
    const int tps = p.ticksPerSample();
    size_t i = 0;
    for (int64_t n = 0; n <= ticks; ++n) {
      pg.setCommand(player.commandAt(n * p.control_dt));
      const auto t0 = std::chrono::steady_clock::now();
      pg.tick();
      const auto t1 = std::chrono::steady_clock::now();
      if (n % tps != 0) continue;
      timings.add(i++, pg, std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  timings.report(st);
}
BENCHMARK_CAPTURE(SessionQps, fig3, "paper-fig3")->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SessionQps, fig4_fast, "paper-fig4-fast")->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SessionQps, fig6, "paper-fig6-turn-in-place")->Iterations(30)->Unit(benchmark::kMillisecond);

// The same sessions with the loop closed: our humanoid in physics on its own state estimate,
// the MPC starting each sample from the estimated CoM (--state estimated --com-feedback) beyond
// a 1 cm band (com_feedback_band; at its default 10 cm no unpushed session ever moves the plan),
// so that the QPs are those of a plan that the robot's state moves. The physics runs untimed
// between the samples; the counters are SessionQps's, and qp_hot_*: each QP solved again hot.
void ClosedLoopSessionQps(benchmark::State& st, const char* session) {
  const walksim::Session s = shipped(session);
  static const walksim::RobotDescription robot = walksim::loadRobot(walksim::defaultRobotPath());
  walker::WalkerParams p;
  walksim::adaptToRobot(robot, p, {});
  p.com_feedback_band = 0.01;
  walker::validate(p);
  walksim::SimulationOptions o;
  o.state = walksim::StateSource::Estimated;
  o.control.com_feedback = true;
  QpTimings timings;
  for (auto _ : st) {
    walksim::Simulation sim(&robot, p, o);
    walksim::SessionPlayer player(s, p.control_dt);
    const int64_t ticks = std::llround(s.duration / p.control_dt);
    size_t i = 0;
    for (int64_t n = 0; n <= ticks && !sim.fallen(); ++n) {
      const walksim::Tick& t = sim.step(player.commandAt(sim.nextTime()));
      if (!t.sample) continue;
      timings.add(i, sim.walker(), t.times.walker);
      if (!timings.addHot(i++, sim.walker())) st.SkipWithError("the hot re-solve found another solution");
    }
    if (sim.fallen()) st.SkipWithError("the robot fell");
  }
  timings.report(st);
}
BENCHMARK_CAPTURE(ClosedLoopSessionQps, fig3, "paper-fig3")->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ClosedLoopSessionQps, fig4_fast, "paper-fig4-fast")->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ClosedLoopSessionQps, fig6, "paper-fig6-turn-in-place")->Iterations(5)->Unit(benchmark::kMillisecond);

void InterpolationTick(benchmark::State& st) {
  auto pgp = walking(16);
  walker::PatternGenerator& pg = *pgp;
  const int tps = pg.params().ticksPerSample();
  int64_t n = 5000;
  for (auto _ : st) {
    if (n % tps == 0) {  // skip the MPC ticks: this measures the 1 kHz interpolation alone
      st.PauseTiming();
      pg.tick();
      ++n;
      st.ResumeTiming();
    }
    benchmark::DoNotOptimize(pg.tick());
    ++n;
  }
}
BENCHMARK(InterpolationTick)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
