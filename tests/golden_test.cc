// Trace regression: every shipped session, in physics and open loop, against its golden trace
// (in physics also the walking acceptance, on the same run)
// and footsteps (tests/golden/sessions/, regenerated on purpose by scripts/golden.sh), with
// walksim diff; and walksim diff itself, which must catch a one-tick, one-column change.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/acceptance.h"
#include "tests/cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using walksim_test::kSrc;
using walksim_test::run;
using walksim_test::tempDir;
using walksim_test::Acceptance;
using walksim_test::measure;
using walksim_test::slurp;
using walksim_test::Trace;

std::string output(const std::string& args) { return walksim_test::runCapturing(args, true).second; }

class Golden : public ::testing::TestWithParam<std::string> {};

// The trace at 10 Hz that --trace-rate 10 writes, from the 1 kHz one of the same run: its rows
// at every 100th tick and at the last (telemetry/row_sink.h), the footsteps as they are.
void decimateTo10Hz(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  std::ifstream in(from / "trace.csv");
  std::ofstream out(to / "trace.csv");
  std::string line, last;
  std::getline(in, line);
  out << line << "\n";
  int64_t k = 0;
  for (; std::getline(in, line); ++k) {
    if (k % 100 == 0) out << line << "\n";
    last = line;
  }
  if (k > 0 && (k - 1) % 100 != 0) out << last << "\n";
  fs::copy_file(from / "footsteps.csv", to / "footsteps.csv");
}

