// The walksim command line as a user runs it: outputs, their contracts, determinism, errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <chrono>
#include <thread>
#include <tuple>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "telemetry/qp_dump.h"
#include "telemetry/trace_reader.h"
#include "tests/kkt.h"

#include "walker/robot/description_reader.h"
#include "tests/acceptance.h"
#include "tests/cli_helpers.h"
#include "walker/mpc/polygon.h"

namespace {

namespace fs = std::filesystem;
using walksim_test::kBin;
using walksim_test::kSrc;
using walksim_test::run;
using walksim_test::Acceptance;
using walksim_test::measure;
using walksim_test::readCsv;
using walksim_test::slurp;
using walksim_test::Trace;
std::string firstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string l;
  std::getline(in, l);
  return l;
}

class Cli : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("walksim_cli_" + std::to_string(::getpid()));
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(Cli, ARunsRunJsonRunsItAgainAndAnOptionsFileIsCheckedLikeTheCommandLine) {
  // run.json keeps what the run was (run_options); `run --options` of it, into another folder,
  // makes the same bytes -- in physics, with a config and a control loop switched off
  fs::create_directories(dir);
  std::ofstream(dir / "c.yaml") << "alpha: 2\n";
  const std::string session = kSrc + "/assets/sessions/paper-fig7-lateral.yaml";
  ASSERT_EQ(run("run " + session + " --no-plots --no-stabilizer --trace-rate 100 --config " + (dir / "c.yaml").string() +
                " --out " + (dir / "a").string()),
            0);
  const auto j = nlohmann::json::parse(slurp(dir / "a" / "run.json"));
  EXPECT_EQ(j["run_options"]["stabilizer"], false);
  EXPECT_EQ(j["run_options"]["com_feedback"], true);  // the default in physics
  EXPECT_EQ(j["run_options"]["trace_rate"], 100.0);
  // as the run took them: its folder and its robot named, not left to the defaults
  EXPECT_EQ(j["run_options"]["out"], fs::absolute(dir / "a").lexically_normal().string());
  EXPECT_EQ(j["run_options"]["robot"], walksim::defaultRobotPath());
  EXPECT_EQ(j["params_source"]["alpha"], "config " + (dir / "c.yaml").string());
  ASSERT_EQ(run("run --options " + (dir / "a" / "run.json").string() + " --quiet --out " + (dir / "b").string()), 0);
  EXPECT_EQ(slurp(dir / "a" / "trace.csv"), slurp(dir / "b" / "trace.csv"));
  EXPECT_EQ(slurp(dir / "a" / "footsteps.csv"), slurp(dir / "b" / "footsteps.csv"));
  EXPECT_FALSE(fs::exists(dir / "b" / "topview.png"));  // --no-plots, the file's
  // what the file says is not said again beside it
  const auto [rc, err] = walksim_test::runCapturing("run --options " + (dir / "a" / "run.json").string() + " --no-physics");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("--no-physics is the file's to say"), std::string::npos) << err;
  // a bad file: its name and the field
  std::ofstream(dir / "bad.json") << R"({"session": ")" << session << R"(", "stabiliser": false})";
  const auto [rc2, err2] = walksim_test::runCapturing("run --options " + (dir / "bad.json").string());
  EXPECT_EQ(rc2, 2);
  EXPECT_NE(err2.find((dir / "bad.json").string() + ": unknown key 'stabiliser'"), std::string::npos) << err2;
  std::ofstream(dir / "bad2.json") << R"({"session": ")" << session << R"(", "trace_rate": "fast"})";
  const auto [rc3, err3] = walksim_test::runCapturing("run --options " + (dir / "bad2.json").string());
  EXPECT_EQ(rc3, 2);
  EXPECT_NE(err3.find("bad2.json: trace_rate: expected a rate"), std::string::npos) << err3;
  // neither a session nor --options: said so
  const auto [rc4, err4] = walksim_test::runCapturing("run --no-plots");
  EXPECT_EQ(rc4, 2);
  EXPECT_NE(err4.find("a session file (or --options FILE) is required"), std::string::npos) << err4;
}

