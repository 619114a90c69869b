// walksim sweep and plot-sweep: the spec's runs and their inputs, a local sweep whose runs are
// byte-identical to the same runs made alone, an interrupted sweep resumed without re-running
// a finished run, tasks merged by --collect, and the heat map's cells.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include "telemetry/png.h"
#include <yaml-cpp/yaml.h>

#include "app/plot_sweep.h"
#include "app/sweep.h"
#include "app/sweep_spec.h"
#include "telemetry/trace_reader.h"
#include "tests/cli_helpers.h"

extern char** environ;

namespace {
namespace fs = std::filesystem;
using walksim::parseSweepSpec;
using walksim::SweepError;
using walksim_test::kBin;
using walksim_test::kSrc;

const std::string kSmall = kSrc + "/tests/assets/sweep-small.yaml";
const std::string kFig4 = kSrc + "/assets/sessions/paper-fig4-slow.yaml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// parseSweepSpec's error for this text, "" when it parses.
std::string specError(const std::string& text) {
  try {
    parseSweepSpec(text, kSrc + "/tests/assets/spec.yaml");
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, BadSpecsAreRefusedNamingTheLineAndTheField) {
  const std::string head = "session: ../../assets/sessions/paper-fig4-slow.yaml\n";
  const std::string file = kSrc + "/tests/assets/spec.yaml:";
  struct Case {
    std::string text, where, what;
  } cases[] = {
      {head + "axes:\n  - {name: walker.alpha, values: [1]}\nspeed: 3\n", "4:", "unknown key 'speed'"},
      {head + "axes:\n  - {name: alpha, values: [1]}\n", "3:", "expected walker.<parameter>"},
      {head + "axes:\n  - {name: push.strength, values: [1]}\n", "3:", "push.impulse"},
      {head + "axes:\n  - {name: walker.alpha, values: [1], from: 0, to: 1}\n", "3:", "not both"},
      {head + "axes:\n  - {name: walker.alpha, from: 0, to: 1}\n", "3:", "random samples"},
      {head + "axes:\n  - {name: walker.alpha, from: 1, to: 0, step: 0.1}\n", "3:", "at least from"},
      {head + "axes:\n  - {name: walker.alpha, values: [\"1,2\"]}\n", "3:", "without commas"},
      {head + "axes:\n  - {name: push.impulse, values: [1]}\n", "1:", "push.time"},
      {head + "physics: false\npush: {time: 1}\naxes:\n  - {name: push.impulse, values: [1]}\n", "1:", "physics only"},
      {head + "axes:\n  - {name: walker.alpha, values: [1]}\n  - {name: walker.alpha, values: [2]}\n", "4:", "twice"},
      {"axes:\n  - {name: walker.alpha, values: [1]}\n", "1:", "missing 'session'"},
      {head + "session2: x\n", "2:", "unknown key"},
      {"session: nowhere.yaml\naxes: []\n", "1:", "no file"},
      // the cap: 1000 x 1000 runs, or a million samples
      {head + "axes:\n  - {name: walker.alpha, from: 1, to: 1000, step: 1}\n  - {name: walker.beta, from: 1, to: 1000, step: 1}\n",
       "4:", "more than 100000 runs in the grid"},
      {head + "sample: {count: 1000000}\naxes:\n  - {name: walker.alpha, from: 1, to: 2}\n", "2:", "expected 1 to 100000"},
      // a robot open loop changes nothing
      {head + "physics: false\naxes:\n  - {name: robot.servos.kp_leg, values: [1]}\n", "4:", "the robot acts in physics only"},
      {head + "physics: false\nrobot: ../../assets/robots/walksim_humanoid.yaml\naxes:\n  - {name: walker.alpha, values: [1]}\n",
       "3:", "the robot acts in physics only"},
      {head + "physics: false\nfixed: {robot.servos.kp_leg: 1}\naxes:\n  - {name: walker.alpha, values: [1]}\n", "3:",
       "fixed robot.servos.kp_leg: the robot acts in physics only"},
      {head + "physics: false\nstate: truth\naxes:\n  - {name: walker.alpha, values: [1]}\n", "3:",
       "state: the robot's state acts in physics only"},
  };
  for (const auto& c : cases) {
    const std::string e = specError(c.text);
    EXPECT_NE(e.find(file + c.where), std::string::npos) << c.text << " -> " << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << c.text << " -> " << e;
  }
}

TEST(SweepSpec, TheGridHasEveryCombinationTheLastAxisFastest) {
  const auto s = parseSweepSpec("session: " + kFig4 +
                                    "\naxes:\n  - {name: walker.alpha, values: [1, 2, 3]}\n"
                                    "  - {name: walker.beta, from: 0, to: 0.3, step: 0.1}\n",
                                "/tmp/spec.yaml");
  const auto runs = walksim::sweepRuns(s);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].id, "0000");
  EXPECT_EQ(runs[11].id, "0011");
  EXPECT_EQ(runs[1].values, (std::vector<std::string>{"1", "0.1"}));
  EXPECT_EQ(runs[4].values, (std::vector<std::string>{"2", "0"}));
  EXPECT_EQ(runs[11].values, (std::vector<std::string>{"3", "0.3"}));  // the range's end, despite rounding
  std::set<std::vector<std::string>> distinct;
  for (const auto& r : runs) distinct.insert(r.values);
  EXPECT_EQ(distinct.size(), 12u);
}

