// The visual servo (app/visual_servo.h) in physics and open loop: from a grid of starts the
// robot ends on its goal by the ground truth, standing, with a clean camera and with a noisy,
// late one; it takes at most 16 steps from 3 m straight ahead; sway cancellation halves the
// error at the walking frequencies; a marker hidden by an occluder is searched for and found
// again, one never seen leaves the robot standing; bad world: and servo: input is refused
// naming the file, line and field.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "app/run.h"
#include "app/session.h"
#include "app/visual_servo.h"
#include "acceptance.h"
#include "cli_helpers.h"
#include "sim/driver.h"

namespace walksim {
namespace {

using walksim_test::kSrc;

struct Start {
  double distance, bearing_deg, marker_yaw_deg;  // the marker from the robot's start; its turn from facing it
  bool noisy = false;                            // the camera with 2 grey levels of noise, 2 frames late
};

std::string nameOf(const ::testing::TestParamInfo<Start>& i) {
  auto n = [](double v) { return (v < 0 ? "m" : "") + std::to_string(static_cast<int>(std::lround(std::abs(v)))); };
  return "at" + n(i.param.distance) + "m_bearing" + n(i.param.bearing_deg) + "_turned" + n(i.param.marker_yaw_deg) +
         (i.param.noisy ? "_noisy_late" : "_clean");
}

std::string servoSession(const Start& s, const std::string& servo_extra = "") {
  const double b = s.bearing_deg * M_PI / 180.0;
  std::ostringstream y;
  y << "duration: 25\nworld:\n  markers:\n    - {id: 5, size: 0.3, pose: [" << s.distance * std::cos(b) << ", "
    << s.distance * std::sin(b) << ", 1.4, " << s.bearing_deg + 180 + s.marker_yaw_deg << "]}\n"
    << "servo: {marker: 5, goal: {distance: 1.0}" << servo_extra << "}\n";
  return y.str();
}

// What a servo run ended with, by the ground truth.
struct Outcome {
  bool fell = false, reached = false;
  double reached_at = -1, error = 1e9, yaw_error_deg = 1e9, com_speed = 1e9;
  bool both_feet_down = false;
  size_t steps = 0;
  std::vector<std::string> events;
};

// The servo.csv of the running test (its own: ctest runs tests side by side).
std::string servoCsv() {
  std::string name = testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return testing::TempDir() + "walksim-servo-" + name + ".csv";
}

// watch: called after every tick.
Outcome runServo(const std::string& yaml, const std::string& robot, bool physics = true, double duration = -1,
                 const std::function<void(const Simulation&, const VisualServo&)>& watch = {}) {
  Session session = parseSession(yaml, "servo-test.yaml");
  if (duration > 0) session.duration = duration;
  RunOptions o;
  o.robot_path = robot.empty() ? kSrc + "/assets/robots/walksim_humanoid.yaml" : robot;
  o.physics = physics;
  const WalkerSetup w = readWalkerSetup(o);
  SimulationOptions so = simulationOptions(o);
  so.world = &session.world;
  Simulation sim(physics ? w.robot.get() : nullptr, w.params, so);
  VisualServo servo(session, sim, *w.robot, servoCsv());
  DriveOptions d;
  d.last_tick = std::llround(session.duration / w.params.control_dt);
  // done once the goal has been held reached for 3 s (the robot has stopped by then), or at the session's end
  double reached = -1;
  d.stop = [&] {
    if (!servo.state().reached) reached = -1;
    else if (reached < 0) reached = sim.last().t;
    return reached >= 0 && sim.last().t > reached + 3.0;
  };
  struct Watch : Sink {
    const VisualServo& servo;
    const std::function<void(const Simulation&, const VisualServo&)>& watch;
    Watch(const VisualServo& s, const std::function<void(const Simulation&, const VisualServo&)>& w) : servo(s), watch(w) {}
    void onTick(const Simulation& sim, const Tick&) override {
      if (watch) watch(sim, servo);
    }
  } watcher(servo, watch);
  drive(sim, servo, watcher, d);
  Outcome out;
  out.fell = sim.fallen();
  nlohmann::json j;
  servo.report(j);
  for (const auto& e : j["servo"]["events"]) {
    out.events.push_back(e["event"].get<std::string>());
    if (out.events.back().rfind("goal reached", 0) == 0 && !out.reached) {
      out.reached = true;
      out.reached_at = e["t"];
    }
  }
  // the goal by the truth, from the real soles (open loop: the planned ones)
  const Marker& m = session.world.markers[0];
  const Eigen::Vector3d n = m.pose().linear().col(2);
  const Eigen::Vector2d goal = m.centre.head<2>() + session.servo->distance * n.head<2>().normalized();
  const FrameState& f = sim.record();
  Eigen::Vector4d sole[2];
  for (int k = 0; k < 2; ++k)
    sole[k] = physics ? f.meas_sole[k] : Eigen::Vector4d(f.foot[k].x, f.foot[k].y, f.foot[k].z, f.foot[k].yaw);
  const double yaw = std::atan2(std::sin(sole[0][3]) + std::sin(sole[1][3]), std::cos(sole[0][3]) + std::cos(sole[1][3]));
  out.error = (goal - 0.5 * (sole[0].head<2>() + sole[1].head<2>())).norm();
  const double goal_yaw = std::atan2(-n.y(), -n.x());
  out.yaw_error_deg = std::abs(std::remainder(goal_yaw - yaw, 2 * M_PI)) * 180.0 / M_PI;
  out.com_speed = physics ? f.meas_com_vel.norm() : f.com_vel.norm();
  out.both_feet_down = physics ? (f.contact_fz[0] > 50 && f.contact_fz[1] > 50) : f.phase == walker::Phase::Double;
  out.steps = sim.walker().footsteps().size() - 2;
  return out;
}

class ServoGrid : public ::testing::TestWithParam<Start> {};

TEST_P(ServoGrid, TheRobotEndsWithinTwoCentimetresAndTwoDegreesOfTheGoalStandingInAtMost25Seconds) {
  const Start s = GetParam();
  const Outcome r = runServo(servoSession(s), s.noisy ? kSrc + "/tests/assets/humanoid_noisy_camera.yaml" : "");
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.reached) << "the servo never said it was there";
  EXPECT_LE(r.reached_at, 25.0);
  EXPECT_LT(r.error, 0.02) << "the feet's middle " << r.error << " m from the goal";
  EXPECT_LT(r.yaw_error_deg, 2.0);
  EXPECT_TRUE(r.both_feet_down) << "standing";
  EXPECT_LT(r.com_speed, 0.01) << "standing still";
  testing::Test::RecordProperty("error_m", std::to_string(r.error));
  testing::Test::RecordProperty("reached_s", std::to_string(r.reached_at));
}

// distances 2-4 m, bearings within 30 degrees, the marker turned up to 45 degrees, each start
// with a clean camera and with a noisy (2 grey levels) one two frames late
std::vector<Start> grid() {
  const Start clean[] = {{2, -30, 45}, {2, 30, -45}, {3, 0, 45}, {3, 0, -45}, {4, 30, 45},
                         {4, -25, -45}, {3, 20, 0},  {4, -15, 30}, {3, 0, 0}};
  std::vector<Start> v;
  for (const bool noisy : {false, true})
    for (Start s : clean) {
      s.noisy = noisy;
      v.push_back(s);
    }
  return v;
}
INSTANTIATE_TEST_SUITE_P(Starts, ServoGrid, ::testing::ValuesIn(grid()), nameOf);

TEST(Servo, FromThreeMetresStraightAheadInAtMostSixteenSteps) {
  const Outcome r = runServo(walksim_test::slurp(kSrc + "/assets/sessions/servo-marker-ahead.yaml"), "");
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.steps, 16u);
  EXPECT_LT(r.error, 0.02);
}

