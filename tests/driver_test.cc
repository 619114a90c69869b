// The one run loop (sim/driver.h): it runs the ticks asked and no more, stops before a tick when
// asked from outside or by its source (never before the first), ends on a fall, and hands the
// source's pushes to the physics -- a push key's in the robot's heading frame.
#include <cstdio>
#include <cmath>

#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"
#include "app/session.h"
#include "sim/driver.h"
#include "walker/mpc/check.h"
#include "tests/sim_helpers.h"

namespace walksim {
namespace {

using walksim_test::humanoid;
using walksim_test::paramsFor;

struct Counter : Sink {
  int ticks = 0;
  void onTick(const Simulation&, const Tick& t) override {
    EXPECT_EQ(t.n, ticks);
    ++ticks;
  }
};

// Forward at 0.2 m/s, and done after `quit_at` calls (never when negative).
struct Forward : CommandSource {
  int calls = 0, quit_at = -1;
  void next(double, const Simulation&, TickCommand& out) override {
    ++calls;
    out.velocity = {0.2, 0, 0};
  }
  bool done() const override { return quit_at >= 0 && calls >= quit_at; }
};

TEST(Drive, RunsTheTicksAskedAndStopsBeforeATickWhenAskedButNeverBeforeTheFirst) {
  const walker::WalkerParams p = paramsFor(nullptr);
  {
    Simulation sim(nullptr, p);
    Forward f;
    Counter c;
    DriveOptions o;
    o.last_tick = 99;
    EXPECT_EQ(drive(sim, f, c, o), DriveEnd::LastTick);
    EXPECT_EQ(c.ticks, 100);
    EXPECT_EQ(sim.nextTick(), 100);
  }
  {  // a stop asked all along: the first tick is made all the same
    Simulation sim(nullptr, p);
    Forward f;
    Counter c;
    DriveOptions o;
    o.stop = [] { return true; };
    EXPECT_EQ(drive(sim, f, c, o), DriveEnd::Stopped);
    EXPECT_EQ(c.ticks, 1);
  }
  {  // the source quits on its 10th call: 9 ticks made
    Simulation sim(nullptr, p);
    Forward f;
    f.quit_at = 10;
    Counter c;
    EXPECT_EQ(drive(sim, f, c), DriveEnd::Stopped);
    EXPECT_EQ(c.ticks, 9);
  }
}

TEST(Drive, ASimulationSteppedAlreadyIsABugNamedNotARunFromTheMiddle) {
  Simulation sim(nullptr, paramsFor(nullptr));
  sim.step({});
  Forward f;
  Counter c;
  try {
    drive(sim, f, c);
    FAIL() << "no invariant broken";
  } catch (const walker::InvariantError& e) {
    EXPECT_NE(std::string(e.what()).find("sim/driver.cc:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(c.ticks, 0);
}

TEST(Drive, EndsOnTheTickTheRobotFalls) {
  struct Shove : CommandSource {
    void next(double t, const Simulation&, TickCommand& out) override {
      if (std::abs(t - 0.5) < 1e-9) out.pushes.push_back({"", {600, 0, 0}, false, false, 0.3});  // 180 N s
    }
  } shove;
  const walker::WalkerParams p = paramsFor(&humanoid());
  Simulation sim(&humanoid(), p);
  Counter c;
  DriveOptions o;
  o.last_tick = 10000;
  EXPECT_EQ(drive(sim, shove, c, o), DriveEnd::Fell);
  EXPECT_TRUE(sim.fallen());
  EXPECT_EQ(c.ticks, sim.last().n + 1);
  EXPECT_LT(c.ticks, 10000);
}

// A session walking and turning, with `extra` events: the measured CoM velocity at 4.1 s, just
// after a 0.1 s push at 4 s, and the trunk's yaw as the push began (measured on the tick before).
struct AfterPush {
  Eigen::Vector2d vel{0, 0};
  double yaw = 0;
};
AfterPush walkTurnAndPush(const std::string& extra) {
  const Session s = parseSession("duration: 4.1\nevents:\n  - {t: 0.5, set: {vx: 0.1, wz: 0.3}}\n" + extra, "push.yaml");
  const walker::WalkerParams p = paramsFor(&humanoid());
  Simulation sim(&humanoid(), p);
  SessionPlayer player(s, p.control_dt);
  AfterPush out;
  struct Watch : Sink {
    AfterPush* out;
    void onTick(const Simulation& sim, const Tick& t) override {
      if (t.n == 3999) out->yaw = yawOf(sim.measured().trunk.linear());
      if (t.n == 4100) out->vel = sim.measured().com_vel.head<2>();
    }
  } watch;
  watch.out = &out;
  DriveOptions o;
  o.last_tick = std::llround(s.duration / p.control_dt);
  EXPECT_EQ(drive(sim, player, watch, o), DriveEnd::LastTick) << extra;
  return out;
}

TEST(Drive, APushKeyPushesTheRobotInItsHeadingFrameWithItsImpulse) {
  // 15 N s over 0.1 s (the teleop defaults) from the turned trunk's heading: 8 forward, 4 to its
  // left, 2 backward, 6 to its right -- the same motion as that push given in the world frame
  const AfterPush none = walkTurnAndPush("");
  EXPECT_GT(std::abs(none.yaw), 0.6) << "the trunk turned: the heading frame is not the world's";
  const TeleopParams k;
  const double f = k.push_impulse / k.push_duration;
  const std::pair<const char*, double> keys[] = {{"8", 0}, {"4", M_PI / 2}, {"2", M_PI}, {"6", -M_PI / 2}};
  for (const auto& [key, angle] : keys) {
    const AfterPush by_key = walkTurnAndPush("  - {t: 4.0, key: \"" + std::string(key) + "\"}\n");
    char world[160];
    std::snprintf(world, sizeof world, "  - {t: 4.0, push: {force: [%.17g, %.17g, 0], duration: %.17g}}\n",
                  f * std::cos(none.yaw + angle), f * std::sin(none.yaw + angle), k.push_duration);
    const AfterPush by_event = walkTurnAndPush(world);
    EXPECT_EQ(by_key.yaw, none.yaw) << key;  // the same run up to the push
    EXPECT_LT((by_key.vel - by_event.vel).norm(), 1e-6) << key;
    EXPECT_GT((by_key.vel - none.vel).norm(), 0.05) << key;  // and it did push
  }
}

}  // namespace
}  // namespace walksim
