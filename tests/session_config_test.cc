// Bad sessions and configs are errors that name the file, the line and what was expected.
#include <gtest/gtest.h>

#include "walker/robot/params_reader.h"
#include "app/session.h"

namespace walksim {
namespace {

std::string sessionError(const std::string& text) {
  try {
    parseSession(text, "s.yaml");
  } catch (const SessionError& e) {
    return e.what();
  }
  return "";
}

TEST(Session, ParsesEventsInTimeOrderAndKeepsOmittedFields) {
  const Session s = parseSession(
      "duration: 5\nevents:\n  - {t: 2.0, set: {vy: 0.1}}\n  - {t: 0.0, set: {vx: 0.25, wz: 0.1}}\n"
      "  - {t: 3.0, stop: {}}\n  - {t: 4.0, push: {force: [0, 50, 0], duration: 0.1}}\n",
      "dir/walk.yaml");
  EXPECT_EQ(s.name, "walk");
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].t, 0.0);
  SessionPlayer play(s, 0.001);
  EXPECT_EQ(play.commandAt(1.0).vx, 0.25);
  const walker::VelocityCommand c = play.commandAt(2.5);
  EXPECT_EQ(c.vx, 0.25);  // kept
  EXPECT_EQ(c.vy, 0.1);
  EXPECT_EQ(c.wz, 0.1);
  EXPECT_TRUE(play.commandAt(3.0).isZero());
  EXPECT_EQ(s.events[3].force[1], 50.0);
}

TEST(Session, ErrorsNameFileLineAndWhatWasExpected) {
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: -1, set: {vx: 0.1}}\n"),
            "s.yaml:3: t: expected a time >= 0");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, set: {vz: 0.1}}\n"),
            "s.yaml:3: unknown key 'vz' in 'set' (expected one of: vx, vy, wz)");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 6, stop: {}}\n"),
            "s.yaml:3: t: this event comes after the session's duration");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, set: {vx: .nan}}\n"),
            "s.yaml:3: vx: expected a finite number, got '.nan'");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, set: {vx: fast}}\n"),
            "s.yaml:3: vx: expected a number, got 'fast'");
  EXPECT_EQ(sessionError("duration: 5\nspeed: 3\n"),
            "s.yaml:2: unknown key 'speed' in the session (expected one of: duration, events, teleop, world, servo)");
  EXPECT_EQ(sessionError("duration: -2\n"), "s.yaml:1: duration: expected a positive number of seconds, at most 1e6 (11 days)");
  EXPECT_EQ(sessionError("events: []\n"), "s.yaml:1: missing 'duration' (simulated seconds)");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, set: {vx: 1}, stop: {}}\n"),
            "s.yaml:3: event: expected exactly one of 'set', 'command', 'stop', 'push' or 'key'");
  EXPECT_NE(sessionError("duration: [1\n").find("s.yaml:"), std::string::npos);
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, push: {force: [1, 2], duration: 0.1}}\n"),
            "s.yaml:3: force: expected [fx, fy, fz] in newtons");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, push: {force_per_kg: [1], duration: 0.1}}\n"),
            "s.yaml:3: force_per_kg: expected [fx, fy, fz] in newtons per kilogram of the robot");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, push: {force: [1, 0, 0], force_per_kg: [1, 0, 0], duration: 0.1}}\n"),
            "s.yaml:3: push: expected one of 'force' [N] or 'force_per_kg' [N/kg], not both");
  EXPECT_EQ(sessionError("duration: 5\nevents:\n  - {t: 1, push: {duration: 0.1}}\n"),
            "s.yaml:3: force: expected [fx, fy, fz] in newtons");
}

TEST(Session, APushPerKilogramIsKeptAsSuchAndSaidSoInRunJson) {
  const Session s = parseSession("duration: 5\nevents:\n  - {t: 1, push: {force_per_kg: [0, 0.8525, 0], duration: 0.1}}\n",
                                 "p.yaml");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_TRUE(s.events[0].per_kg);
  EXPECT_EQ(s.events[0].force[1], 0.8525);
  const nlohmann::json j = toJson(s);
  EXPECT_EQ(j["events"][0]["push"]["force_per_kg"][1], 0.8525);
  EXPECT_FALSE(j["events"][0]["push"].contains("force"));
  EXPECT_FALSE(parseSession("duration: 5\nevents:\n  - {t: 1, push: {force: [0, 50, 0], duration: 0.1}}\n", "p.yaml")
                   .events[0]
                   .per_kg);
}

TEST(Session, MissingFileIsAClearError) {
  try {
    loadSession("/nonexistent/x.yaml");
    FAIL();
  } catch (const SessionError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.yaml: cannot open the session file");
  }
}