TEST(Servo, TheLawConvergesOnTheWalkerOpenLoop) {
  const Outcome r = runServo(servoSession({3, 20, 30, false}), "", false);
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.error, 0.02) << "the planned feet's middle from the goal";
  EXPECT_LT(r.yaw_error_deg, 2.0);
}

// The amplitude of a servo.csv column at frequency f [Hz] over [t0, t1], its trend removed.
double amplitude(const std::string& csv, const std::string& column, double f, double t0, double t1) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  const size_t col = std::find(names.begin(), names.end(), column) - names.begin();
  std::vector<double> t, y;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) v.push_back(std::stod(line));
    if (v[0] >= t0 && v[0] <= t1 && v[1] == 1) {
      t.push_back(v[0]);
      y.push_back(v[col]);
    }
  }
  const double n = static_cast<double>(t.size());
  double mt = 0, my = 0;
  for (size_t k = 0; k < t.size(); ++k) mt += t[k] / n, my += y[k] / n;
  double stt = 0, sty = 0;
  for (size_t k = 0; k < t.size(); ++k) stt += (t[k] - mt) * (t[k] - mt), sty += (t[k] - mt) * (y[k] - my);
  double re = 0, im = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double r = y[k] - my - sty / stt * (t[k] - mt);
    re += 2 * r * std::cos(2 * M_PI * f * t[k]) / n;
    im += 2 * r * std::sin(2 * M_PI * f * t[k]) / n;
  }
  return std::hypot(re, im);
}