TEST_F(Cli, RunWritesTheContractedFilesByteIdenticallyTwice) {
  const std::string session = kSrc + "/assets/sessions/paper-fig3.yaml";
  ASSERT_EQ(run("run " + session + " --no-physics --out " + (dir / "a").string() + " --dump-qp " +
                (dir / "qp.txt").string()),
            0);
  ASSERT_EQ(run("run " + session + " --no-physics --no-plots --out " + (dir / "b").string()), 0);
  const std::string header = firstLine(dir / "a" / "trace.csv");
  const std::string expected =
      "t,phase,ref_vx,ref_vy,ref_wz,com_x,com_y,com_z,com_vx,com_vy,com_ax,com_ay,trunk_yaw,trunk_wz,cop_x,cop_y,"
      "lfoot_x,lfoot_y,lfoot_z,lfoot_yaw,rfoot_x,rfoot_y,rfoot_z,rfoot_yaw,qp_iters,qp_active,qp_status";
  EXPECT_EQ(header.substr(0, expected.size()), expected);
  EXPECT_EQ(firstLine(dir / "a" / "footsteps.csv"), "index,foot,t_liftoff,t_touchdown,x,y,yaw");
  EXPECT_EQ(slurp(dir / "a" / "trace.csv"), slurp(dir / "b" / "trace.csv"));
  EXPECT_EQ(slurp(dir / "a" / "footsteps.csv"), slurp(dir / "b" / "footsteps.csv"));
  // 200 Hz for 20 s, plus the row at t = 0
  const std::string trace = slurp(dir / "a" / "trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 1 + 4001);
  for (const char* png : {"topview.png", "velocity.png", "orientation.png"})
    EXPECT_GT(fs::file_size(dir / "a" / png), 10000u) << png;

  const auto j = nlohmann::json::parse(slurp(dir / "a" / "run.json"));
  EXPECT_EQ(j["params"]["N"], 16);
  EXPECT_EQ(j["cop_polygon"]["left"].size(), 4u);
  EXPECT_EQ(j["placement_polygon"].size(), 5u);
  const auto& s = j["summary"];
  for (const char* k : {"sim_time_s", "wall_time_s", "steps", "qp", "mpc_step_us", "max_cop_violation_m"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["qp"]["solves"], 201);
  EXPECT_EQ(s["qp"]["failures"], 0);
  EXPECT_LT(s["max_cop_violation_m"].get<double>(), 0.01);

  // the QP dump reads back, and every problem in it is solved to KKT optimality
  std::FILE* f = std::fopen((dir / "qp.txt").string().c_str(), "r");
  ASSERT_NE(f, nullptr);
  walker::QpProblem qp;
  walker::QpResult dumped, again;
  walker::QpSolver solver;
  double t;
  int blocks = 0;
  while (telemetry::readQpBlock(f, qp, dumped, t)) {
    solver.solve(qp, {}, again);
    ASSERT_EQ(again.status, walker::QpStatus::Optimal);
    EXPECT_LT(walker::test::kkt(qp, again).worst(), 1e-8);
    EXPECT_LT((again.x - dumped.x).lpNorm<Eigen::Infinity>(), 1e-6) << "qp at t=" << t;
    ++blocks;
  }
  std::fclose(f);
  EXPECT_EQ(blocks, 201);
}


void expectMatchesGolden(const fs::path& got, const fs::path& golden) {
  const auto a = readCsv(got), b = readCsv(golden);
  ASSERT_EQ(a.size(), b.size()) << got;
  ASSERT_FALSE(b.empty());
  // every golden column, by name and in its order (later columns may extend a trace, never
  // rename or move one)
  const auto& header = b[0];
  ASSERT_GE(a[0].size(), header.size());
  ASSERT_EQ(std::vector<std::string>(a[0].begin(), a[0].begin() + header.size()), header);
  for (size_t r = 1; r < b.size(); ++r) {
    ASSERT_EQ(a[r].size(), a[0].size()) << got << " row " << r;
    for (size_t c = 0; c < header.size(); ++c) {
      const std::string& h = header[c];
      if (h == "qp_iters" || h == "qp_active" || h == "yaw_qp_iters") continue;  // solver path, not behaviour
      char* end = nullptr;
      const double x = std::strtod(b[r][c].c_str(), &end);
      if (b[r][c].empty() || *end != '\0') {
        EXPECT_EQ(a[r][c], b[r][c]) << h << " row " << r;
      } else {
        EXPECT_NEAR(std::strtod(a[r][c].c_str(), nullptr), x, 1e-6) << h << " row " << r;
      }
    }
  }
}


TEST_F(Cli, PaperFig3MatchesTheReviewedGoldenTrace) {
  ASSERT_EQ(run("run " + kSrc + "/assets/sessions/paper-fig3.yaml --no-physics --no-plots --trace-rate 10 --out " +
                dir.string()),
            0);
  expectMatchesGolden(dir / "trace.csv", kSrc + "/tests/golden/paper-fig3-trace-10hz.csv");
  expectMatchesGolden(dir / "footsteps.csv", kSrc + "/tests/golden/paper-fig3-footsteps.csv");
}

TEST_F(Cli, StandingInPhysicsWritesTheMeasuredColumns) {
  ASSERT_EQ(run("run " + kSrc + "/assets/sessions/stand.yaml --hold --no-plots --trace-rate 20 --out " + dir.string()),
            0);
  const Trace tr(dir / "trace.csv");
  ASSERT_EQ(tr.rows.size(), 1u + 601u);
  for (const char* c : {"meas_com_x", "meas_com_y", "meas_com_z", "meas_cop_x", "meas_cop_y", "lcontact_fz",
                        "rcontact_fz", "fallen", "base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy",
                        "base_qz", "q_l_hip_yaw", "q_r_ankle_roll", "q_l_elbow"})
    tr.col(c);
  // standing still: the measured CoM stays put and the feet carry the weight
  const size_t last = tr.rows.size() - 1;
  const double fz = tr.at(last, "lcontact_fz") + tr.at(last, "rcontact_fz");
  EXPECT_NEAR(fz, 58.65 * 9.81, 0.01 * 58.65 * 9.81);
  EXPECT_LT(std::abs(tr.at(last, "meas_com_x") - tr.at(1, "meas_com_x")), 0.005);
  EXPECT_EQ(tr.rows[last][tr.col("fallen")], "0");
  const auto j = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j["mode"], "physics");
  EXPECT_EQ(j["robot"]["dof"], 18);
  EXPECT_EQ(j["summary"]["fallen"], false);
  EXPECT_GT(j["summary"]["realtime_factor"].get<double>(), 0.0);
  EXPECT_TRUE(j["summary"]["physics_tick_us"].contains("median"));
  // the walker plans for the robot's CoM height
  EXPECT_NEAR(j["params"]["com_height"].get<double>(), 0.81, 0.01);
}

TEST_F(Cli, PushesOfFiftyNewtonsWhileWalkingDoNotFellTheRobot) {
  // 50 N (0.8525 N/kg) for 0.1 s on the trunk at mid single support, walking at 0.2 m/s: against the same
  // walk unpushed (the physics is deterministic), the measured CoP moves the push's way, and
  // the robot walks on and stops without falling.
  const std::pair<const char*, Eigen::Vector2d> pushes[] = {
      {"push-forward", {1, 0}}, {"push-backward", {-1, 0}}, {"push-sideways", {0, 1}}};
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "unpushed.yaml") << "duration: 8.0\nevents:\n  - {t: 0.0, set: {vx: 0.2}}\n"
                                       << "  - {t: 5.0, stop: {}}\n";
  ASSERT_EQ(run("run " + (dir / "unpushed.yaml").string() + " --no-plots --out " + (dir / "unpushed").string()), 0);
  const Trace base(dir / "unpushed" / "trace.csv");
  for (const auto& [name, dir2] : pushes) {
    const auto out = dir / name;
    ASSERT_EQ(run("run " + kSrc + "/assets/sessions/" + name + ".yaml --no-plots --out " + out.string()), 0) << name;
    const Trace tr(out / "trace.csv");
    ASSERT_EQ(tr.rows.size(), base.rows.size());
    double before = 0, cop = 0;
    for (size_t r = 1; r < tr.rows.size(); ++r) {
      const double t = tr.at(r, "t");
      const Eigen::Vector2d e(tr.at(r, "meas_com_x") - base.at(r, "meas_com_x"),
                              tr.at(r, "meas_com_y") - base.at(r, "meas_com_y"));
      const Eigen::Vector2d p(tr.at(r, "meas_cop_x") - base.at(r, "meas_cop_x"),
                              tr.at(r, "meas_cop_y") - base.at(r, "meas_cop_y"));
      if (t < 3.1) before = std::max(before, e.norm());
      if (t > 3.1 && t < 3.2) cop = std::max(cop, dir2.dot(p));
    }
    EXPECT_LT(before, 1e-12) << name;  // the same walk until the push
    // the stiff body takes the push's moment about the stance sole by moving its CoP the push's way
    EXPECT_GT(cop, 0.02) << name;
    const auto j = nlohmann::json::parse(slurp(out / "run.json"));
    EXPECT_EQ(j["summary"]["fallen"], false) << name;
    // the estimate's worst error, over every tick: at least the traced rows', within 1 cm and 5 cm/s
    const auto& st = j["summary"]["state"];
    EXPECT_EQ(st["source"], "estimated") << name;  // the default
    double com_err = 0, vel_err = 0;
    for (size_t r = 1; r < tr.rows.size(); ++r) {
      com_err = std::max(com_err, tr.at(r, "est_com_error"));
      vel_err = std::max(vel_err, tr.at(r, "est_com_vel_error"));
    }
    EXPECT_GE(st["com_error_max_m"].get<double>(), com_err - 1e-6) << name;
    EXPECT_GE(st["com_vel_error_max_m"].get<double>(), vel_err - 1e-6) << name;
    EXPECT_GT(vel_err, 0.0) << name;
    EXPECT_LT(st["com_error_max_m"].get<double>(), 0.01) << name;
    EXPECT_LT(st["com_vel_error_max_m"].get<double>(), 0.05) << name;
    // given per kilogram of the robot (the same push for a 5 kg robot), 50 N on our humanoid
    const auto& per_kg = j["session"]["events"][1]["push"]["force_per_kg"];
    ASSERT_EQ(per_kg.size(), 3u) << name;
    const Eigen::Vector3d f(per_kg[0].get<double>(), per_kg[1].get<double>(), per_kg[2].get<double>());
    EXPECT_NEAR((f * j["robot"]["mass"].get<double>()).norm(), 50.0, 0.01) << name;
    EXPECT_NEAR(f.head<2>().normalized().dot(dir2), 1.0, 1e-12) << name;
  }
  // --state truth: the simulator's state in the loop, said so in run.json and the trace; the
  // estimate still traced beside it
  const auto truth = dir / "push-sideways-truth";
  ASSERT_EQ(run("run " + kSrc + "/assets/sessions/push-sideways.yaml --state truth --no-plots --out " + truth.string()), 0);
  const auto j = nlohmann::json::parse(slurp(truth / "run.json"));
  EXPECT_EQ(j["summary"]["state"]["source"], "truth");
  EXPECT_EQ(j["run_options"]["state_truth"], true);
  EXPECT_EQ(j["summary"]["fallen"], false);
  const Trace tr(truth / "trace.csv");
  EXPECT_EQ(tr.at(1, "state_truth"), 1.0);
  EXPECT_GT(tr.at(tr.rows.size() - 1, "est_com_error"), 0.0);
}

