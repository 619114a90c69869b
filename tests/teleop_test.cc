// Driving by keyboard: the key mapping and the ramps, key events in sessions, and `walksim
// teleop` in a real pseudo-terminal (tmux): the status line, the terminal restored after a
// quit, SIGINT and SIGTERM, and a recorded session replaying to the identical trace.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "app/session.h"
#include "sim/teleop.h"
#include "telemetry/trace_reader.h"
#include "tests/cli_helpers.h"

namespace walksim {
namespace {

namespace fs = std::filesystem;

TEST(KeyTeleop, EachPressStepsTheTargetWithinItsBounds) {
  KeyTeleop k;  // ros layout: steps 0.05, 0.025, 0.1; bounds 0.3 (0.15 back), 0.1, 0.5
  k.press("up");
  k.press("i");
  EXPECT_DOUBLE_EQ(k.target().vx, 0.1);
  for (int n = 0; n < 10; ++n) k.press("up");
  EXPECT_DOUBLE_EQ(k.target().vx, 0.3);  // clamped
  k.press("j");
  EXPECT_DOUBLE_EQ(k.target().wz, 0.1);
  k.press("L");  // shift: sideways right instead of turning
  EXPECT_DOUBLE_EQ(k.target().vy, -0.025);
  EXPECT_DOUBLE_EQ(k.target().wz, 0.1);
  k.press("o");  // forward while turning right
  EXPECT_DOUBLE_EQ(k.target().wz, 0.0);
  for (int n = 0; n < 20; ++n) k.press(",");
  EXPECT_DOUBLE_EQ(k.target().vx, -0.15);  // backwards: half the forward bound
  k.press("k");
  EXPECT_EQ(k.target().vx, 0.0);
  EXPECT_EQ(k.target().vy, 0.0);
  EXPECT_EQ(k.target().wz, 0.0);
  k.press("q");  // all speeds 10% up: the increments too
  k.press("up");
  EXPECT_NEAR(k.target().vx, 0.055, 1e-12);
  k.press("x");  // linear only down
  k.press("left");
  EXPECT_NEAR(k.target().wz, 0.11, 1e-12);
  EXPECT_FALSE(k.knows("f"));
  k.press("f");  // unknown: nothing
  EXPECT_NEAR(k.target().vx, 0.055 * 0.9, 1e-12);
}

TEST(KeyTeleop, TheWasdLayoutAndSpace) {
  TeleopParams p;
  p.keys = "wasd";
  KeyTeleop k(p);
  EXPECT_TRUE(k.knows("w"));
  EXPECT_FALSE(k.knows("i"));
  k.press("w");
  k.press("q");  // sideways left here, not a speed scale
  k.press("d");
  EXPECT_DOUBLE_EQ(k.target().vx, 0.05);
  EXPECT_DOUBLE_EQ(k.target().vy, 0.025);
  EXPECT_DOUBLE_EQ(k.target().wz, -0.1);
  k.press("space");
  EXPECT_EQ(k.target().vx, 0.0);
}

TEST(KeyTeleop, TheCommandRampsUnderItsAccelerationLimits) {
  KeyTeleop k;
  for (int n = 0; n < 4; ++n) k.press("up");  // target 0.2 m/s
  k.press("left");                           // 0.1 rad/s
  const double dt = 0.001;
  double prev = 0.0;
  int ticks = 0;
  while (k.command().vx < 0.2 && ticks < 10000) {
    k.step(dt);
    EXPECT_LE(k.command().vx - prev, 0.5 * dt + 1e-15);  // 0.5 m/s^2
    prev = k.command().vx;
    ++ticks;
  }
  EXPECT_EQ(ticks, 400);  // 0.2 m/s at 0.5 m/s^2
  EXPECT_DOUBLE_EQ(k.command().wz, 0.1);  // reached long before, at 1 rad/s^2
  k.step(dt);
  EXPECT_DOUBLE_EQ(k.command().vx, 0.2);  // and held
  k.set({0.05, 0.0, 0.0});                // a session's set: at once
  EXPECT_EQ(k.step(dt).vx, 0.05);
}

TEST(SessionKeys, PressesAndHeldKeysRampTheCommand) {
  const Session s = parseSession(
      "duration: 3.0\nteleop: {keys: ros, repeat: 0.2}\nevents:\n"
      "  - {t: 0.5, key: up}\n  - {t: 1.0, key: {name: j, hold: 0.5}}\n  - {t: 2.0, key: \",\"}\n",
      "s.yaml");
  ASSERT_EQ(s.events.size(), 5u);  // up, j at 1.0 1.2 1.4, comma
  EXPECT_EQ(s.events[0].key, "up");
  EXPECT_EQ(s.events[1].key, "j");
  EXPECT_DOUBLE_EQ(s.events[2].t, 1.2);
  EXPECT_DOUBLE_EQ(s.events[3].t, 1.4);
  EXPECT_EQ(s.events[4].key, ",");
  SessionPlayer play(s, 0.001);
  walker::VelocityCommand c;
  for (int n = 0; n <= 3000; ++n) c = play.commandAt(n * 0.001);
  EXPECT_DOUBLE_EQ(c.vx, 0.0);   // up, then back: 0.05 - 0.05
  EXPECT_NEAR(c.wz, 0.3, 1e-12);  // three presses of j, ramped there
}

// walksim teleop in a tmux pane: keys sent as a person would, the screen read back.
class TmuxTeleop : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("walksim-teleop-" + std::to_string(::getpid()));
  std::string session = "walksim-test-" + std::to_string(::getpid());
  void SetUp() override {
    if (std::system("tmux -V > /dev/null 2>&1") != 0) GTEST_SKIP() << "tmux is not installed";
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    std::system(("tmux kill-session -t " + session + " > /dev/null 2>&1").c_str());
    fs::remove_all(dir);
  }
  // Starts walksim ARGS in a pane; after it ends the pane records its exit code and the
  // terminal's mode (stty) into files.
  // (env: a prefix such as "env DISPLAY=:70 ")
  void start(const std::string& args, const std::string& env = "") { startCommand(env + walksim_test::kBin + " " + args); }
  // The same for a whole command line (no single quotes in it).
  void startCommand(const std::string& command) {
    const std::string inner = command + "; echo $? > " + (dir / "rc").string() + "; stty -a > " + (dir / "stty").string() +
                              "; sleep 30";
    ASSERT_EQ(std::system(("tmux new-session -d -s " + session + " -x 200 -y 24 '" + inner + "'").c_str()), 0);
  }
  void keys(const std::string& k) { std::system(("tmux send-keys -t " + session + " " + k).c_str()); }
  std::string screen() {
    const std::string f = (dir / "pane").string();
    std::system(("tmux capture-pane -p -t " + session + " > " + f).c_str());
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Waits until the pane's command has ended; its exit code.
  int waitEnd(double seconds = 30) {
    for (int k = 0; k < seconds * 10 && !fs::exists(dir / "stty"); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ifstream in(dir / "rc");
    int rc = -1;
    in >> rc;
    return rc;
  }
  // stty -a after the session: canonical input, echo and signals on again (not -icanon ...)
  bool terminalRestored() {
    std::ifstream in(dir / "stty");
    std::set<std::string> flags;
    for (std::string w; in >> w;) flags.insert(w);
    return flags.count("icanon") && flags.count("echo") && flags.count("isig") && !flags.count("-icanon");
  }
  void sleep(double s) { std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(s * 1000))); }
};

TEST_F(TmuxTeleop, KeysDriveItTheStatusLineShowsItAndTheRecordReplaysToTheIdenticalTrace) {
  start("teleop --no-physics --out " + (dir / "live").string() + " --record " + (dir / "rec.yaml").string());
  sleep(1.0);
  keys("Up");
  sleep(0.2);
  keys("Up i");
  sleep(0.8);
  keys("j");
  sleep(1.2);
  const std::string mid = screen();
  EXPECT_NE(mid.find("ref vx +0.15"), std::string::npos) << mid;  // three forward presses, ramped there
  EXPECT_NE(mid.find("wz +0.10"), std::string::npos) << mid;
  EXPECT_NE(mid.find("steps"), std::string::npos) << mid;
  keys("space");
  sleep(0.5);
  keys("Escape");
  EXPECT_EQ(waitEnd(), 0);
  EXPECT_TRUE(terminalRestored());
  ASSERT_TRUE(fs::exists(dir / "live" / "run.json"));
  ASSERT_EQ(walksim_test::run("run " + (dir / "rec.yaml").string() + " --no-physics --out " + (dir / "replay").string()), 0);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string live = slurp(dir / "live" / "trace.csv");
  EXPECT_GT(live.size(), 1000u);
  EXPECT_EQ(live, slurp(dir / "replay" / "trace.csv"));
  EXPECT_EQ(slurp(dir / "live" / "footsteps.csv"), slurp(dir / "replay" / "footsteps.csv"));
}

TEST_F(TmuxTeleop, APushKeyPushesInPhysicsAndTheRecordReplaysIt) {
  // in physics: forward, then 6 (a push to the robot's right) -- recorded as a key and replayed
  // to the identical trace; the push is in it (the CoM's sideways speed)
  start("teleop --no-plots --out " + (dir / "live").string() + " --record " + (dir / "rec.yaml").string());
  sleep(1.0);
  keys("Up");
  sleep(1.5);
  keys("6");
  sleep(1.0);
  keys("Escape");
  EXPECT_EQ(waitEnd(), 0);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_NE(slurp(dir / "rec.yaml").find("key: \"6\""), std::string::npos) << slurp(dir / "rec.yaml");
  ASSERT_EQ(walksim_test::run("run " + (dir / "rec.yaml").string() + " --no-plots --out " + (dir / "replay").string()), 0);
  EXPECT_EQ(slurp(dir / "live" / "trace.csv"), slurp(dir / "replay" / "trace.csv"));
  const auto t = telemetry::CsvTable::load((dir / "live" / "trace.csv").string());
  double fastest_right = 0;
  for (size_t r = 0; r < t.rows(); ++r) fastest_right = std::min(fastest_right, t.number(r, t.column("meas_com_vy")));
  EXPECT_LT(fastest_right, -0.2) << "no push to the right";  // 15 N s on 58.65 kg: 0.26 m/s
}

TEST_F(TmuxTeleop, IntoAFileOrOnADumbTerminalTheStatusLineHasNoEscapeCodes) {
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  // standard output into a file: plain lines, the help and the final status line only
  start("teleop --no-physics --no-plots --out " + (dir / "file").string() + " > " + (dir / "log.txt").string());
  sleep(1.0);
  keys("Up");
  sleep(1.0);
  keys("h");
  sleep(0.3);
  keys("Escape");
  EXPECT_EQ(waitEnd(), 0);
  const std::string log = bytes(dir / "log.txt");
  EXPECT_EQ(log.find('\r'), std::string::npos) << log;
  EXPECT_EQ(log.find('\033'), std::string::npos) << log;
  EXPECT_EQ(log.rfind("walksim teleop: arrows", 0), 0u) << log;
  EXPECT_NE(log.find("\nt "), std::string::npos) << "the final status line: " << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 11)
      << "help (4 lines) twice, one status line and the run's two summary lines: " << log;
  std::system(("tmux kill-session -t " + session + " > /dev/null 2>&1").c_str());
  // TERM=dumb: the status line redrawn with a carriage return and spaces, never an escape code
  fs::remove(dir / "stty");
  fs::remove(dir / "rc");
  if (std::system("which script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) to record a terminal's bytes";
  startCommand("env TERM=dumb script -qfec \"" + walksim_test::kBin + " teleop --no-physics --no-plots --out " +
               (dir / "dumb").string() + "\" " + (dir / "typescript").string() + " > /dev/null");
  sleep(1.5);
  keys("Up");
  sleep(1.0);
  keys("Escape");
  waitEnd();
  const std::string tty = bytes(dir / "typescript");
  EXPECT_NE(tty.find("ref vx +0.05"), std::string::npos) << tty;
  EXPECT_NE(tty.find('\r'), std::string::npos);
  EXPECT_EQ(tty.find("\033[K"), std::string::npos) << "an ANSI erase code on a dumb terminal";
}

TEST_F(TmuxTeleop, SigintAndSigtermEndItCleanlyWithTheTerminalRestored) {
  for (const char* sig : {"INT", "TERM"}) {
    fs::remove(dir / "stty");
    fs::remove(dir / "rc");
    start("teleop --no-physics --no-plots --out " + (dir / sig).string());
    sleep(1.0);
    keys("Up");
    sleep(0.5);
    // (anchored at the binary: neither the pane's shell nor the one running pkill match)
    ASSERT_EQ(std::system((std::string("pkill -") + sig + " -f '^" + walksim_test::kBin +
                           " teleop --no-physics --no-plots --out " + (dir / sig).string() + "'").c_str()),
              0);
    EXPECT_EQ(waitEnd(), 0) << sig;
    EXPECT_TRUE(terminalRestored()) << sig;
    EXPECT_TRUE(fs::exists(dir / sig / "run.json")) << sig;  // the outputs written
    std::system(("tmux kill-session -t " + session + " > /dev/null 2>&1").c_str());
  }
}

TEST_F(TmuxTeleop, LiveOpensAWindowWhereThereIsADisplayAndSaysSoWhereThereIsNone) {
  EXPECT_EQ(walksim_test::run("teleop --live --no-physics < /dev/null"), 2);  // checked before the terminal
  if (std::system("which Xvfb xwininfo > /dev/null 2>&1") != 0) GTEST_SKIP() << "no Xvfb or xwininfo";
  const std::string display = ":" + std::to_string(70 + ::getpid() % 100);
  std::system(("Xvfb " + display + " -screen 0 1600x900x24 > /dev/null 2>&1 & echo $! > " + (dir / "xvfb.pid").string()).c_str());
  sleep(1.5);
  start("teleop --live --no-physics --no-plots --video-size 640x360 --out " + (dir / "live").string(),
        "env DISPLAY=" + display + " ");
  sleep(3.0);
  keys("Up");
  sleep(1.0);
  const int window = std::system(("DISPLAY=" + display + " xwininfo -root -tree | grep -q '\"walksim\"'").c_str());
  keys("Escape");
  EXPECT_EQ(waitEnd(), 0);
  std::system(("kill $(cat " + (dir / "xvfb.pid").string() + ")").c_str());
  EXPECT_EQ(window, 0) << "no walksim window on the display";
  EXPECT_TRUE(terminalRestored());
}

// (the key sessions' ends: tests/golden_test.cc, on the golden runs)

TEST(Teleop, WithoutATerminalItSaysSoAndWritesNothing) {
  const fs::path out = fs::temp_directory_path() / ("walksim-teleop-none-" + std::to_string(::getpid()));
  EXPECT_EQ(walksim_test::run("teleop --no-physics --out " + out.string() + " < /dev/null"), 2);
  EXPECT_FALSE(fs::exists(out / "trace.csv"));
  EXPECT_EQ(walksim_test::run("teleop --no-physics --keys azerty"), 2);
}

}  // namespace
}  // namespace walksim