// In physics, the same run is also the walking acceptance: the whole of the session at 1 kHz,
// walker -> IK -> Bullet with the DCM stabiliser and the foot feedback: no fall; every landed
// foot within 2 cm and 3 degrees of its planned landing (within 3.4 mm in the plan's own frame
// where nothing pushes); the measured CoP inside the stance
// sole on at least 95% of the single-support ticks, on 99.9% of those where it alone is loaded,
// and never more than 1 cm outside it there (nor outside the loaded soles ever); the Fig. 3 run at its reference speed and ending standing still in double support, the feet side
// by side. (One run for both: the trace at 1 kHz, its 10 Hz rows against the golden.)
void expectWalksOnItsPlan(const std::string& name, const fs::path& out) {
  const auto j = nlohmann::json::parse(slurp(out / "run.json"));
  EXPECT_EQ(j["summary"]["fallen"], false) << name;
  EXPECT_NEAR(j["summary"]["sim_time_s"].get<double>(), j["session"]["duration"].get<double>(), 1e-9) << name;
  const Acceptance a = measure(out);
  // run.json says the same of the landings as footsteps.csv does
  const auto& landed = j["summary"]["landings"];
  EXPECT_EQ(landed["count"].get<int>(), a.landings) << name;
  EXPECT_NEAR(landed["error_max_m"].get<double>(), a.worst_landing, 1e-12) << name;
  EXPECT_NEAR(landed["estimated_error_max_m"].get<double>(), a.worst_estimated_landing, 1e-12) << name;
  EXPECT_LT(a.worst_landing, 0.02) << name;
  EXPECT_LT(a.worst_landing_yaw, 3.0 * M_PI / 180) << name;
  // where nothing pushes, every foot lands within 3.4 mm of its plan in the frame the plan was
  // made in: the simulator's on the truth, the robot's own on its estimate. The estimate's
  // odometry drifts from the truth (up to 4.3 mm at a landing, on the 40 s tour and on
  // servo-approach: the stance soles creep in Bullet's contacts, 0.1-0.5 mm a stance, which no
  // sensor of the robot sees); the 2 cm above bounds the landings as the simulator sees them.
  bool pushed = false;
  for (const auto& e : j["session"]["events"]) pushed = pushed || e.contains("push");
  if (!pushed) {
    const bool truth = j["summary"]["state"]["source"] == "truth";
    EXPECT_LT(truth ? a.worst_landing : a.worst_estimated_landing, 0.0034) << name << (truth ? " (truth)" : " (estimate)");
  }
  EXPECT_GE(a.cop_inside, 0.95) << name << " (" << a.single_ticks << " single-support ticks)";
  // where the stance sole alone carries a load, within Bullet's contact scatter (acceptance.h)
  EXPECT_GE(a.cop_inside_alone, 0.999) << name << " (" << a.alone_ticks << " single-support ticks on one sole)";
  testing::Test::RecordProperty("cop_inside_alone_" + name, std::to_string(a.cop_inside_alone));
  // never more than 1 cm out of the stance sole where it alone is loaded, nor out of the soles
  // that carry a load: a swing sole hovering 0.2 mm above the ground as it lifts may touch it
  // for a tick (63 N on Fig. 3 at 7.601 s), and the CoP then lies between both soles
  EXPECT_LE(a.cop_outside_alone, 0.01) << name;
  EXPECT_LE(a.cop_outside_support, 0.01) << name;
  // standing the 30 s: the measured CoP within 5 mm of the CoM's projection after the first second
  if (name == "stand") {
    EXPECT_LT(a.worst_standing_cop, 0.005) << name;
  }
  // the state estimator, from the robot's IMU, encoders and contact forces, on the truth
  // (measured: 7-8 mm and 2-3 cm/s at worst, on the 20 and 40 s tours)
  EXPECT_LT(a.worst_estimate, 0.01) << name;
  EXPECT_LT(a.worst_estimate_vel, 0.05) << name;
  // the walker asks only what the robot can do: the IK meets every target, all the way
  // (the feet turn from the trunk no further than the hips' yaw joints allow)
  EXPECT_LT(a.worst_ik_residual, 1e-5) << name;
  EXPECT_LE(j["params"]["foot_trunk_angle_in"].get<double>(), 0.52) << name;  // the hip yaw's limit
  if (name != "paper-fig3") return;
  const Trace tr(out / "trace.csv");
  // steady forward walking at 0.25 m/s between 2 and 5 s: the mean measured speed
  size_t r2 = 0, r5 = 0;
  for (size_t r = 1; r < tr.rows.size(); ++r) {
    if (!r2 && tr.at(r, "t") >= 2.0 - 1e-9) r2 = r;
    if (!r5 && tr.at(r, "t") >= 5.0 - 1e-9) r5 = r;
  }
  const double v = (tr.at(r5, "meas_com_x") - tr.at(r2, "meas_com_x")) / (tr.at(r5, "t") - tr.at(r2, "t"));
  EXPECT_NEAR(v, 0.25, 0.05 * 0.25);
  const size_t last = tr.rows.size() - 1;
  EXPECT_EQ(tr.rows[last][tr.col("phase")], "double");
  EXPECT_EQ(tr.rows[last][tr.col("fallen")], "0");
  const double yaw = tr.at(last, "meas_trunk_yaw");
  const Eigen::Vector2d l(tr.at(last, "meas_lfoot_x"), tr.at(last, "meas_lfoot_y"));
  const Eigen::Vector2d r(tr.at(last, "meas_rfoot_x"), tr.at(last, "meas_rfoot_y"));
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-yaw) * (l - r);  // left minus right, trunk frame
  EXPECT_LT(std::abs(d.x()), 0.02);                               // side by side
  EXPECT_NEAR(d.y(), 0.2, 0.02);                                  // at the stance width
  EXPECT_LT(std::hypot(tr.at(last, "meas_com_vx"), tr.at(last, "meas_com_vy")), 0.02);  // still
}