// `walksim robot-info URDF --describe > YAML`: the starter description of a bare URDF; the exit status.
int describeTo(const fs::path& urdf, const fs::path& yaml) {
  return std::system((kBin + " robot-info " + urdf.string() + " --describe > " + yaml.string()).c_str());
}


TEST_F(Cli, TheStabiliserTheFootFeedbackAndTheFeedForwardEachDoTheirPart) {
  // Each switched off in turn, on Fig. 4 medium (0.35 m/s): without the stabiliser the measured
  // CoM strays from the plan (2.6 mm with it, 6.3 without; the robot fell without it before
  // the walking reference was ramped); without the foot feedback the landings drift off their
  // plan; without the servo's feed-forward torques the swing sole touches down early and the
  // CoP leaves the stance sole.
  const std::string s = kSrc + "/assets/sessions/paper-fig4-medium.yaml --no-plots --trace-rate 1000 --out ";
  ASSERT_EQ(run("run " + s + (dir / "all").string()), 0);
  const Acceptance all = measure(dir / "all");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "all" / "run.json"))["control"],
            nlohmann::json({{"stabilizer", true}, {"foot_feedback", true}, {"feedforward", true}}));
  ASSERT_EQ(run("run " + s + (dir / "no_stab").string() + " --no-stabilizer"), 0);
  EXPECT_GT(measure(dir / "no_stab").worst_com, 2 * all.worst_com);
  ASSERT_EQ(run("run " + s + (dir / "no_feet").string() + " --no-foot-feedback"), 0);
  EXPECT_GT(measure(dir / "no_feet").worst_landing, 3 * all.worst_landing);
  ASSERT_EQ(run("run " + s + (dir / "no_ff").string() + " --no-feedforward"), 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "no_ff" / "run.json"))["control"]["feedforward"], false);
  EXPECT_LE(all.cop_outside, 0.01);
  EXPECT_GT(measure(dir / "no_ff").cop_outside, 0.05);
}

TEST_F(Cli, AShoveNoStepCanCatchEndsTheRunAsAFallWithExitThree) {
  // 400 N for 0.2 s on the trunk while walking: the robot falls; the run stops there, exit 3,
  // the fall in the trace's last row and in run.json
  fs::create_directories(dir);
  std::ofstream(dir / "shove.yaml") << "duration: 4.0\nevents:\n  - {t: 0.0, set: {vx: 0.2}}\n"
                                       "  - {t: 2.0, push: {force: [400, 0, 0], duration: 0.2}}\n";
  const auto [rc, err] =
      walksim_test::runCapturing("run " + (dir / "shove.yaml").string() + " --no-plots --out " + (dir / "out").string());
  ASSERT_EQ(rc, 3) << err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "run.json"));
  EXPECT_TRUE(j["summary"]["fallen"].get<bool>());
  // what the run saw in the second before the fall, earliest first, in run.json and on stderr:
  // a shove forward tips the robot over its toes (the CoP at the stance sole's toe, the trunk)
  const double fall = j["summary"]["fall_time_s"].get<double>();
  const auto& leads = j["summary"]["fall_leads"];
  ASSERT_FALSE(leads.empty()) << j["summary"];
  double prev = -1;
  std::string all;
  for (const auto& l : leads) {
    EXPECT_LE(l["t"].get<double>(), fall);
    EXPECT_GE(l["t"].get<double>(), prev);
    prev = l["t"].get<double>();
    all += l["what"].get<std::string>() + "\n";
  }
  EXPECT_NE(all.find("the trunk tilted past 0.2 rad"), std::string::npos) << all;
  EXPECT_NE(err.find("in the second before it: " + leads[0]["what"].get<std::string>()), std::string::npos) << err;
  const Trace tr(dir / "out" / "trace.csv");
  EXPECT_EQ(tr.rows.back()[tr.col("fallen")], "1");
  EXPECT_LT(tr.at(tr.rows.size() - 1, "t"), 4.0);  // it stopped at the fall
  EXPECT_GT(tr.at(tr.rows.size() - 1, "t"), 2.0);
}

TEST_F(Cli, DrivingTheRobotThroughIkRecordsAFallAsItsOwnExit) {
  // Open loop (no stabiliser) the robot may fall. Either way the contract holds: a fall ends
  // the run with exit 3 and is in the trace and run.json; the IK meets its targets while upright.
  const int rc = run("run " + kSrc + "/assets/sessions/paper-fig3.yaml --drive-robot --no-stabilizer --no-plots --out " +
                     dir.string());
  ASSERT_TRUE(rc == 0 || rc == 3) << rc;
  const Trace tr(dir / "trace.csv");
  const auto& rows = tr.rows;
  const size_t fallen = tr.col("fallen");
  const size_t ik = tr.col("ik_residual");
  ASSERT_LT(ik, rows[0].size());
  const auto j = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j["mode"], "physics_ik");
  EXPECT_EQ(j["summary"]["fallen"].get<bool>(), rc == 3);
  EXPECT_EQ(rows.back()[fallen], rc == 3 ? "1" : "0");
  // where a tick's time goes: each part's statistics are ordered, their means add up to the
  // total, which fits in the wall time per simulated tick
  const auto& tu = j["summary"]["tick_us"];
  double sum = 0;
  for (const char* part : {"mpc", "ik", "physics", "telemetry"}) {
    ASSERT_TRUE(tu.contains(part)) << part;
    const auto& p = tu[part];
    EXPECT_GE(p["median"].get<double>(), 0.0) << part;
    EXPECT_LE(p["median"].get<double>(), p["p99"].get<double>()) << part;
    EXPECT_LE(p["p99"].get<double>(), p["max"].get<double>()) << part;
    EXPECT_LE(p["mean"].get<double>(), p["max"].get<double>()) << part;
    sum += p["mean"].get<double>();
  }
  EXPECT_NEAR(tu["total_mean"].get<double>(), sum, 1e-9);
  EXPECT_GT(tu["physics"]["mean"].get<double>(), 0.0);
  const double ticks = j["summary"]["sim_time_s"].get<double>() / 0.001 + 1;  // control_dt = 1 ms
  EXPECT_LT(sum * ticks * 1e-6, j["summary"]["wall_time_s"].get<double>());
  for (size_t r = 1; r < rows.size() && r < 200; ++r) EXPECT_LT(std::stod(rows[r][ik]), 1e-5) << "row " << r;
  // footsteps: the measured landing and the estimated one beside the planned one; the initial
  // stances match exactly (the estimator starts where the robot stands)
  const auto steps = readCsv(dir / "footsteps.csv");
  ASSERT_EQ(steps[0], (std::vector<std::string>{"index", "foot", "t_liftoff", "t_touchdown", "x", "y", "yaw", "meas_x",
                                                "meas_y", "meas_yaw", "est_x", "est_y", "est_yaw"}));
  for (int k = 1; k <= 2; ++k)
    for (int c : {7, 10}) {
      EXPECT_NEAR(std::stod(steps[k][c]), std::stod(steps[k][4]), 1e-6);
      EXPECT_NEAR(std::stod(steps[k][c + 1]), std::stod(steps[k][5]), 1e-6);
    }
  for (const char* c : {"meas_com_vx", "meas_com_vy", "meas_trunk_roll", "meas_trunk_pitch", "meas_trunk_yaw",
                        "meas_lfoot_x", "meas_lfoot_y", "meas_lfoot_z", "meas_lfoot_yaw", "meas_rfoot_x",
                        "meas_rfoot_y", "meas_rfoot_z", "meas_rfoot_yaw"})
    tr.col(c);
}

