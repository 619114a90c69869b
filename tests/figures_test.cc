// The figures from a small run fixture written here (a constant walk whose values are known):
// `walksim plot DIR` draws each curve where its value says, and the live run's figures are
// the ones `walksim plot` redraws from the run's files.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "telemetry/png.h"

#include "sim/simulation.h"
#include "telemetry/trace_sink.h"

#include "tests/acceptance.h"
#include "tests/cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using walksim_test::kSrc;
using walksim_test::run;

// A 4 s run, open loop: the reference 0.3 m/s forward, the CoM at 0.1 m/s, feet side by side.
fs::path writeFixture() {
  const fs::path dir = fs::temp_directory_path() / ("walksim-figures-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  walksim::Simulation sim(nullptr, walker::WalkerParams{});
  const auto cols = telemetry::TraceSink::columns(sim);
  std::ofstream trace(dir / "trace.csv");
  for (size_t k = 0; k < cols.size(); ++k) trace << (k ? "," : "") << cols[k];
  trace << "\n";
  for (int n = 0; n <= 400; ++n) {
    const double t = n * 0.01;
    for (size_t k = 0; k < cols.size(); ++k) {
      const std::string& c = cols[k];
      std::string v = "0";
      if (c == "t") v = std::to_string(t);
      else if (c == "phase") v = "double";
      else if (c == "qp_status" || c == "yaw_qp_status") v = "optimal";
      else if (c == "ref_vx") v = "0.3";
      else if (c == "com_vx") v = "0.1";
      else if (c == "com_x" || c == "cop_x") v = std::to_string(0.1 * t);
      else if (c == "com_z") v = "0.8";
      else if (c == "lfoot_y") v = "0.1";
      else if (c == "rfoot_y") v = "-0.1";
      else if (c == "lcontact" || c == "rcontact") v = "1";
      else if (c.rfind("next", 0) == 0) v = "";
      trace << (k ? "," : "") << v;
    }
    trace << "\n";
  }
  std::ofstream(dir / "footsteps.csv") << "index,foot,t_liftoff,t_touchdown,x,y,yaw\n0,left,,0,0,0.1,0\n1,right,,0,0,-0.1,0\n";
  nlohmann::json j = {{"session", {{"name", "fixture"}}},
                      {"params", {{"foot_length", 0.22}, {"foot_width", 0.14}, {"N", 16}, {"T", 0.1}}}};
  std::ofstream(dir / "run.json") << j.dump();
  return dir;
}

// The rows of the image where pixels of this colour are.
std::vector<int> rowsOf(const cv::Mat& img, const cv::Vec3b& color, int& count) {
  std::vector<int> rows;
  count = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols - 300; ++u)  // left of the legend
      if (img.at<cv::Vec3b>(v, u) == color) {
        ++count;
        if (rows.empty() || rows.back() != v) rows.push_back(v);
      }
  return rows;
}