TEST(Servo, SwayCancellationHalvesTheErrorsSwayComponents) {
  const std::string ahead = walksim_test::slurp(kSrc + "/assets/sessions/servo-marker-ahead.yaml");
  const std::string csv = servoCsv();
  double with[3], without[3];
  for (const bool cancel : {true, false}) {
    std::string yaml = ahead;
    if (!cancel) yaml.replace(yaml.find("goal: {distance: 1.0}"), 21, "goal: {distance: 1.0}, sway_cancel: false");
    runServo(yaml, "", true, 8.0);
    double* a = cancel ? with : without;
    // while it walks at full speed: the sway sideways at half the step frequency, forward at it
    a[0] = amplitude(csv, "err_y", 1.0 / 1.6, 1.5, 7.5);
    a[1] = amplitude(csv, "err_x", 1.0 / 0.8, 1.5, 7.5);
    a[2] = amplitude(csv, "err_yaw", 1.0 / 1.6, 1.5, 7.5);
  }
  const char* what[] = {"sideways at 0.625 Hz", "forward at 1.25 Hz", "heading at 0.625 Hz"};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(with[k], 0.5 * without[k]) << what[k] << ": " << with[k] << " with, " << without[k] << " without";
    std::printf("sway cancellation, the servo's error %s: %.2f with, %.2f without [mm or mrad]\n", what[k], 1e3 * with[k],
                1e3 * without[k]);
    testing::Test::RecordProperty(std::string("with_") + std::to_string(k), std::to_string(with[k]));
    testing::Test::RecordProperty(std::string("without_") + std::to_string(k), std::to_string(without[k]));
  }
}

TEST(Servo, AMarkerHiddenByAnOccluderIsSearchedForFoundAgainAndReached) {
  const Outcome r = runServo(walksim_test::slurp(kSrc + "/assets/sessions/servo-marker-lost.yaml"), "");
  const auto has = [&](const std::string& prefix) {
    for (const auto& e : r.events)
      if (e.rfind(prefix, 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(has("marker 11 lost"));
  EXPECT_TRUE(has("marker 11 seen again"));
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.error, 0.015);  // its stopping steps left it 2 cm away; standing, it walked on to the goal
  EXPECT_FALSE(r.fell);
}

TEST(Servo, AMarkerNeverSeenLeavesTheRobotStandingAndSaysSo) {
  // behind the robot: no look about finds it
  const Outcome r = runServo(servoSession({3, 180, 0, false}), "", true, 15.0);
  ASSERT_FALSE(r.events.empty());
  EXPECT_NE(r.events.back().find("never seen"), std::string::npos) << r.events.back();
  EXPECT_FALSE(r.reached);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.both_feet_down);
  EXPECT_LT(r.com_speed, 0.01);
  // and the run says so and ends well (exit 0)
  const std::string file = testing::TempDir() + "walksim-never-seen.yaml";
  std::ofstream(file) << servoSession({3, 180, 0, false});
  const auto [rc, err] = walksim_test::runCapturing("run " + file + " --no-plots --quiet --out " + testing::TempDir() + "walksim-never-seen");
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("never seen"), std::string::npos) << err;
}

// The default robot with its camera's shutter open `exposure` seconds before each frame (motion
// blur, 4 renders), as a description file in the test's folder.
std::string blurredRobot(double exposure) {
  std::string y = walksim_test::slurp(kSrc + "/tests/assets/humanoid_noisy_camera.yaml");
  const auto swap = [&y](const std::string& from, const std::string& to) {
    const size_t at = y.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) y.replace(at, from.size(), to);
  };
  swap("camera: {link: camera, noise: 2, latency_frames: 2}", "camera: {link: camera, exposure: " + std::to_string(exposure) + "}");
  swap("urdf: ../../assets/", "urdf: " + kSrc + "/assets/");
  const std::string file = testing::TempDir() + "walksim-blurred-camera.yaml";
  std::ofstream(file) << y;
  return file;
}

// An image's sharpness: the variance of its grey levels' Laplacian.
double sharpness(const cv::Mat& bgr) {
  cv::Mat grey, lap;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Laplacian(grey, lap, CV_64F);
  cv::Scalar mean, sd;
  cv::meanStdDev(lap, mean, sd);
  return sd[0] * sd[0];
}