TEST_F(Cli, RobotInfoAndBadRobots) {
  const std::string out = (dir / "info.txt").string();
  fs::create_directories(dir);
  ASSERT_EQ(std::system((kBin + " robot-info > " + out).c_str()), 0);
  const std::string info = slurp(out);
  EXPECT_NE(info.find("degrees of freedom 18"), std::string::npos);
  EXPECT_NE(info.find("mass 58.650 kg"), std::string::npos);
  EXPECT_NE(info.find("l_knee"), std::string::npos);
  EXPECT_EQ(run("robot-info " + kSrc + "/tests/assets/mini_biped.urdf"), 0);
  std::ofstream(dir / "broken.urdf") << "<robot name='x'><link name='a'>";
  std::ofstream(dir / "broken.yaml") << "urdf: broken.urdf\ntrunk: a\nfeet: {}\n";
  EXPECT_EQ(run("robot-info " + (dir / "broken.yaml").string()), 2);
  std::ofstream(dir / "push.yaml") << "duration: 1\nevents:\n  - {t: 0.5, push: {force: [0, 50, 0], duration: 0.1, link: wing}}\n";
  EXPECT_EQ(run("run " + (dir / "push.yaml").string() + " --no-plots --out " + (dir / "p").string()), 2);
}

TEST_F(Cli, TraceRateAndBadInput) {
  const std::string session = kSrc + "/assets/sessions/paper-fig4-slow.yaml";
  ASSERT_EQ(run("run " + session + " --no-physics --no-plots --trace-rate 10 --out " + dir.string()), 0);
  const std::string trace = slurp(dir / "trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 1 + 101);
  EXPECT_EQ(run("run " + session + " --no-physics --trace-rate 300 --out " + dir.string()), 2);
  EXPECT_EQ(run("run /nonexistent.yaml --no-physics"), 2);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "duration: 5\nevents:\n  - {t: 1, set: {vq: 1}}\n";
  EXPECT_EQ(run("run " + (dir / "bad.yaml").string() + " --no-physics"), 2);
  std::ofstream(dir / "cfg.yaml") << "alpha: -1\n";
  EXPECT_EQ(run("run " + session + " --no-physics --config " + (dir / "cfg.yaml").string()), 2);
  EXPECT_EQ(run("--help"), 0);
  EXPECT_EQ(run("run --help"), 0);
}

TEST_F(Cli, AbsurdReferencesAreRefusedAtParseTime) {
  fs::create_directories(dir);
  const fs::path session = dir / "huge.yaml";
  std::ofstream(session) << "duration: 2\nevents:\n  - {t: 0, set: {vx: 1e308}}\n";
  EXPECT_EQ(run("run " + session.string() + " --no-physics --out " + (dir / "out").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "out" / "trace.csv"));
  const auto [rc, err] = walksim_test::runCapturing("run " + session.string() + " --no-physics --out " + (dir / "out").string());
  EXPECT_NE(rc, 0);
  EXPECT_NE(err.find(session.string() + ":3: vx: expected a reference within +-5 m/s, got 1e308"), std::string::npos)
      << err;
}

TEST_F(Cli, ASignalEndsTheRunAtATickBoundaryWithWholeFiles) {
  fs::create_directories(dir);
  for (const char* sig : {"INT", "TERM"}) {
    const fs::path out = dir / sig;
    // a long run, its own child (reaped here: no zombie to poll), stopped once its trace has rows
    const pid_t pid = walksim_test::start({"run", kSrc + "/assets/sessions/stand.yaml", "--no-plots", "--out", out.string()});
    ASSERT_GT(pid, 0);
    const fs::path trace = out / "trace.csv";
    for (int k = 0; k < 3000 && !(fs::exists(trace) && fs::file_size(trace) > 65536); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, std::string(sig) == "INT" ? SIGINT : SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << sig;
    EXPECT_EQ(WEXITSTATUS(status), std::string(sig) == "INT" ? 130 : 143);
    ASSERT_TRUE(fs::exists(out / "run.json")) << sig;
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "run.json"));
    EXPECT_EQ(j["summary"]["interrupted"], std::string("SIG") + sig);
    EXPECT_LT(j["summary"]["sim_time_s"].get<double>(), 30.0);
    // every row whole
    const auto rows = readCsv(out / "trace.csv");
    ASSERT_GT(rows.size(), 10u);
    for (const auto& r : rows) ASSERT_EQ(r.size(), rows[0].size());
    EXPECT_NEAR(std::stod(rows.back()[0]), j["summary"]["sim_time_s"].get<double>(), 1e-9);
    EXPECT_TRUE(fs::exists(out / "footsteps.csv"));
  }
}

TEST_F(Cli, TwoRunsIntoOneFolderAtOnceTheSecondIsRefused) {
  const fs::path out = dir / "shared";
  fs::create_directories(dir);
  std::ofstream(dir / "long.yaml") << "duration: 600\nevents:\n  - {t: 0, set: {vx: 0.1}}\n";
  const pid_t first = walksim_test::start({"run", (dir / "long.yaml").string(), "--no-physics", "--no-plots", "--out", out.string()});
  ASSERT_GT(first, 0);
  for (int k = 0; k < 500 && !fs::exists(out / "trace.csv"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(out / "trace.csv"));
  const auto [rc, err] = walksim_test::runCapturing("run " + kSrc + "/assets/sessions/stand.yaml --no-physics --out " + out.string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("--out " + out.string() + ": another walksim is writing into that folder now"), std::string::npos) << err;
  kill(first, SIGTERM);
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_NE(slurp(out / "run.json").find("\"long\""), std::string::npos) << "run.json is the first run's";
  // once it is done, the folder is free again
  EXPECT_EQ(run("run " + kSrc + "/assets/sessions/stand.yaml --no-physics --no-plots --out " + out.string()), 0);
}

TEST_F(Cli, ACommandTheWalkerMakesShortOnAverageIsSaidSo) {
  // within each axis's limit and inside their ball, yet beyond what whole gait periods make: the
  // mean-velocity loop runs out of room on both axes -- counted, and warned of
  fs::create_directories(dir);
  std::ofstream(dir / "short.yaml") << "duration: 12\nevents:\n  - {t: 0, set: {vx: 0.15, vy: -0.1, wz: -0.15}}\n";
  std::ofstream(dir / "fine.yaml") << "duration: 12\nevents:\n  - {t: 0, set: {vx: 0.1}}\n";
  const auto [rc, err] = walksim_test::runCapturing("run " + (dir / "short.yaml").string() + " --no-physics --no-plots --out " +
                                                    (dir / "short").string());
  EXPECT_EQ(rc, 0);
  EXPECT_NE(err.find("walksim: warning: the command was beyond what the walker makes on average for"), std::string::npos)
      << err;
  EXPECT_NE(err.find("vx and vy short"), std::string::npos) << err;
  const auto s = nlohmann::json::parse(slurp(dir / "short" / "run.json"))["summary"];
  EXPECT_EQ(s["saturated_samples"], 0);  // not beyond the limits
  EXPECT_GT(s["short_of_command_samples"]["vy"].get<int>(), 50);
  EXPECT_GE(s["short_of_command_samples"]["any"].get<int>(), s["short_of_command_samples"]["vy"].get<int>());
  // and the trace says when, by axis (the HUD draws it): on every row of the samples counted, a
  // sample's flag held until the next (--trace-rate 10: a row a sample)
  const auto shortRows = [&](const fs::path& run_dir, const std::string& column) {
    const auto t = telemetry::CsvTable::load((run_dir / "trace.csv").string());
    int n = 0;
    for (size_t r = 0; r < t.rows(); ++r) n += t.number(r, t.column(column)) != 0;
    return n;
  };
  ASSERT_EQ(run("run " + (dir / "short.yaml").string() + " --no-physics --no-plots --trace-rate 10 --out " + (dir / "short10").string()), 0);
  EXPECT_NEAR(shortRows(dir / "short10", "short_vy"), s["short_of_command_samples"]["vy"].get<int>(), 1);
  EXPECT_NEAR(shortRows(dir / "short10", "short_vx"), s["short_of_command_samples"]["vx"].get<int>(), 1);
  const auto [rc2, err2] = walksim_test::runCapturing("run " + (dir / "fine.yaml").string() + " --no-physics --no-plots --out " +
                                                      (dir / "fine").string());
  EXPECT_EQ(rc2, 0);
  EXPECT_EQ(err2.find("warning"), std::string::npos) << err2;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "fine" / "run.json"))["summary"]["short_of_command_samples"]["any"], 0);
  EXPECT_EQ(shortRows(dir / "fine", "short_vx") + shortRows(dir / "fine", "short_vy"), 0);
}