TEST(Figures, EachCurveOfASmallFixtureIsWhereItsValueSays) {
  const fs::path dir = writeFixture();
  ASSERT_EQ(run("plot " + dir.string()), 0);
  for (const char* f : {"topview.png", "velocity.png", "orientation.png", "fig4-forward-speed.png",
                        "fig7-lateral-speed.png", "cop-in-sole.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "cop-measured.png"));  // open loop: nothing measured
  const cv::Mat fig4 = telemetry::readPng((dir / "fig4-forward-speed.png").string());
  ASSERT_FALSE(fig4.empty());
  // two horizontal lines across the plot: the CoM (red, 0.1) below the reference (blue, 0.3),
  // with the axes' 0.1 m/s steps between them
  int red_n = 0, blue_n = 0;
  const std::vector<int> red = rowsOf(fig4, cv::Vec3b(30, 30, 220), red_n);
  const std::vector<int> blue = rowsOf(fig4, cv::Vec3b(200, 80, 30), blue_n);
  ASSERT_FALSE(red.empty());
  ASSERT_FALSE(blue.empty());
  EXPECT_LE(red.back() - red.front(), 2);  // flat
  EXPECT_LE(blue.back() - blue.front(), 2);
  EXPECT_GT(red_n, 1500);  // across the plot, two pixels thick
  EXPECT_GT(blue_n, 1500);
  EXPECT_GT(red.front(), blue.back() + 100);  // 0.1 lies well below 0.3
  // in the top view the CoM's red line runs along x at y = 0, between the feet
  const cv::Mat top = telemetry::readPng((dir / "topview.png").string());
  int top_n = 0;
  const std::vector<int> com = rowsOf(top, cv::Vec3b(30, 30, 220), top_n);
  ASSERT_FALSE(com.empty());
  EXPECT_LE(com.back() - com.front(), 2);
  EXPECT_NEAR(0.5 * (com.front() + com.back()), 0.5 * (50 + top.rows - 60), 3.0);  // y = 0 mid-plot
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Figures, TheLiveRunsFiguresAreThoseRedrawnFromItsFiles) {
  const fs::path dir = fs::temp_directory_path() / ("walksim-figures-live-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(run("run " + kSrc + "/assets/sessions/paper-fig4-slow.yaml --out " + dir.string()), 0);
  const fs::path again = dir / "again";
  fs::create_directories(again);
  for (const char* f : {"trace.csv", "footsteps.csv", "run.json"}) fs::copy_file(dir / f, again / f);
  ASSERT_EQ(run("plot " + again.string()), 0);
  for (const char* f : {"topview.png", "velocity.png", "orientation.png", "fig4-forward-speed.png",
                        "fig7-lateral-speed.png", "cop-in-sole.png", "cop-measured.png"}) {
    const cv::Mat a = telemetry::readPng((dir / f).string()), b = telemetry::readPng((again / f).string());
    ASSERT_FALSE(a.empty()) << f;
    ASSERT_EQ(a.size(), b.size()) << f;
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << f;
  }
  fs::remove_all(dir);
}

// A push's recovery figures (push-recovery.png, push-recovery-dcm.png): drawn for a run with a
// push, live and redrawn from its files alike; not for a run without one. With the measured state
// in the MPC (beyond a 1 cm band: this push is within the default 10 cm) the footsteps it
// previews move across the push, and the figure has both plans.
TEST(Figures, APushsRecoveryIsDrawnLiveAndFromItsFilesAlike) {
  const fs::path dir = fs::temp_directory_path() / ("walksim-figures-push-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path session = dir / "push.yaml";  // 8 N s to the left in right single support
  std::ofstream(session) << "duration: 6.0\nevents:\n  - {t: 0.0, set: {vx: 0.2}}\n"
                            "  - {t: 3.1, push: {force: [0, 80, 0], duration: 0.1}}\n";
  const fs::path config = dir / "band.yaml";
  std::ofstream(config) << "com_feedback_band: 0.01\n";
  ASSERT_EQ(run("run " + session.string() + " --com-feedback --config " + config.string() + " --quiet --out " +
                (dir / "run").string()),
            0);
  const fs::path live = dir / "run";
  const fs::path again = dir / "again";
  fs::create_directories(again);
  for (const char* f : {"trace.csv", "footsteps.csv", "run.json"}) fs::copy_file(live / f, again / f);
  ASSERT_EQ(run("plot " + again.string()), 0);
  for (const char* f : {"push-recovery.png", "push-recovery-dcm.png"}) {
    const cv::Mat a = telemetry::readPng((live / f).string()), b = telemetry::readPng((again / f).string());
    ASSERT_FALSE(a.empty()) << f;
    ASSERT_EQ(a.size(), b.size()) << f;
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << f;
  }
  // the previewed landing before the push (3.1 s) and 0.25 s after it: 5 cm further left
  const walksim_test::Trace tr(live / "trace.csv");
  size_t before = 1, after = 0;
  for (size_t r = 1; r < tr.rows.size(); ++r) {  // (row 0: the header)
    if (tr.at(r, "t") < 3.1 - 1e-9) before = r;
    if (!after && tr.at(r, "t") >= 3.35 - 1e-9) after = r;
  }
  ASSERT_EQ(tr.rows[before][tr.col("next1_foot")], tr.rows[after][tr.col("next1_foot")]);
  EXPECT_GT(std::hypot(tr.at(after, "next1_x") - tr.at(before, "next1_x"), tr.at(after, "next1_y") - tr.at(before, "next1_y")),
            0.03);
  fs::remove_all(dir);
  // no push, no push figures
  ASSERT_EQ(run("run " + kSrc + "/assets/sessions/stand.yaml --quiet --out " + dir.string()), 0);
  EXPECT_FALSE(fs::exists(dir / "push-recovery.png"));
  fs::remove_all(dir);
}

}  // namespace