std::string configError(const std::string& text) {
  walker::WalkerParams p;
  try {
    applyConfig(text, "c.yaml", p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, OverridesFieldsByName) {
  walker::WalkerParams p;
  applyConfig("N: 32\nalpha: 2.5\nfirst_swing: left\nterminal_dcm: false\n", "c.yaml", p);
  EXPECT_EQ(p.N, 32);
  EXPECT_EQ(p.alpha, 2.5);
  EXPECT_EQ(p.first_swing, walker::Foot::Left);
  EXPECT_FALSE(p.terminal_dcm);
}

TEST(Session, YamlTypeErrorsNameTheFileAndLine) {
  EXPECT_EQ(sessionError("duration: 3\nevents:\n  - {t: 1, push: {force: [1, 0, 0], duration: 0.1, link: [a, b]}}\n"),
            "s.yaml:3: bad conversion");
}

TEST(Session, KeyEventAndTeleopErrors) {
  EXPECT_EQ(sessionError("duration: 3\nevents:\n  - {t: 1, key: f}\n"),
            "s.yaml:3: key: 'f' is not a key of the ros layout (arrows up, down, left, right, space, or the layout's letters)");
  EXPECT_EQ(sessionError("duration: 3\nteleop: {keys: azerty}\n"), "s.yaml:2: keys: expected ros or wasd, got 'azerty'");
  EXPECT_EQ(sessionError("duration: 3\nevents:\n  - {t: 1, key: {name: up, hold: -1}}\n"),
            "s.yaml:3: hold: expected seconds >= 0");
  EXPECT_EQ(sessionError("duration: 3\nteleop: {accel_linear: 0}\n"), "s.yaml:2: accel_linear: expected a positive number");
  // a key pressed more often than the control loop runs, or held into millions of presses
  EXPECT_EQ(sessionError("duration: 3\nteleop: {repeat: 1e-9}\n"),
            "s.yaml:2: repeat: expected at least one control tick (0.001 s), got 1e-9");
  EXPECT_EQ(sessionError("duration: 1e6\nteleop: {repeat: 0.001}\nevents:\n  - {t: 1, key: {name: up, hold: 1e5}}\n"),
            "s.yaml:4: key: holding it makes the session longer than 1000000 events (a shorter hold or a longer teleop repeat)");
}

TEST(Config, ErrorsNameFileLineAndField) {
  EXPECT_EQ(configError("alpha: 1\nbogus: 3\n"), "c.yaml:2: unknown parameter 'bogus'");
  EXPECT_EQ(configError("N: 2.5\n"), "c.yaml:1: N: expected an integer, got '2.5'");
  EXPECT_EQ(configError("T: 0.15\n"),
            "c.yaml: parameter 'step_period': expected a positive multiple of T");
  EXPECT_EQ(configError("first_swing: middle\n"), "c.yaml:1: first_swing: expected 'left' or 'right'");
  EXPECT_EQ(configError("epsilon: 0\n"),
            "c.yaml: parameter 'epsilon': expected a positive weight (it keeps the QP strictly convex)");
  EXPECT_EQ(configError("placement_x: [1, 2]\n"), "c.yaml:1: placement_x: expected a list of 5 numbers");
  EXPECT_EQ(configError("N: 4\n"), "c.yaml: parameter 'N': expected at least one step of samples (step_period / T)");
  // the step timing that adapts
  EXPECT_EQ(configError("late_liftoff_hold: 0.25\n"),
            "c.yaml: parameter 'late_liftoff_hold': expected a positive multiple of T [s]");
  EXPECT_EQ(configError("late_liftoff_hold: 0\n"),
            "c.yaml: parameter 'late_liftoff_hold': expected a positive multiple of T [s]");
  EXPECT_EQ(configError("late_liftoff_margin: -0.01\n"),
            "c.yaml: parameter 'late_liftoff_margin': expected a non-negative number");
  EXPECT_EQ(configError("late_liftoff: maybe\n"), "c.yaml:1: late_liftoff: expected true or false, got 'maybe'");
}

TEST(InputError, EveryParserThrowsTheOneInputErrorTypeWithItsFileAndLineWhereItKnowsThem) {
  // one type for bad input, whichever parser found it: the session's carries its file and line
  try {
    parseSession("duration: 5\nevents:\n  - {t: -1, set: {vx: 0.1}}\n", "s.yaml");
    FAIL() << "expected an error";
  } catch (const walker::InputError& e) {
    EXPECT_EQ(e.file, "s.yaml");
    EXPECT_EQ(e.line, 3);
    EXPECT_STREQ(e.kind(), "session error");
  }
  walker::WalkerParams p;
  try {  // a config's, and a robot description's (the same helper), too
    applyConfig("alpha: 1\nbogus: 3\n", "c.yaml", p);
    FAIL() << "expected an error";
  } catch (const walker::InputError& e) {
    EXPECT_EQ(e.file, "c.yaml");
    EXPECT_EQ(e.line, 2);
    EXPECT_STREQ(e.kind(), "config error");
  }
  // a parameter out of range names itself as the field
  p.epsilon = 0;
  try {
    walker::validate(p);
    FAIL() << "expected an error";
  } catch (const walker::InputError& e) {
    EXPECT_EQ(e.field, "epsilon");
  }
  // an option a library refuses: its name and value kept apart, for the command line to say its flag
  const walker::OptionError o("video size", "1280by720", "expected WIDTHxHEIGHT");
  EXPECT_EQ(o.field, "video size");
  EXPECT_EQ(o.value, "1280by720");
  EXPECT_STREQ(o.what(), "video size 1280by720: expected WIDTHxHEIGHT");
}

}  // namespace
}  // namespace walksim
