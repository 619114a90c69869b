// The sinks of the loop, each fed ticks from a test: the trace's rows fall on the trace ticks
// and on the last one, the summary's statistics are those of the ticks it was given, the plots
// are written, the progress line says nothing for a short run.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include "telemetry/png.h"

#include "walker/robot/description_reader.h"
#include "telemetry/footsteps_sink.h"
#include "telemetry/plot_sink.h"
#include "telemetry/progress_line.h"
#include "telemetry/run_summary.h"
#include "telemetry/sinks.h"
#include "telemetry/trace_sink.h"

namespace telemetry {
namespace {

std::filesystem::path tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("walksim-sinks-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}

// Steps an open-loop simulation `ticks` times, handing each tick to the sink, then ends.
void feed(walksim::Simulation& sim, walksim::Sink& sink, int ticks) {
  for (int n = 0; n < ticks; ++n) sink.onTick(sim, sim.step({0.2, 0.0, 0.0}));
  sink.onEnd(sim);
}

TEST(TraceSink, RowsOnTheTraceTicksAndTheLastOneOnce) {
  const auto dir = tempDir("trace");
  for (const int ticks : {13, 11}) {  // the last tick (12, 10) between trace ticks, and on one
    walksim::Simulation sim(nullptr, walker::WalkerParams{});
    {
      TraceSink trace((dir / "trace.csv").string(), sim, 5);
      feed(sim, trace, ticks);
    }
    const auto rows = readCsv(dir / "trace.csv");
    ASSERT_EQ(rows[0], TraceSink::columns(sim));
    // the walker's columns, the next two previewed steps, the command as the MPC took it, and
    // whether it is short of it on average
    EXPECT_EQ(rows[0].size(), 31u + 8u + 3u + 2u);
    EXPECT_EQ(rows[0][31], "next1_foot");
    EXPECT_EQ(rows[0][39], "walk_vx");
    EXPECT_EQ(rows[0][42], "short_vx");
    std::vector<double> t;
    for (size_t k = 1; k < rows.size(); ++k) {
      ASSERT_EQ(rows[k].size(), rows[0].size());
      t.push_back(std::stod(rows[k][0]));
    }
    const std::vector<double> expected =
        ticks == 13 ? std::vector<double>{0.0, 0.005, 0.010, 0.012} : std::vector<double>{0.0, 0.005, 0.010};
    ASSERT_EQ(t.size(), expected.size());
    for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], expected[k], 1e-12);
    EXPECT_EQ(rows[1][1], "double");
    EXPECT_EQ(rows.back()[2], "0.20000000000000001");  // ref_vx, %.17g
  }
}

TEST(TraceSink, InPhysicsTheMeasuredColumnsAndEveryJointFollow) {
  const walksim::RobotDescription robot = walksim::loadRobot(walksim::defaultRobotPath());
  walker::WalkerParams p;
  walksim::adaptToRobot(robot, p, {});
  walksim::Simulation sim(&robot, p);
  const auto c = TraceSink::columns(sim);
  // walker 31, measured 29, joints, preview 8, walking 3 + 2, estimated 19
  EXPECT_EQ(c.size(), 31u + 29u + static_cast<size_t>(robot.model.nq()) + 8u + 3u + 2u + 19u);
  EXPECT_EQ(c[31], "meas_com_x");
  EXPECT_EQ(c[c.size() - 33], "q_" + robot.model.qJoint(robot.model.nq() - 1).name);
  EXPECT_EQ(c[c.size() - 25], "next2_yaw");
  EXPECT_EQ(c[c.size() - 22], "walk_wz");
  EXPECT_EQ(c[c.size() - 20], "short_vy");
  EXPECT_EQ(c[c.size() - 19], "est_com_x");
  EXPECT_EQ(c[c.size() - 7], "mpc_com_correction");
  EXPECT_EQ(c[c.size() - 4], "ik_com_dz");
  EXPECT_EQ(c.back(), "est_push_z");
  const auto dir = tempDir("trace-physics");
  {
    TraceSink trace((dir / "trace.csv").string(), sim, 1);
    FootstepsSink steps((dir / "footsteps.csv").string(), sim);
    for (int n = 0; n < 3; ++n) {
      const walksim::Tick& tick = sim.step({});
      trace.onTick(sim, tick);
      steps.onTick(sim, tick);
    }
    trace.onEnd(sim);
    steps.onEnd(sim);
  }
  const auto rows = readCsv(dir / "trace.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[3].size(), c.size());
  EXPECT_EQ(std::stod(rows[3][31]), sim.measured().com.x());  // %.17g reads back exactly
  const auto steps = readCsv(dir / "footsteps.csv");
  ASSERT_EQ(steps.size(), 3u);  // header, the two initial stances
  EXPECT_EQ(steps[0].back(), "est_yaw");
  EXPECT_EQ(steps[1][1], "left");
  EXPECT_EQ(steps[1][2], "");  // no lift-off
  EXPECT_EQ(std::stod(steps[2][7]), sim.landings()[1].x());
  EXPECT_EQ(std::stod(steps[2][10]), sim.estimatedLandings()[1].x());
}

TEST(TraceSink, AnUnwritablePathIsAnErrorNamingIt) {
  walksim::Simulation sim(nullptr, walker::WalkerParams{});
  try {
    TraceSink trace("/nonexistent-dir/trace.csv", sim, 1);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/trace.csv"), std::string::npos);
  }
}

TEST(RunSummary, ItsStatisticsAreThoseOfTheTicksItWasGiven) {
  const auto dir = tempDir("summary");
  walksim::Simulation sim(nullptr, walker::WalkerParams{});
  RunSummary summary((dir / "run.json").string(), {{"session", {{"name", "synthetic"}}}}, RunSummary::Clock::now());
  Sinks sinks(summary);
  // 250 ticks of the real loop (samples at 0, 100, 200), with made-up timings
  for (int n = 0; n < 250; ++n) {
    walksim::Tick tick = sim.step({});
    tick.times.walker = 0.1 * n;  // 0 .. 24.9 us
    tick.times.qp = 100.0 + n / 100;
    tick.cop_outside = n == 7 ? 0.003 : -0.01;
    summary.addSinkTime(2.0);
    summary.onTick(sim, tick);
  }
  summary.onEnd(sim);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "run.json"));
  EXPECT_EQ(j["session"]["name"], "synthetic");  // the driver's head is kept
  EXPECT_EQ(j["mode"], "open_loop");
  const auto& s = j["summary"];
  EXPECT_EQ(s["qp"]["solves"], 3);  // samples at ticks 0, 10, 20
  EXPECT_EQ(s["qp"]["solve_us"]["max"], 102.0);
  EXPECT_EQ(s["qp"]["solve_us"]["median"], 101.0);
  EXPECT_NEAR(s["mpc_step_us"]["median"].get<double>(), 10.0, 1e-12);
  EXPECT_NEAR(s["tick_us"]["mpc"]["mean"].get<double>(), 12.45, 1e-9);
  EXPECT_NEAR(s["tick_us"]["mpc"]["max"].get<double>(), 24.9, 1e-12);
  EXPECT_EQ(s["tick_us"]["telemetry"]["mean"], 2.0);
  EXPECT_NEAR(s["tick_us"]["total_mean"].get<double>(), 14.45, 1e-9);
  EXPECT_EQ(s["max_cop_violation_m"], 0.003);
  EXPECT_NEAR(s["sim_time_s"].get<double>(), 0.249, 1e-12);
  EXPECT_FALSE(s.contains("fallen"));  // physics only
  EXPECT_EQ(j["walker_events"].size(), 0u);
  EXPECT_EQ(j["cop_polygon"]["left"].size(), 4u);
}