TEST_F(Cli, AKilledRunLeavesWholeRowsAndTheStepsItMade) {
  // SIGKILL gives no chance to close anything: what reached the files must still be whole rows
  const fs::path out = dir / "killed";
  fs::create_directories(dir);
  std::ofstream(dir / "long.yaml") << "duration: 3000\nevents:\n  - {t: 0, set: {vx: 0.2}}\n";
  const pid_t pid = walksim_test::start({"run", (dir / "long.yaml").string(), "--no-physics", "--no-plots", "--trace-rate", "1000",
                                         "--out", out.string()});
  ASSERT_GT(pid, 0);
  auto lines = [](const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> l;
    for (std::string s; std::getline(in, s);) l.push_back(s);
    return l;
  };
  for (int k = 0; k < 1000 && lines(out / "footsteps.csv").size() < 12; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const size_t steps = lines(out / "footsteps.csv").size();
  EXPECT_GE(steps, 12u) << "the steps landed so far are in footsteps.csv";
  for (const char* f : {"trace.csv", "footsteps.csv", "timings.csv"}) {
    const std::string text = slurp(out / f);
    ASSERT_FALSE(text.empty()) << f;
    auto rows = lines(out / f);
    // The writer writes whole rows only, but a kill can cut a write(2) short: Linux copies a
    // write into the file a page at a time and stops between two pages for a fatal signal. So
    // the file ends with a line break, or, cut there, at a page boundary inside the last row.
    if (text.back() != '\n') {
      EXPECT_EQ(text.size() % 4096, 0u) << f << " ends mid-row, not at a page boundary";
      rows.pop_back();
    }
    const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
    for (size_t r = 1; r < rows.size(); ++r) ASSERT_EQ(fields(rows[r]), fields(rows[0])) << f << " row " << r;
  }
  EXPECT_GT(lines(out / "trace.csv").size(), 1000u);
}

TEST_F(Cli, AWriteThatFailsIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  fs::create_directories(dir / "out");
  fs::create_symlink("/dev/full", dir / "out" / "trace.csv");  // a full disk
  const std::string s = kSrc + "/assets/sessions/paper-fig4-slow.yaml --no-physics --no-plots --out " + (dir / "out").string();
  const auto [rc, err] = walksim_test::runCapturing("run " + s);
  EXPECT_EQ(rc, 1);
  EXPECT_NE(err.find("trace.csv: cannot write"), std::string::npos) << err;
  EXPECT_NE(run("run " + kSrc + "/assets/sessions/paper-fig4-slow.yaml --no-physics --no-plots --out " +
                (dir / "out2").string() + " --dump-qp /dev/full"),
            0);
}

TEST_F(Cli, ARunInWhichTheWalkerFailedSaysSoAndExitsFive) {
  fs::create_directories(dir);
  std::ofstream(dir / "one-iteration.yaml") << "qp_max_iter: 1\n";  // no QP is solved in one step
  const auto [rc, err] = walksim_test::runCapturing("run " + kSrc + "/assets/sessions/paper-fig4-slow.yaml --no-physics --no-plots --config " +
                                                    (dir / "one-iteration.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(rc, 5);
  EXPECT_NE(err.find("the walker failed:"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "out" / "run.json"));  // the run went on to its end, every file whole
}

TEST_F(Cli, ABareUrdfIsDescribedAndItsStarterDescriptionStandsAndWalks) {
  fs::create_directories(dir);
  for (const char* urdf : {"/assets/robots/walksim_humanoid.urdf", "/tests/assets/mini_biped.urdf"})
    fs::copy_file(kSrc + urdf, dir / fs::path(urdf).filename());  // without their descriptions
  const auto [rc, out] = walksim_test::runCapturing("robot-info " + (dir / "mini_biped.urdf").string(), true);
  EXPECT_EQ(rc, 0) << out;
  for (const char* want : {"no robot description beside it", "mass 10.600 kg", "hips: 4 kg, collides as box",
                           "      left_lower: 1 kg, collides as nothing <- left_knee_joint (revolute, axis 0 1 0)",
                           "--describe > ROBOT.yaml"})
    EXPECT_NE(out.find(want), std::string::npos) << want << "\n" << out;
  std::ofstream(dir / "stand.yaml") << "duration: 3\nevents: []\n";
  for (const std::string name : {"mini_biped", "walksim_humanoid"}) {
    const fs::path yaml = dir / (name + ".yaml");
    ASSERT_EQ(describeTo(dir / (name + ".urdf"), yaml), 0);
    // unedited, it stands
    ASSERT_EQ(run("run " + (dir / "stand.yaml").string() + " --no-plots --robot " + yaml.string() + " --out " +
                  (dir / ("stand-" + name)).string()),
              0)
        << slurp(yaml);
  }
  // the little biped's guess is its hand-written description's feet and soles
  const walksim::RobotDescription guessed = walksim::loadRobot((dir / "mini_biped.yaml").string());
  const walksim::RobotDescription written = walksim::loadRobot(kSrc + "/tests/assets/mini_biped.yaml");
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(guessed.feet[f].link, written.feet[f].link);
    EXPECT_DOUBLE_EQ(guessed.feet[f].length, written.feet[f].length);
    EXPECT_DOUBLE_EQ(guessed.feet[f].width, written.feet[f].width);
    EXPECT_TRUE(guessed.feet[f].center.isApprox(written.feet[f].center)) << guessed.feet[f].center.transpose();
  }
  // the same joints bent the same ways, as deep as our humanoid's knees (0.9 rad, where the
  // hand-written one has 0.6)
  EXPECT_TRUE(guessed.half_sitting.isApprox(1.5 * written.half_sitting)) << guessed.half_sitting.transpose();
  // and our humanoid, from its bare URDF, walks Fig. 4 (slow) without a fall
  EXPECT_EQ(run("run " + kSrc + "/assets/sessions/paper-fig4-slow.yaml --no-plots --robot " +
                (dir / "walksim_humanoid.yaml").string() + " --out " + (dir / "walk").string()),
            0);
}

TEST_F(Cli, TheSmallRobotsBareUrdfGetsItsDescriptionAsTheStarter) {
  // robot-info --describe on its bare URDF: the feet, soles and half-sitting of the shipped
  // description, and the servo and contact a description without them gets; unedited, it
  // stands the 30 s of the stand session
  fs::create_directories(dir);
  fs::copy_file(kSrc + "/assets/robots/walksim_small.urdf", dir / "walksim_small.urdf");
  const fs::path yaml = dir / "walksim_small.yaml";
  ASSERT_EQ(describeTo(dir / "walksim_small.urdf", yaml), 0);
  const walksim::RobotDescription guessed = walksim::loadRobot(yaml.string());
  const walksim::RobotDescription shipped = walksim::loadRobot(kSrc + "/assets/robots/walksim_small.yaml");
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(guessed.feet[f].link, shipped.feet[f].link);
    EXPECT_EQ(guessed.feet[f].length, shipped.feet[f].length);
    EXPECT_EQ(guessed.feet[f].width, shipped.feet[f].width);
    EXPECT_EQ(guessed.feet[f].center, shipped.feet[f].center);
  }
  EXPECT_EQ(guessed.half_sitting, shipped.half_sitting);
  // the same numbers, as the starter writes them (5 digits)
  EXPECT_NEAR(guessed.physics.kp_leg / shipped.physics.kp_leg, 1.0, 1e-4);
  EXPECT_NEAR(guessed.physics.kd_other / shipped.physics.kd_other, 1.0, 1e-4);
  EXPECT_EQ(guessed.physics.motor_damping, shipped.physics.motor_damping);
  EXPECT_NEAR(guessed.physics.contact_stiffness / shipped.physics.contact_stiffness, 1.0, 1e-4);
  EXPECT_EQ(run("run " + kSrc + "/assets/sessions/stand.yaml --no-plots --robot " + yaml.string() + " --out " +
                (dir / "s").string()),
            0)
      << slurp(yaml);
  const auto j = nlohmann::json::parse(slurp(dir / "s" / "run.json"));
  EXPECT_EQ(j["summary"]["fallen"], false);
  EXPECT_EQ(j["summary"]["sim_time_s"], 30.0);
}

TEST_F(Cli, PackageUrisResolveThroughPackageXmlOrThePackagesMapElseAClearError) {
  // the package copied under another folder name: its package.xml still names it
  fs::create_directories(dir);
  fs::copy(kSrc + "/assets/robots/walksim_meshbot", dir / "renamed", fs::copy_options::recursive);
  const std::string desc = (dir / "renamed" / "walksim_meshbot.yaml").string();
  auto [rc, out] = walksim_test::runCapturing("robot-info " + desc, true);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("convex hull of package://walksim_meshbot/meshes/box_0p14x0p26x0p12.stl (8 vertices)"), std::string::npos) << out;
  // without the package.xml nothing names it: exit 2, naming the description, link and URI
  fs::remove(dir / "renamed" / "package.xml");
  std::tie(rc, out) = walksim_test::runCapturing("robot-info " + desc);
  EXPECT_EQ(rc, 2) << out;
  for (const char* want : {"walksim_meshbot.yaml", "link 'pelvis'", "package://walksim_meshbot/meshes/box_0p14x0p26x0p12.stl",
                           "no package 'walksim_meshbot'"})
    EXPECT_NE(out.find(want), std::string::npos) << want << "\n" << out;
  // the description's packages: map names the folder (relative to the description)
  std::ofstream(desc, std::ios::app) << "packages: {walksim_meshbot: .}\n";
  std::tie(rc, out) = walksim_test::runCapturing("robot-info " + desc, true);
  EXPECT_EQ(rc, 0) << out;
  std::ofstream(dir / "stand.yaml") << "duration: 3\nevents: []\n";
  EXPECT_EQ(run("run " + (dir / "stand.yaml").string() + " --no-plots --robot " + desc + " --out " + (dir / "s").string()), 0);
  // a map to a folder that is not there is the description's fault
  std::string bad = slurp(desc);
  bad.replace(bad.find("{walksim_meshbot: .}"), 20, "{walksim_meshbot: nowhere}");
  std::ofstream(dir / "renamed" / "bad.yaml") << bad;
  std::tie(rc, out) = walksim_test::runCapturing("robot-info " + (dir / "renamed" / "bad.yaml").string());
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("packages.walksim_meshbot: no folder"), std::string::npos) << out;
}