TEST(SweepSpec, RandomSamplesAreSeededAndWithinTheAxes) {
  auto spec = [](int seed) {
    return parseSweepSpec("session: " + kFig4 + "\nsample: {count: 200, seed: " + std::to_string(seed) +
                              "}\naxes:\n  - {name: walker.alpha, values: [1, 2, 3]}\n"
                              "  - {name: walker.beta, from: 0.5, to: 1.5}\n",
                          "/tmp/spec.yaml");
  };
  const auto a = walksim::sweepRuns(spec(7)), b = walksim::sweepRuns(spec(7)), c = walksim::sweepRuns(spec(8));
  ASSERT_EQ(a.size(), 200u);
  std::set<std::string> picked;
  double lo = 9, hi = -9;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values);
    picked.insert(a[i].values[0]);
    const double v = std::stod(a[i].values[1]);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_EQ(picked, (std::set<std::string>{"1", "2", "3"}));
  EXPECT_GE(lo, 0.5);
  EXPECT_LE(hi, 1.5);
  EXPECT_LT(lo, 0.55);  // 200 uniform samples cover the range
  EXPECT_GT(hi, 1.45);
  int same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += a[i].values == c[i].values;
  EXPECT_LT(same, 10);
}

TEST(SweepSpec, EachKindOfAxisLandsInTheRunsInputs) {
  const auto s = parseSweepSpec("session: " + kFig4 +
                                    "\npush: {step: 3, duration: 0.1}\n"
                                    "axes:\n  - {name: walker.alpha, values: [2.5]}\n"
                                    "  - {name: robot.servo.kp_leg, values: [12000]}\n"
                                    "  - {name: session.events.0.set.vx, values: [0.15]}\n"
                                    "  - {name: push.impulse, values: [5]}\n"
                                    "  - {name: push.direction, values: [90]}\n"
                                    "  - {name: push.phase, values: [0, 1]}\n",
                                "/tmp/spec.yaml");
  const auto runs = walksim::sweepRuns(s);
  ASSERT_EQ(runs.size(), 2u);
  const std::vector<std::pair<double, double>> times = {{-1, 0}, {-1, 0}, {0.4, 1.1}, {1.2, 1.9}};
  const auto f0 = walksim::runFiles(s, runs[0], &times), f1 = walksim::runFiles(s, runs[1], &times);
  EXPECT_DOUBLE_EQ(YAML::Load(f0.config_yaml)["alpha"].as<double>(), 2.5);
  const YAML::Node robot = YAML::Load(f0.robot_yaml);
  EXPECT_DOUBLE_EQ(robot["servo"]["kp_leg"].as<double>(), 12000);
  EXPECT_TRUE(fs::path(robot["urdf"].as<std::string>()).is_absolute());
  EXPECT_TRUE(fs::exists(robot["urdf"].as<std::string>()));
  const YAML::Node session = YAML::Load(f0.session_yaml);
  EXPECT_DOUBLE_EQ(session["events"][0]["set"]["vx"].as<double>(), 0.15);
  const YAML::Node push = session["events"][1]["push"];
  EXPECT_EQ(push["force"][0].as<double>(), 0.0);  // 90 degrees: to the left, exactly
  EXPECT_DOUBLE_EQ(push["force"][1].as<double>(), 50.0);  // 5 N s over 0.1 s
  EXPECT_DOUBLE_EQ(push["duration"].as<double>(), 0.1);
  // phase 0 starts at footstep 3's lift-off, phase 1 ends at its touch-down
  EXPECT_NEAR(*f0.push_time, 1.2, 1e-12);
  EXPECT_NEAR(*f1.push_time, 1.8, 1e-12);
  EXPECT_NEAR(YAML::Load(f1.session_yaml)["events"][1]["t"].as<double>(), 1.8, 1e-12);
  // a field that is not there, a list index past its end
  auto fails = [&](const std::string& axis) {
    const auto bad = parseSweepSpec("session: " + kFig4 + "\naxes:\n  - {name: " + axis + ", values: [1]}\n", "/tmp/spec.yaml");
    try {
      walksim::runFiles(bad, walksim::sweepRuns(bad)[0]);
    } catch (const SweepError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(fails("session.events.4.set.vx").find("events has 1 entries, no 4"), std::string::npos);
  EXPECT_NE(fails("robot.servos.kp_leg").find("no field servos"), std::string::npos);
  EXPECT_NE(fails("robot.feet").find("a map or list"), std::string::npos);
}

TEST(Sweep, ABadValueIsRefusedBeforeAnyRunNamingTheRunAndTheAxis) {
  const auto dir = walksim_test::tempDir("sweep-bad");
  write(dir / "spec.yaml", "session: " + kFig4 + "\nphysics: false\naxes:\n  - {name: walker.alpha, values: [1, -1]}\n");
  const auto [rc, err] = walksim_test::runCapturing("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find("run 0001 (walker.alpha = -1)"), std::string::npos) << err;
  EXPECT_NE(err.find("alpha"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
  EXPECT_EQ(walksim_test::run("sweep"), 2);  // no spec
  EXPECT_EQ(walksim_test::run("sweep " + kSmall + " --task 1"), 2);  // --task without --of
}

// results.csv as rows of fields, by id.
std::map<std::string, std::vector<std::string>> results(const fs::path& csv) {
  const auto t = telemetry::CsvTable::load(csv.string());
  std::map<std::string, std::vector<std::string>> rows;
  for (size_t r = 0; r < t.rows(); ++r) {
    std::vector<std::string> f;
    for (size_t c = 0; c < t.header().size(); ++c) f.push_back(t.text(r, c));
    EXPECT_TRUE(rows.emplace(f[0], f).second) << "run " << f[0] << " twice in " << csv;
  }
  return rows;
}

// A results row without its timings (realtime_factor, wall_time_s: never the same twice).
std::vector<std::string> untimed(std::vector<std::string> row) {
  row.resize(row.size() - 2);
  return row;
}

TEST(Sweep, ALocalSweepRunsEveryRunAsItWouldRunAlone) {
  const auto dir = walksim_test::tempDir("sweep-local");
  const auto [rc, err] = walksim_test::runCapturing("sweep " + kSmall + " --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(rc, 0) << err;
  const auto rows = results(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 6u);
  const auto t = telemetry::CsvTable::load((dir / "out" / "results.csv").string());
  const std::vector<std::string> head = {"id", "session.events.0.set.vx", "push.direction", "push_time_s", "exit_code",
                                         "fallen", "fall_time_s", "steps", "landing_error_max_m", "cop_outside_max_m",
                                         "speed_error_m_s", "qp_failures", "realtime_factor", "wall_time_s"};
  EXPECT_EQ(t.header(), head);
  std::set<std::pair<std::string, std::string>> cells;
  for (const auto& [id, f] : rows) {
    cells.insert({f[1], f[2]});
    EXPECT_EQ(f[3], "1.5");  // footstep 3: 1.2 to 1.9 s, a 0.1 s push in its middle
    EXPECT_EQ(f[4], "0");
    EXPECT_EQ(f[5], "0");
    EXPECT_EQ(f[6], "");  // no fall
    EXPECT_EQ(f[7], "3");
    for (int c : {8, 9, 10, 12, 13}) EXPECT_FALSE(f[c].empty()) << head[c] << " of run " << id;
    EXPECT_LT(std::stod(f[8]), 0.01) << "landing error of run " << id;
    EXPECT_EQ(f[11], "0");
  }
  EXPECT_EQ(cells.size(), 6u);  // every cell of the grid, once
  // the faster the walk, the larger the CoM's lag behind a reference that starts at once
  EXPECT_LT(std::stod(rows.at("0000")[10]), std::stod(rows.at("0004")[10]));
  // each run, made alone with the command its folder keeps, gives the same bytes
  for (const auto& [id, f] : rows) {
    const fs::path run = dir / "out" / "runs" / id, alone = dir / ("alone-" + id);
    std::string cmd = slurp(run / "command.sh");
    const std::string from = "'" + run.string() + "'";
    ASSERT_NE(cmd.find(from), std::string::npos) << cmd;
    cmd.replace(cmd.find(from), from.size(), "'" + alone.string() + "'");
    write(dir / "alone.sh", cmd);
    ASSERT_EQ(std::system(("sh " + (dir / "alone.sh").string() + " > /dev/null").c_str()), 0);
    EXPECT_EQ(slurp(alone / "trace.csv"), slurp(run / "trace.csv")) << "run " << id;
    EXPECT_EQ(slurp(alone / "footsteps.csv"), slurp(run / "footsteps.csv")) << "run " << id;
  }
  // --resume into a folder that holds no sweep: refused, nothing run there
  const fs::path empty = dir / "not-a-sweep";
  fs::create_directories(empty);
  const auto [rc0, err0] = walksim_test::runCapturing("sweep " + kSmall + " --resume --out " + empty.string());
  EXPECT_EQ(rc0, 2);
  EXPECT_NE(err0.find("--resume: " + empty.string() + " holds no sweep to go on with"), std::string::npos) << err0;
  EXPECT_TRUE(fs::is_empty(empty));
  // a bad number of jobs, said plainly
  const auto [rc1, err1] = walksim_test::runCapturing("sweep " + kSmall + " --jobs -1 --out " + empty.string());
  EXPECT_EQ(rc1, 2);
  EXPECT_NE(err1.find("walksim: --jobs: expected a whole number of at least 1, got -1"), std::string::npos) << err1;
  // the same folder again: refused unless resumed, and then there is nothing left to run
  EXPECT_EQ(walksim_test::run("sweep " + kSmall + " --out " + (dir / "out").string()), 2);
  const auto [rc2, err2] = walksim_test::runCapturing("sweep " + kSmall + " --resume --out " + (dir / "out").string());
  EXPECT_EQ(rc2, 0);
  EXPECT_NE(err2.find("6 of 6 runs finished already"), std::string::npos) << err2;
  EXPECT_EQ(results(dir / "out" / "results.csv"), rows);
}

TEST(Sweep, AnInterruptedSweepResumesWithoutRepeatingAFinishedRun) {
  const auto dir = walksim_test::tempDir("sweep-resume");
  const fs::path out = dir / "out", csv = out / "results.csv";
  const std::vector<std::string> args = {kBin, "sweep", kSmall, "--jobs", "2", "--quiet", "--out", out.string()};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, kBin.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  // SIGINT once the first two runs are in results.csv
  for (int k = 0; k < 600; ++k) {
    if (fs::exists(csv) && results(csv).size() >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto before = results(csv);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 6u) << "every run finished before the interruption: nothing left to resume";
  std::map<std::string, fs::file_time_type> stamp;
  for (const auto& [id, f] : before) stamp[id] = fs::last_write_time(out / "runs" / id / "trace.csv");

  const auto [rc, err] = walksim_test::runCapturing("sweep " + kSmall + " --jobs 2 --resume --out " + out.string());
  ASSERT_EQ(rc, 0) << err;
  EXPECT_NE(err.find(std::to_string(before.size()) + " of 6 runs finished already"), std::string::npos) << err;
  const auto after = results(csv);
  EXPECT_EQ(after.size(), 6u);
  for (const auto& [id, f] : before) {
    EXPECT_EQ(after.at(id), f) << "run " << id << " changed";
    EXPECT_EQ(fs::last_write_time(out / "runs" / id / "trace.csv"), stamp[id]) << "run " << id << " ran again";
  }
  // and the runs of the resumed sweep are those of an uninterrupted one
  const auto [rc2, err2] = walksim_test::runCapturing("sweep " + kSmall + " --jobs 2 --out " + (dir / "whole").string());
  ASSERT_EQ(rc2, 0) << err2;
  const auto whole = results(dir / "whole" / "results.csv");
  for (const auto& [id, f] : whole) EXPECT_EQ(untimed(after.at(id)), untimed(f)) << "run " << id;
}

TEST(Sweep, ASweepKilledOutrightTakesItsRunsWithIt) {
  // SIGKILL leaves the sweep no chance to stop its runs: they die with it all the same
  const auto dir = walksim_test::tempDir("sweep-kill9");
  const fs::path out = dir / "out", spec = dir / "long.yaml";
  // runs of a minute each in physics (several seconds of wall time): an orphan would outlive the wait below
  std::ofstream(spec) << "session: " << kSrc << "/assets/sessions/paper-fig4-slow.yaml\n"
                      << "fixed: {session.duration: 60}\naxes:\n  - {name: session.events.0.set.vx, values: [0.1, 0.2]}\n";
  const pid_t pid = walksim_test::start({"sweep", spec.string(), "--jobs", "2", "--quiet", "--out", out.string()});
  ASSERT_GT(pid, 0);
  const std::string runs = (out / "runs").string();
  bool running = false;
  for (int k = 0; k < 600 && !running; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    running = walksim_test::processesWith(runs).size() >= 2;  // the sweep names runs/ in no argument
  }
  ASSERT_TRUE(running) << "no run started";
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  std::vector<pid_t> left;
  for (int k = 0; k < 100; ++k) {  // each ends at its next tick
    left = walksim_test::processesWith(runs);
    if (left.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(left.empty()) << left.size() << " run(s) still running after the sweep was killed";
  for (pid_t p : left) kill(p, SIGKILL);
}

TEST(Sweep, ARunsFolderIsWrittenAsItStartsNotBefore) {
  // 2000 runs, every one checked before the first starts (the last is refused), none of their
  // folders written but the refused one's; then as they start, one at a time (--jobs 1)
  const auto dir = walksim_test::tempDir("sweep-lazy");
  const std::string axes = "\nphysics: false\nfixed: {session.duration: 1}\naxes:\n  - {name: walker.beta, values: [";
  std::string values;
  for (int i = 1; i <= 2000; ++i) values += (i > 1 ? ", " : "") + std::to_string(i);
  write(dir / "bad.yaml", "session: " + kFig4 + axes + values + ", -1]}\n");
  const auto [rc, err] = walksim_test::runCapturing("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find("run 2000 (walker.beta = -1)"), std::string::npos) << err;
  EXPECT_NE(err.find((dir / "bad" / "runs" / "2000" / "config.yaml").string()), std::string::npos) << err;
  ASSERT_TRUE(fs::exists(dir / "bad" / "runs" / "2000" / "config.yaml")) << "the file the message names";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "bad" / "runs"), fs::directory_iterator()), 1);
  EXPECT_FALSE(fs::exists(dir / "bad" / ".check"));

  write(dir / "spec.yaml", "session: " + kFig4 + axes + values + "]}\n");
  const fs::path out = dir / "out";
  const pid_t pid = walksim_test::start({"sweep", (dir / "spec.yaml").string(), "--jobs", "1", "--quiet", "--out", out.string()});
  ASSERT_GT(pid, 0);
  for (int k = 0; k < 3000 && !fs::exists(out / "runs" / "0000" / "run.json"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(out / "runs" / "0000" / "run.json")) << "the first run did not finish";
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143);
  const auto folders = std::distance(fs::directory_iterator(out / "runs"), fs::directory_iterator());
  EXPECT_GE(folders, 1);
  EXPECT_LE(folders, 40) << "folders of runs not started were written";
  EXPECT_FALSE(fs::exists(out / ".check"));
}

TEST(Sweep, TasksByIndexMergedByCollectGiveTheLocalSweepsResults) {
  const auto dir = walksim_test::tempDir("sweep-tasks");
  write(dir / "spec.yaml", "session: " + kFig4 +
                               "\nphysics: false\nfixed: {session.duration: 4}\n"
                               "axes:\n  - {name: session.events.0.set.vx, values: [0.1, 0.2, 0.3]}\n"
                               "  - {name: walker.alpha, values: [0.5, 1]}\n");
  const std::string spec = (dir / "spec.yaml").string();
  ASSERT_EQ(walksim_test::run("sweep " + spec + " --out " + (dir / "local").string()), 0);
  const std::string shared = (dir / "shared").string();
  ASSERT_EQ(walksim_test::run("sweep " + spec + " --out " + shared + " --task 1 --of 2"), 0);
  // with one task missing, collect says which runs are missing
  const auto [rc, err] = walksim_test::runCapturing("sweep --collect " + shared);
  EXPECT_EQ(rc, 1);
  EXPECT_NE(err.find("3 runs missing: 0000 0002 0004"), std::string::npos) << err;
  ASSERT_EQ(walksim_test::run("sweep " + spec + " --out " + shared + " --task 0 --of 2"), 0);
  ASSERT_EQ(walksim_test::run("sweep --collect " + shared), 0);
  const auto local = results(dir / "local" / "results.csv"), merged = results(dir / "shared" / "results.csv");
  ASSERT_EQ(merged.size(), 6u);
  for (const auto& [id, f] : local) EXPECT_EQ(untimed(merged.at(id)), untimed(f)) << "run " << id;
  // and in the runs' order
  std::ifstream in(dir / "shared" / "results.csv");
  std::string line, ids;
  std::getline(in, line);
  while (std::getline(in, line)) ids += line.substr(0, 4) + " ";
  EXPECT_EQ(ids, "0000 0001 0002 0003 0004 0005 ");
  EXPECT_EQ(slurp(dir / "local" / "runs" / "0003" / "trace.csv"), slurp(dir / "shared" / "runs" / "0003" / "trace.csv"));
}

TEST(PlotSweep, EachCellIsDrawnInItsValuesColour) {
  const auto dir = walksim_test::tempDir("plot-sweep");
  write(dir / "sweep.json", R"({"axes": ["a", "b"], "columns": ["id", "a", "b", "v"], "runs": []})");
  // a across (1, 2, 3, given out of order), b up (10, 20); cell (2, 20) empty; (3, 10) two runs
  write(dir / "results.csv",
        "id,a,b,v\n0,2,10,0.5\n1,1,10,0\n2,3,10,1\n3,3,10,0\n4,1,20,1\n5,3,20,0.25\n");
  walksim::PlotSweepOptions o;
  o.dir = dir.string();
  o.value = "v";
  const telemetry::HeatMap m = walksim::sweepHeatMap(o);
  EXPECT_EQ(m.xs, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(m.ys, (std::vector<std::string>{"10", "20"}));
  const std::string png = (dir / "map.png").string();
  ASSERT_EQ(walksim_test::run("plot-sweep " + dir.string() + " --value v --out " + png), 0);
  const cv::Mat img = telemetry::readPng(png);
  ASSERT_FALSE(img.empty());
  const auto l = telemetry::heatMapLayout(m, img.cols, img.rows);
  auto expect = [&](int i, int j, std::array<unsigned char, 3> c, const char* what) {
    const cv::Vec3b p = img.at<cv::Vec3b>(l.y(j) + 4, l.x(i) + 4);  // a corner: away from the value's text
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], c[k], 2) << what << " channel " << k;
  };
  const unsigned char g = telemetry::kNoDataGrey;
  expect(0, 0, telemetry::heatColour(0.0), "(1, 10): 0, the lowest");
  expect(1, 0, telemetry::heatColour(0.5), "(2, 10): 0.5");
  expect(2, 0, telemetry::heatColour(0.5), "(3, 10): the mean of 1 and 0");
  expect(0, 1, telemetry::heatColour(1.0), "(1, 20): 1, the highest");
  expect(1, 1, {g, g, g}, "(2, 20): no run");
  expect(2, 1, telemetry::heatColour(0.25), "(3, 20): 0.25");
  // the colour bar: the highest value at its top, the lowest at its bottom
  const cv::Vec3b top = img.at<cv::Vec3b>(l.bar_top + 2, l.bar_left + l.bar_w / 2);
  const cv::Vec3b bottom = img.at<cv::Vec3b>(l.bar_top + l.bar_h - 3, l.bar_left + l.bar_w / 2);
  EXPECT_NEAR(top[1], telemetry::heatColour(1.0)[1], 6);
  EXPECT_NEAR(bottom[1], telemetry::heatColour(0.0)[1], 6);
  // max over the cell's runs, a filter, and bad input
  o.reduce = "max";
  EXPECT_EQ(walksim::sweepHeatMap(o).values[2], 1.0);
  o.where = {"b=20"};
  EXPECT_EQ(walksim::sweepHeatMap(o).ys, (std::vector<std::string>{"20"}));
  const auto [rc, err] = walksim_test::runCapturing("plot-sweep " + dir.string() + " --value speed");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("no column 'speed'"), std::string::npos) << err;
  EXPECT_EQ(walksim_test::run("plot-sweep " + dir.string() + " --value v --reduce median"), 2);
}

}  // namespace