TEST(Sinks, TheSummaryTimesTheOtherSinksOnEveryTickAndEndsLast) {
  struct Recorder : walksim::Sink {
    std::vector<int64_t> ticks;
    bool ended = false;
    void onTick(const walksim::Simulation&, const walksim::Tick& t) override {
      ticks.push_back(t.n);
      std::this_thread::sleep_for(std::chrono::microseconds(300));  // a sink's time the summary must count
    }
    void onEnd(const walksim::Simulation&) override { ended = true; }
  };
  const auto dir = tempDir("fanout");
  walksim::Simulation sim(nullptr, walker::WalkerParams{});
  RunSummary summary((dir / "run.json").string(), nlohmann::json::object(), RunSummary::Clock::now());
  Sinks sinks(summary);
  Recorder a, b;
  sinks.add(a);
  sinks.add(b);
  for (int n = 0; n < 7; ++n) sinks.onTick(sim, sim.step({}));
  EXPECT_FALSE(std::filesystem::exists(dir / "run.json"));
  sinks.onEnd(sim);
  EXPECT_EQ(a.ticks, (std::vector<int64_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(b.ticks, a.ticks);
  EXPECT_TRUE(a.ended && b.ended);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "run.json"));
  // two sinks of at least 300 us a tick: the telemetry's time is theirs (a lower bound only)
  EXPECT_GE(j["summary"]["tick_us"]["telemetry"]["mean"].get<double>(), 600.0);
  EXPECT_EQ(j["summary"]["qp"]["solves"], 1);
}

TEST(PlotSink, WritesTheThreeFigures) {
  const auto dir = tempDir("plots");
  walksim::Simulation sim(nullptr, walker::WalkerParams{});
  PlotSink plots(dir.string(), "synthetic", 5);
  feed(sim, plots, 1200);
  for (const char* f : {"topview.png", "velocity.png", "orientation.png"}) {
    const cv::Mat img = telemetry::readPng((dir / f).string());
    ASSERT_FALSE(img.empty()) << f;
    EXPECT_EQ(img.cols, 1200) << f;
  }
  EXPECT_EQ(telemetry::readPng((dir / "velocity.png").string()).rows, 500);
}

TEST(ProgressLine, SaysWhereTheRunIsAndNothingForAShortRun) {
  char buf[160];
  ProgressLine::format(buf, sizeof buf, 12.3, 20.0, 2.0, 14);
  EXPECT_STREQ(buf, "walksim: t 12.3 / 20.0 s ( 62%), 6.2x real time, 14 steps");
  ProgressLine::format(buf, sizeof buf, 5.0, 0.0, 1.0, 3);  // no known duration (a live session)
  EXPECT_STREQ(buf, "walksim: t 5.0 s, 5.0x real time, 3 steps");
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    walksim::Simulation sim(nullptr, walker::WalkerParams{});
    ProgressLine line(20.0, f);
    feed(sim, line, 200);  // well under a second of wall time
  }
  EXPECT_EQ(std::ftell(f), 0L);
  EXPECT_FALSE(ProgressLine::isTerminal(f));
  std::fclose(f);
}

}  // namespace
}  // namespace telemetry