TEST_F(Cli, AVisualMeshThatCannotBeReadIsRefusedAtLoadNamingTheLink) {
  // the renderer draws the visual meshes: a garbage or missing one is bad input for run and
  // robot-info (exit 2, naming the link and the mesh), not a failure of --video alone
  fs::create_directories(dir);
  fs::copy(kSrc + "/assets/robots/walksim_meshbot", dir / "mb", fs::copy_options::recursive);
  const std::string desc = (dir / "mb" / "walksim_meshbot.yaml").string();
  std::ofstream(dir / "stand.yaml") << "duration: 1\nevents: []\n";
  const std::string run_cmd = "run " + (dir / "stand.yaml").string() + " --no-plots --robot " + desc + " --out ";
  std::ofstream(dir / "mb" / "meshes" / "box_0p16x0p14x0p2.dae", std::ios::trunc) << "not a mesh\n";  // head's visual
  for (const std::string& cmd : {"robot-info " + desc, run_cmd + (dir / "garbage").string()}) {
    const auto [rc, out] = walksim_test::runCapturing(cmd);
    EXPECT_EQ(rc, 2) << cmd << "\n" << out;
    for (const char* want : {"walksim_meshbot.urdf", "link 'head'", "visual mesh package://walksim_meshbot/meshes/box_0p16x0p14x0p2.dae",
                             "cannot read the mesh"})
      EXPECT_NE(out.find(want), std::string::npos) << want << "\n" << out;
  }
  EXPECT_FALSE(fs::exists(dir / "garbage" / "trace.csv"));
  fs::copy_file(kSrc + "/assets/robots/walksim_meshbot/meshes/box_0p16x0p14x0p2.dae", dir / "mb" / "meshes" / "box_0p16x0p14x0p2.dae",
                fs::copy_options::overwrite_existing);
  fs::remove(dir / "mb" / "meshes" / "box_0p03x0p03x0p03.dae");  // the camera's visual, gone
  const auto [rc, out] = walksim_test::runCapturing(run_cmd + (dir / "missing").string());
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("link 'camera': visual mesh package://walksim_meshbot/meshes/box_0p03x0p03x0p03.dae"), std::string::npos) << out;
  fs::copy_file(kSrc + "/assets/robots/walksim_meshbot/meshes/box_0p03x0p03x0p03.dae", dir / "mb" / "meshes" / "box_0p03x0p03x0p03.dae");
  EXPECT_EQ(run(run_cmd + (dir / "whole").string()), 0);
}

TEST_F(Cli, TheMeshRobotsBareUrdfGetsAStarterThatStands) {
  // robot-info --describe on the URDF in the package (no description beside it): the soles from
  // the foot meshes' bounding boxes; unedited, it stands
  fs::create_directories(dir);
  fs::copy(kSrc + "/assets/robots/walksim_meshbot", dir / "walksim_meshbot", fs::copy_options::recursive);
  fs::remove(dir / "walksim_meshbot" / "walksim_meshbot.yaml");
  const fs::path urdf = dir / "walksim_meshbot" / "urdf" / "walksim_meshbot.urdf";
  const fs::path yaml = dir / "walksim_meshbot" / "urdf" / "walksim_meshbot.yaml";
  ASSERT_EQ(describeTo(urdf, yaml), 0);
  const std::string guess = slurp(yaml);
  EXPECT_NE(guess.find("{link: l_foot, sole_length: 0.2, sole_width: 0.08, sole_center: [0, 0, -0.105]}"), std::string::npos)
      << guess;
  // soles 8 cm wide leave the default CoP margin (4 cm) no room: the starter writes the margin
  // the run will use, and the run, unedited, has nothing to warn of
  EXPECT_NE(guess.find("walker: {cop_margin: 0.02}"), std::string::npos) << guess;
  std::ofstream(dir / "stand.yaml") << "duration: 5\nevents: []\n";
  const auto [rc, err] = walksim_test::runCapturing("run " + (dir / "stand.yaml").string() + " --no-plots --robot " +
                                                    yaml.string() + " --out " + (dir / "s").string());
  EXPECT_EQ(rc, 0) << guess << err;
  EXPECT_EQ(err.find("cop_margin"), std::string::npos) << err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "s" / "run.json"))["summary"]["fallen"], false);
}