// The key sessions end where they are meant to, on the same runs (their trace's last row, the
// walker's plan open loop, the measured robot in physics): the servo approach within 10 cm of its
// goal (3, 1) and facing it as seen from the start, standing; the tour standing. Standing: both
// feet down, the planned CoM still but for the slow creep of a stopped walker (2 mm/s).
// The visual servo's sessions, by their trace's servo columns: the marker in view at the end, the
// goal's estimated error within 1.5 cm and 2 degrees (it stops within 1 cm and 1 degree, and
// walks on to a goal its stopping steps left beyond 1.5 cm or 1.5 degrees once it stands) and its
// command zero (reached); the
// occluded marker out of view for a while, then seen again.
void expectServoEndsAsMeant(const std::string& session, const Trace& tr) {
  const size_t last = tr.rows.size() - 1;
  EXPECT_EQ(tr.rows[last][tr.col("servo_visible")], "1") << session;
  EXPECT_EQ(tr.rows[last][tr.col("servo_reached")], "1") << session;
  EXPECT_LT(std::hypot(tr.at(last, "servo_err_x"), tr.at(last, "servo_err_y")), 0.015) << session;
  EXPECT_LT(std::abs(tr.at(last, "servo_err_yaw")), 2 * M_PI / 180) << session;
  for (const char* c : {"servo_vx", "servo_vy", "servo_wz", "ref_vx", "ref_vy", "ref_wz"}) EXPECT_EQ(tr.at(last, c), 0.0) << session << " " << c;
  double hidden_from = -1, seen_again = -1, hidden = 0;  // the first time out of view after the marker was seen; in all
  bool seen = false;
  for (size_t r = 1; r < tr.rows.size(); ++r) {
    const bool was = tr.rows[r - 1][tr.col("servo_visible")] == "1", is = tr.rows[r][tr.col("servo_visible")] == "1";
    seen = seen || is;
    if (seen && !is) hidden += tr.at(r, "t") - tr.at(r - 1, "t");
    if (was && !is && hidden_from < 0) hidden_from = tr.at(r, "t");
    if (!was && is && hidden_from >= 0 && seen_again < 0) seen_again = tr.at(r, "t");
  }
  if (session == "servo-marker-lost") {  // the box hides it from about 1.5 to 2.5 s
    EXPECT_GT(hidden_from, 1.0) << session;
    EXPECT_LT(hidden_from, 2.0) << session;
    EXPECT_GT(seen_again, 2.0) << session;
    EXPECT_LT(seen_again, 4.0) << session;
  } else {  // at most a glimpse lost as it turns to face the marker at the end
    EXPECT_LT(hidden, 0.5) << session << ": the marker out of view " << hidden << " s in all";
  }
}

void expectEndsAsMeant(const std::string& session, const fs::path& trace, bool physics) {
  if (session.rfind("servo-marker", 0) == 0) return expectServoEndsAsMeant(session, Trace(trace));
  if (session != "servo-approach" && session != "teleop-tour") return;
  const Trace tr(trace);
  const size_t last = tr.rows.size() - 1;
  if (session == "servo-approach") {
    const double x = tr.at(last, physics ? "meas_com_x" : "com_x"), y = tr.at(last, physics ? "meas_com_y" : "com_y");
    EXPECT_LT(std::hypot(x - 3.0, y - 1.0), 0.10) << session;
    EXPECT_NEAR(tr.at(last, physics ? "meas_trunk_yaw" : "trunk_yaw"), std::atan2(1.0, 3.0), 0.05) << session;
  }
  EXPECT_EQ(tr.rows[last][tr.col("phase")], "double") << session;
  EXPECT_LT(std::hypot(tr.at(last, "com_vx"), tr.at(last, "com_vy")), 5e-3) << session;
}

TEST_P(Golden, TheSessionWalksAsItsGoldenTraceSays) {
  const std::string name = GetParam();  // SESSION-MODE
  const bool open = name.size() > 10 && name.compare(name.size() - 10, 10, "-open-loop") == 0;
  const std::string session = name.substr(0, name.size() - (open ? 10 : 8));
  const fs::path dir = tempDir(name), at10 = open ? dir : dir / "10hz";
  const int rc = run("run " + kSrc + "/assets/sessions/" + session + ".yaml --trace-rate " + (open ? "10" : "1000") +
                     " --no-plots --quiet" + (open ? " --no-physics" : "") + " --out " + dir.string());
  expectEndsAsMeant(session, dir / "trace.csv", !open);
  if (open) {
    EXPECT_TRUE(rc == 0 || rc == 3) << rc;
  } else {
    EXPECT_EQ(rc, 0);
    expectWalksOnItsPlan(session, dir);
    decimateTo10Hz(dir, at10);
  }
  const fs::path golden = kSrc + "/tests/golden/sessions/" + name;
  EXPECT_EQ(run("diff " + at10.string() + " " + golden.string()), 0) << output("diff " + at10.string() + " " + golden.string());
  fs::remove_all(dir);
}

// A session's name as a test's (gtest takes letters, digits and '_')
std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

// The names in a folder of the source tree, sorted: its entries' (stem: without their extension).
std::vector<std::string> namesIn(const std::string& folder, bool stem) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(kSrc + "/" + folder))
    v.push_back((stem ? e.path().stem() : e.path().filename()).string());
  std::sort(v.begin(), v.end());
  return v;
}

INSTANTIATE_TEST_SUITE_P(EveryShippedSession, Golden, ::testing::ValuesIn(namesIn("tests/golden/sessions", false)), testName);