// Motion blur (camera.exposure): a frame is the mean of renders over its exposure. Still, it is
// the sharp render itself; walking, the camera moves and sways over the exposure, and the frame
// is less sharp than the render at its instant; and the servo still walks to its goal.
TEST(Servo, AMotionBlurredCameraBlursWhileItMovesAndTheServoStillReachesTheGoal) {
  int64_t frames = 0;
  double first_difference = -1, sharp = 0, blurred = 0;
  int walking = 0;
  const Outcome r = runServo(walksim_test::slurp(kSrc + "/assets/sessions/servo-marker-ahead.yaml"), blurredRobot(0.03), true, -1,
                             [&](const Simulation& sim, const VisualServo& servo) {
                               if (servo.frames() == frames) return;
                               frames = servo.frames();
                               const cv::Mat &img = servo.lastCapture(), &at = servo.lastSharp();
                               ASSERT_EQ(img.size(), at.size());
                               if (frames == 1) first_difference = cv::norm(img, at, cv::NORM_INF);
                               const double t = sim.last().t;
                               if (t > 2.0 && t < 7.0) sharp += sharpness(at), blurred += sharpness(img), ++walking;
                             });
  EXPECT_EQ(first_difference, 0.0) << "the first frame, the robot still: the blurred frame is the sharp one";
  ASSERT_GT(walking, 100);
  std::printf("walking, a 30 ms exposure: sharpness (Laplacian variance) %.1f blurred, %.1f sharp (%.0f%%)\n",
              blurred / walking, sharp / walking, 100 * blurred / sharp);
  EXPECT_LT(blurred, 0.9 * sharp);
  EXPECT_TRUE(r.reached);
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.error, 0.02);
  EXPECT_LT(r.yaw_error_deg, 2.0);
}

TEST(Servo, BadWorldAndServoInputExitsTwoNamingTheFileLineAndField) {
  const std::string dir = testing::TempDir();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"duration: 5\nworld:\n  markers:\n    - {id: 5, size: 0.3, pose: [3, 0, 1.4, 180]}\nservo: {marker: 9}\n",
       ":5: marker: no marker 9 in world.markers (placed: 5)"},
      {"duration: 5\nworld:\n  markers:\n    - {id: 5, size: 0, pose: [3, 0, 1.4, 180]}\n",
       ":4: size: expected a printed side of more than 0"},
      {"duration: 5\nworld:\n  markers:\n    - {id: 5, size: -0.2, pose: [3, 0, 1.4, 180]}\n",
       ":4: size: expected a printed side of more than 0"},
      {"duration: 5\nworld:\n  markers:\n    - {id: 50, size: 0.3, pose: [3, 0, 1.4, 180]}\n",
       ":4: id: expected a whole number from 0 to 49"},
      {"duration: 5\nworld:\n  markers:\n    - {id: 5, size: 0.3, pose: [3, 0, 1.4]}\n", ":4: pose: expected [x, y, z, yaw_deg]"},
      {"duration: 5\nworld:\n  boxes:\n    - {size: [1, 1], pose: [3, 0, 1, 0]}\n", ":4: size: expected [x, y, z] [m]"},
      {"duration: 5\nservo: {marker: 1}\n", ":2: marker: no marker 1 in world.markers (none placed)"},
      {"duration: 5\nworld:\n  markers:\n    - {id: 5, size: 0.3, pose: [3, 0, 1.4, 180]}\nservo: {marker: 5, goal: {distance: -1}}\n",
       ":5: distance: expected 0.3 to 20 m"},
      {"duration: 5\nworld:\n  markers:\n    - {id: 5, size: 0.3, pose: [3, 0, 1.4, 180]}\nservo: {marker: 5, speed: 1}\n",
       ":5: unknown key 'speed' in 'servo'"},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    const std::string file = dir + "walksim-bad-servo-" + std::to_string(k) + ".yaml";
    std::ofstream(file) << cases[k].first;
    const auto [rc, err] = walksim_test::runCapturing("run " + file + " --no-plots --quiet --out " + dir + "walksim-bad-servo");
    EXPECT_EQ(rc, 2) << cases[k].first;
    EXPECT_NE(err.find(file + cases[k].second), std::string::npos) << err << "\nexpected: " << cases[k].second;
  }
  // a servo on a robot with no camera: the session's servo line, and the robot named
  const std::string file = dir + "walksim-servo-no-camera.yaml";
  std::ofstream(file) << servoSession({3, 0, 0, false});
  const auto [rc, err] = walksim_test::runCapturing("run " + file + " --no-plots --quiet --out " + dir +
                                                    "walksim-bad-servo --robot " + kSrc +
                                                    "/assets/robots/walksim_cadbot/urdf/walksim_cadbot.yaml");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find(file + ":5: servo: the robot"), std::string::npos) << err;
  EXPECT_NE(err.find("has no camera"), std::string::npos) << err;
}

}  // namespace
}  // namespace walksim