TEST_F(Cli, AHipYawAfterTheHipPitchIsFoundForEquationThirtyOne) {
  // our humanoid with the hip yaw and hip pitch joints' axes and limits swapped: the vertical
  // axis now comes after the pitch, and in half-sitting (pitch -0.5 rad) it tilts by as much;
  // it is still found (with every joint at zero it is vertical), and its limits bound (31)
  fs::create_directories(dir);
  std::string urdf = slurp(kSrc + "/assets/robots/walksim_humanoid.urdf");
  for (const std::string side : {"l", "r"}) {
    const auto block = [&](const std::string& joint) {
      const size_t at = urdf.find("<joint name=\"" + side + "_hip_" + joint + "\"");
      return std::make_pair(at, urdf.find("</joint>", at));
    };
    const auto element = [&](std::pair<size_t, size_t> b, const std::string& tag) {
      const size_t at = urdf.find("<" + tag + " ", b.first);
      return std::make_pair(at, urdf.find("/>", at) + 2 - at);
    };
    for (const std::string tag : {"axis", "limit"}) {
      const auto y = element(block("yaw"), tag);
      const std::string ytext = urdf.substr(y.first, y.second);
      const auto p = element(block("pitch"), tag);
      const std::string ptext = urdf.substr(p.first, p.second);
      urdf.replace(p.first, p.second, ytext);  // the later one first: the earlier offsets hold
      urdf.replace(y.first, y.second, ptext);
    }
  }
  std::ofstream(dir / "yaw_after_pitch.urdf") << urdf;
  std::string yaml = slurp(kSrc + "/assets/robots/walksim_humanoid.yaml");
  yaml.replace(yaml.find("urdf: walksim_humanoid.urdf"), 27, "urdf: yaw_after_pitch.urdf");
  for (const std::string side : {"l", "r"}) yaml.replace(yaml.find(side + "_hip_pitch: "), 12, side + "_hip_yaw: ");
  std::ofstream(dir / "yaw_after_pitch.yaml") << yaml;
  std::ofstream(dir / "stand.yaml") << "duration: 2\nevents: []\n";
  const auto [rc, err] = walksim_test::runCapturing("run " + (dir / "stand.yaml").string() + " --no-plots --robot " +
                                                    (dir / "yaw_after_pitch.yaml").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(rc, 0) << err;
  EXPECT_EQ(err.find("no vertical-axis joint"), std::string::npos) << err;
  const auto j = nlohmann::json::parse(slurp(dir / "s" / "run.json"));
  EXPECT_NEAR(j["params"]["foot_trunk_angle_in"].get<double>(), 0.52 - 0.03, 1e-12);  // the yaw's -0.52, less the margin
  EXPECT_EQ(j["summary"]["fallen"], false);
}

TEST_F(Cli, NarrowSolesGetACopMarginThatFitsThemAndSaySo) {
  // soles 2 cm wide leave no room for the default 4 cm CoP margin: a quarter of the sole is used,
  // with a warning; a margin the robot's walker section sets too wide is the robot file's fault
  fs::create_directories(dir);
  for (const char* ext : {".urdf", ".yaml"}) fs::copy_file(kSrc + "/tests/assets/mini_biped" + ext, dir / (std::string("mini_biped") + ext));
  std::string yaml;
  {
    std::ifstream in(dir / "mini_biped.yaml");
    yaml.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (size_t at; (at = yaml.find("sole_width: 0.09")) != std::string::npos;) yaml.replace(at, 16, "sole_width: 0.02");
  std::ofstream(dir / "narrow.yaml") << yaml;
  std::ofstream(dir / "stand.yaml") << "duration: 3\nevents: []\n";
  const std::string stand = "run " + (dir / "stand.yaml").string() + " --no-plots --out " + (dir / "out").string();
  const auto [rc, err] = walksim_test::runCapturing(stand + " --robot " + (dir / "narrow.yaml").string());
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("warning: " + (dir / "narrow.yaml").string() + ": cop_margin 0.040 m leaves no room"), std::string::npos)
      << err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "run.json"));
  EXPECT_DOUBLE_EQ(j["params"]["cop_margin"].get<double>(), 0.005);
  // and this little biped has no hip yaw joints: eq. (31)'s defaults, said too
  ASSERT_EQ(j["warnings"].size(), 3u);
  EXPECT_NE(j["warnings"][1].get<std::string>().find("no vertical-axis joint on the left leg"), std::string::npos);
  EXPECT_FALSE(j["summary"]["fallen"].get<bool>());

  std::ofstream(dir / "wide-margin.yaml") << yaml << "walker: {cop_margin: 0.04}\n";
  const auto [rc2, err2] = walksim_test::runCapturing(stand + "2 --robot " + (dir / "wide-margin.yaml").string());
  EXPECT_EQ(rc2, 2);
  EXPECT_NE(err2.find("wide-margin.yaml: walker.cop_margin does not suit this robot"), std::string::npos) << err2;
  EXPECT_FALSE(fs::exists(dir / "out2" / "trace.csv"));  // refused before any output
}