// The same acceptance on the simulator's own state (--state truth): the golden runs above take
// the default, the robot's own estimate, and the walker keeps its figures on either.
class OnTheTruth : public ::testing::TestWithParam<std::string> {};

TEST_P(OnTheTruth, TheSessionWalksOnItsPlanInPhysics) {
  const std::string session = GetParam();
  const fs::path dir = tempDir(session + "-truth");
  EXPECT_EQ(run("run " + kSrc + "/assets/sessions/" + session + ".yaml --state truth --trace-rate 1000 --no-plots --quiet --out " +
                dir.string()),
            0);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "run.json"))["summary"]["state"]["source"], "truth");
  expectEndsAsMeant(session, dir / "trace.csv", true);
  expectWalksOnItsPlan(session, dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(EveryShippedSession, OnTheTruth, ::testing::ValuesIn(namesIn("assets/sessions", true)), testName);

TEST(Golden, EveryShippedSessionHasBothGoldens) {
  for (const std::string& s : namesIn("assets/sessions", true)) {
    EXPECT_TRUE(fs::exists(kSrc + "/tests/golden/sessions/" + s + "-physics/trace.csv")) << s;
    EXPECT_TRUE(fs::exists(kSrc + "/tests/golden/sessions/" + s + "-open-loop/footsteps.csv")) << s;
  }
}

TEST(Diff, CatchesAOneTickOneColumnChangeAndSaysWhere) {
  const fs::path dir = tempDir("diff");
  const fs::path golden = kSrc + "/tests/golden/sessions/paper-fig3-physics";
  fs::create_directories(dir / "a");
  fs::copy(golden, dir / "a");
  // one field of one row changed by 1e-6: row 51 (t = 5.0), column com_y
  std::ifstream in(golden / "trace.csv");
  std::ofstream out(dir / "a" / "trace.csv");
  int row = 0;
  for (std::string line; std::getline(in, line); ++row) {
    if (row == 51) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", std::stod(f[6]) + 1e-6);  // com_y
      f[6] = buf;
      line.clear();
      for (size_t k = 0; k < f.size(); ++k) line += (k ? "," : "") + f[k];
    }
    out << line << "\n";
  }
  out.close();
  EXPECT_EQ(run("diff " + golden.string() + " " + golden.string()), 0);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string()), 1);
  const nlohmann::json j = nlohmann::json::parse(output("diff --json " + (dir / "a").string() + " " + golden.string()));
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_EQ(j["first"]["column"], "com_y");
  EXPECT_NEAR(j["first"]["t"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(j["columns"]["com_y"]["max"].get<double>(), 1e-6, 1e-8);
  EXPECT_EQ(j["columns"]["com_x"]["max"], 0.0);
  // within a looser tolerance for that column, or only other columns compared: the same
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --tol com_y=1e-5"), 0);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --tol 'com_*=1e-5'"), 0);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --columns com_x,cop_y"), 0);
  const std::string text = output("diff " + (dir / "a").string() + " " + golden.string());
  EXPECT_NE(text.find("first past tolerance: t = 5, com_y"), std::string::npos) << text;
  EXPECT_NE(text.find("DIFFERENT"), std::string::npos);
  // bad input: 2
  EXPECT_EQ(run("diff " + (dir / "a").string() + " /nonexistent"), 2);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --tol com_y"), 2);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --columns bogus"), 2);
  fs::remove_all(dir);
}

void copyButLastLine(const fs::path& from, const fs::path& to) {
  std::ifstream in(from);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ofstream out(to);
  for (size_t k = 0; k + 1 < lines.size(); ++k) out << lines[k] << "\n";
}

TEST(Diff, ARunThatEndsEarlierOrStepsDifferentlyIsDifferent) {
  const fs::path dir = tempDir("diff-end");
  const fs::path golden = kSrc + "/tests/golden/sessions/paper-fig4-slow-open-loop";
  fs::create_directories(dir / "a");
  fs::copy(golden, dir / "a");
  copyButLastLine(golden / "trace.csv", dir / "a" / "trace.csv");  // the last row gone: it ends apart
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string()), 1);
  fs::copy_file(golden / "trace.csv", dir / "a" / "trace.csv", fs::copy_options::overwrite_existing);
  copyButLastLine(golden / "footsteps.csv", dir / "a" / "footsteps.csv");  // one footstep fewer
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string()), 1);
  fs::remove_all(dir);
}

}  // namespace