TEST_F(Cli, TheRobotDescriptionsWalkerSectionSetsParametersAndTheConfigOverridesIt) {
  fs::create_directories(dir);
  std::string yaml = slurp(kSrc + "/assets/robots/walksim_humanoid.yaml");
  yaml.replace(yaml.find("urdf: walksim_humanoid.urdf"), 27, "urdf: " + kSrc + "/assets/robots/walksim_humanoid.urdf");
  std::ofstream(dir / "robot.yaml") << yaml << "walker:\n  cop_margin: 0.03\n  alpha: 2\n";
  std::ofstream(dir / "config.yaml") << "alpha: 3\n";
  std::ofstream(dir / "stand.yaml") << "duration: 1\nevents: []\n";
  const std::string stand = "run " + (dir / "stand.yaml").string() + " --no-plots --robot " + (dir / "robot.yaml").string();
  ASSERT_EQ(run(stand + " --out " + (dir / "a").string()), 0);
  ASSERT_EQ(run(stand + " --config " + (dir / "config.yaml").string() + " --out " + (dir / "b").string()), 0);
  const auto a = nlohmann::json::parse(slurp(dir / "a" / "run.json")), b = nlohmann::json::parse(slurp(dir / "b" / "run.json"));
  EXPECT_DOUBLE_EQ(a["params"]["cop_margin"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(a["params"]["alpha"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(b["params"]["alpha"].get<double>(), 3.0);  // the config last
  EXPECT_DOUBLE_EQ(b["params"]["cop_margin"].get<double>(), 0.03);
  EXPECT_TRUE(a["warnings"].empty());  // our humanoid: nothing defaulted
  // an unknown parameter there: exit 2 naming the robot file's line
  std::ofstream(dir / "typo.yaml") << yaml << "walker:\n  cop_margn: 0.03\n";
  const auto [rc, err] = walksim_test::runCapturing(stand.substr(0, stand.find(" --robot")) + " --robot " +
                                                    (dir / "typo.yaml").string() + " --out " + (dir / "c").string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("typo.yaml:"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown parameter 'cop_margn'"), std::string::npos) << err;
}

TEST_F(Cli, MemoryDoesNotGrowWithTheRunsDuration) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer keeps freed memory in quarantine: the peak is its, not ours";
#endif
  // a minute and an hour of walking, open loop, with the trace, figures and summary
  fs::create_directories(dir);
  double rss[2];
  const char* durations[2] = {"60", "3600"};
  for (int k = 0; k < 2; ++k) {
    const fs::path session = dir / (std::string("walk") + durations[k] + ".yaml");
    std::ofstream(session) << "duration: " << durations[k]
                           << "\nevents:\n  - {t: 1, set: {vx: 0.2}}\n  - {t: 30, set: {vx: 0.1, wz: 0.1}}\n";
    ASSERT_EQ(run("run " + session.string() + " --no-physics --trace-rate 10 --out " + (dir / durations[k]).string()), 0);
    rss[k] = nlohmann::json::parse(std::ifstream(dir / durations[k] / "run.json"))["summary"]["peak_rss_mb"].get<double>();
  }
  RecordProperty("peak_rss_minute_mb", std::to_string(rss[0]));
  RecordProperty("peak_rss_hour_mb", std::to_string(rss[1]));
  EXPECT_LT(rss[1] - rss[0], 16.0) << rss[0] << " MB for a minute, " << rss[1] << " MB for an hour";
}

TEST_F(Cli, EveryBadInputIsExitTwoNamingTheCulprit) {
  fs::create_directories(dir);
  const std::string session = kSrc + "/assets/sessions/paper-fig4-slow.yaml";
  const auto error = [](const std::string& args) { return walksim_test::runCapturing(args); };
  std::ofstream(dir / "twice.yaml") << "duration: 5\nduration: 6\n";
  auto [rc, msg] = error("run " + (dir / "twice.yaml").string() + " --no-physics");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(msg.find("twice.yaml:2: 'duration' given twice in the session (first at line 1)"), std::string::npos) << msg;
  std::ofstream(dir / "twice-cfg.yaml") << "alpha: 1\nalpha: 2\n";
  std::tie(rc, msg) = error("run " + session + " --no-physics --config " + (dir / "twice-cfg.yaml").string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(msg.find("twice-cfg.yaml:2: 'alpha' given twice (first at line 1)"), std::string::npos) << msg;
  std::ofstream(dir / "long.yaml") << "duration: 1e9\n";
  EXPECT_EQ(run("run " + (dir / "long.yaml").string() + " --no-physics"), 2);
  // physics-only flags with --no-physics
  for (const char* flag : {"--hold", "--no-stabilizer", "--no-foot-feedback", "--no-feedforward", "--com-feedback",
                           "--no-com-feedback", "--state estimated", "--state truth"}) {
    std::tie(rc, msg) = error("run " + session + " --no-physics " + flag);
    EXPECT_EQ(rc, 2) << flag;
    EXPECT_NE(msg.find(std::string(flag) + ": only with physics"), std::string::npos) << msg;
  }
  // the CoM feedback both on and off
  std::tie(rc, msg) = error("run " + session + " --com-feedback --no-com-feedback");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(msg.find("--com-feedback and --no-com-feedback: give one"), std::string::npos) << msg;
  // --robot open loop: the plan for that robot, no physics
  ASSERT_EQ(run("run " + session + " --no-physics --no-plots --robot " + kSrc + "/assets/robots/walksim_small.yaml --out " +
                (dir / "small-open").string()),
            0);
  const auto small = nlohmann::json::parse(slurp(dir / "small-open" / "run.json"));
  EXPECT_LT(small["params"]["com_height"].get<double>(), 0.35);  // ours: 0.81 m
  EXPECT_EQ(small["mode"], "open_loop");
  EXPECT_EQ(small["run_options"]["com_feedback"], false);  // open loop there is no measured CoM
  // a state source that is neither
  std::tie(rc, msg) = error("run " + session + " --state guessed");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(msg.find("--state"), std::string::npos) << msg;
  // a control tick the physics does not step
  std::ofstream(dir / "dt.yaml") << "control_dt: 0.002\n";
  std::tie(rc, msg) = error("run " + session + " --config " + (dir / "dt.yaml").string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(msg.find("control_dt: expected 0.001000 s in physics"), std::string::npos) << msg;
  // an output folder that cannot be made, an unknown option
  std::ofstream(dir / "file") << "x";
  std::tie(rc, msg) = error("run " + session + " --no-physics --out " + (dir / "file" / "sub").string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(msg.find("--out"), std::string::npos) << msg;
  EXPECT_EQ(run("run " + session + " --bogus"), 2);
  EXPECT_EQ(run("run"), 2);
}

}  // namespace

namespace {

TEST_F(Cli, RobotInfosHeightIsTheTopOfTheMeshesNotOfTheirOrigins) {
  // the mesh robot's head is a 0.16 x 0.14 x 0.2 m box mesh (COLLADA, centred on its origin),
  // 0.12 m above the head link: the robot's top is 0.22 m above that link in half-sitting
  const std::string yaml = kSrc + "/assets/robots/walksim_meshbot/walksim_meshbot.yaml";
  const auto [rc, out] = walksim_test::runCapturing("robot-info " + yaml, true);
  ASSERT_EQ(rc, 0) << out;
  const size_t at = out.find("height in half-sitting ");
  ASSERT_NE(at, std::string::npos) << out;
  const double height = std::stod(out.substr(at + 23));
  const walksim::RobotDescription r = walksim::loadRobot(yaml);
  walker::RobotData d(r.model);
  walker::forwardKinematics(r.model, r.half_sitting_base, r.half_sitting, d);
  const double head = d.pose[r.model.linkIndex("head")].translation().z();
  EXPECT_NEAR(height, head + 0.12 + 0.1, 1e-3) << out;
}

}  // namespace

namespace {

TEST_F(Cli, RobotInfoFindsTheDescriptionWhoseUrdfNamesItWhateverItsName) {
  // the README's rule: ROBOT.yaml beside ROBOT.urdf, else the one .yaml beside it whose urdf:
  // names it; two that do: neither is guessed, both are named
  fs::create_directories(dir);
  fs::copy_file(kSrc + "/tests/assets/mini_biped.urdf", dir / "mini_biped.urdf");
  fs::copy_file(kSrc + "/tests/assets/mini_biped.yaml", dir / "biped-description.yaml");
  std::ofstream(dir / "notes.yaml") << "todo: [walk]\n";  // another YAML file: not a description of it
  auto [rc, out] = walksim_test::runCapturing("robot-info " + (dir / "mini_biped.urdf").string(), true);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_EQ(out.find("no robot description beside it"), std::string::npos) << out;
  EXPECT_NE(out.find("left foot"), std::string::npos) << out;  // the description's feet
  fs::copy_file(dir / "biped-description.yaml", dir / "second.yaml");
  std::tie(rc, out) = walksim_test::runCapturing("robot-info " + (dir / "mini_biped.urdf").string(), true);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("no robot description beside it (mini_biped.yaml, or the one .yaml there whose urdf: names "
                     "mini_biped.urdf)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("biped-description.yaml names it"), std::string::npos) << out;
  EXPECT_NE(out.find("second.yaml names it"), std::string::npos) << out;
}

}  // namespace

namespace {

TEST_F(Cli, RobotInfoSaysWhatRunWouldMakeOfTheRobotAndRefusesWhatRunWouldRefuse) {
  // the walker adapted to the robot, and its warnings: the mesh robot's 8 cm soles leave the
  // default CoP margin no room (its description has no walker: section)
  auto [rc, out] = walksim_test::runCapturing("robot-info " + kSrc + "/assets/robots/walksim_meshbot/walksim_meshbot.yaml", true);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("the walker for it"), std::string::npos) << out;
  EXPECT_NE(out.find("cop_margin 0.020 m"), std::string::npos) << out;
  EXPECT_NE(out.find("warning: "), std::string::npos) << out;
  // our humanoid with straight legs in half-sitting: run refuses it, and so does robot-info, alike
  fs::create_directories(dir);
  fs::copy_file(kSrc + "/assets/robots/walksim_humanoid.urdf", dir / "walksim_humanoid.urdf");
  std::string yaml = slurp(kSrc + "/assets/robots/walksim_humanoid.yaml");
  for (const std::string v : {"-0.4991", "0.9038", "-0.4047"})
    for (size_t at; (at = yaml.find(v)) != std::string::npos;) yaml.replace(at, v.size(), 1, '0');
  std::ofstream(dir / "straight.yaml") << yaml;
  std::tie(rc, out) = walksim_test::runCapturing("robot-info " + (dir / "straight.yaml").string(), true);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("half_sitting leaves the legs no reach"), std::string::npos) << out;
  const auto [run_rc, run_err] = walksim_test::runCapturing("run " + kSrc + "/assets/sessions/stand.yaml --no-plots --robot " +
                                                            (dir / "straight.yaml").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(run_rc, 2) << run_err;
  EXPECT_NE(run_err.find("half_sitting leaves the legs no reach"), std::string::npos) << run_err;
}

}  // namespace
