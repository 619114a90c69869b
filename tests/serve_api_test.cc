// `walksim serve`'s message parser (app/serve_api.h) and the session events it records
// (command, a push in the heading frame): every kind of bad input refused with an error that
// names the field and what was expected; a good message taken whole; a recorded session reads
// back to the same events, bit for bit.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/serve_api.h"
#include "app/session.h"

namespace walksim {
namespace {

using api::ClientMessage;

std::string refused(const std::string& text) {
  ClientMessage m;
  m.key = "untouched";
  const std::string why = api::parse(text, {}, m);
  EXPECT_EQ(m.key, "untouched") << "a refused message changes nothing: " << text;
  return why;
}

TEST(ServeApi, EveryKindOfBadInputIsRefusedSayingWhatWasExpected) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"not json", "malformed JSON"},
      {"", "malformed JSON"},
      {"{\"type\": \"stop\"", "malformed JSON"},
      {"{\"type\": \"command\", \"vx\": NaN}", "malformed JSON"},
      {"{\"type\": \"command\", \"vx\": Infinity}", "malformed JSON"},
      {"[1, 2]", "expected a JSON object"},
      {"42", "expected a JSON object"},
      {"{}", "missing 'type'"},
      {"{\"type\": 3}", "missing 'type'"},
      {"{\"type\": \"teleport\"}", "unknown type \"teleport\""},
      {"{\"type\": \"command\", \"vx\": \"fast\"}", "command: 'vx': expected a number (m/s)"},
      {"{\"type\": \"command\", \"vx\": 1e308}", "command: 'vx': expected -5 to 5 m/s"},
      {"{\"type\": \"command\", \"wz\": -11}", "command: 'wz': expected -10 to 10 rad/s"},
      {"{\"type\": \"command\", \"speed\": 1}", "command: unknown field 'speed'"},
      {"{\"type\": \"key\"}", "key: missing 'key'"},
      {"{\"type\": \"key\", \"key\": \"F13\"}", "not a key of the ros layout"},
      {"{\"type\": \"key\", \"key\": 5}", "key: missing 'key'"},
      {"{\"type\": \"push\", \"impulse\": 10}", "push: missing 'direction'"},
      {"{\"type\": \"push\", \"impulse\": 10, \"force\": 100, \"direction\": 0}", "one of 'impulse' [N s] or 'force' [N]"},
      {"{\"type\": \"push\", \"impulse\": -1, \"direction\": 0}", "'impulse': expected 0 to 100 N s"},
      {"{\"type\": \"push\", \"impulse\": 90, \"direction\": 0, \"duration\": 0.01}", "a force over 2000 N"},
      {"{\"type\": \"push\", \"force\": 100, \"direction\": 0, \"duration\": 5}", "'duration': expected 0.001 to 1 s"},
      {"{\"type\": \"push\", \"force\": 100, \"direction\": 1e9}", "'direction': expected -360 to 360"},
      {"{\"type\": \"subscribe\", \"state_hz\": 1e9}", "'state_hz': expected 0 to 100 Hz"},
      {"{\"type\": \"subscribe\", \"frames\": \"yes\"}", "'frames': expected true or false"},
      {"{\"type\": \"subscribe\", \"frame_hz\": 0}", "'frame_hz': expected 1 to 30 Hz"},
      {"{\"type\": \"stop\", \"now\": true}", "stop: unknown field 'now'"},
      {"{\"type\": \"heartbeat\", \"x\": 1}", "heartbeat: unknown field 'x'"},
      {std::string(5000, '[') + std::string(5000, ']'), "nested deeper"},
      {"{\"type\": \"command\", \"vx\": \"" + std::string(1 << 20, 'x') + "\"}", "a message of 1048605 bytes: at most 65536"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string why = refused(text);
    EXPECT_NE(why.find(expected), std::string::npos) << text.substr(0, 80) << "\n  said: " << why << "\n  expected: " << expected;
  }
}

TEST(ServeApi, GoodMessagesAreTakenWhole) {
  ClientMessage m;
  ASSERT_EQ(api::parse(R"({"type":"command","vx":0.2,"wz":-0.3})", {}, m), "");
  EXPECT_EQ(m.type, ClientMessage::Type::Command);
  EXPECT_EQ(m.vx, 0.2);
  EXPECT_EQ(m.vy, 0.0);  // omitted: zero, a joystick's whole target
  EXPECT_EQ(m.wz, -0.3);
  ASSERT_EQ(api::parse(R"({"type":"push","impulse":20,"direction":90,"duration":0.2})", {}, m), "");
  EXPECT_EQ(m.type, ClientMessage::Type::Push);
  EXPECT_DOUBLE_EQ(m.force, 100.0);
  EXPECT_EQ(m.direction_deg, 90.0);
  ASSERT_EQ(api::parse(R"({"type":"push","force":150,"direction":-45})", {}, m), "");
  EXPECT_EQ(m.force, 150.0);
  EXPECT_EQ(m.duration, 0.1);
  ASSERT_EQ(api::parse(R"({"type":"key","key":"up"})", {}, m), "");
  EXPECT_EQ(m.key, "up");
  ASSERT_EQ(api::parse(R"({"type":"subscribe","state_hz":30,"frames":true})", {}, m), "");
  EXPECT_TRUE(m.frames);
  EXPECT_EQ(m.state_hz, 30.0);
  EXPECT_EQ(m.frame_hz, 30.0);
  api::Limits wasd;
  wasd.keys = "wasd";
  EXPECT_EQ(api::parse(R"({"type":"key","key":"w"})", wasd, m), "");
  EXPECT_NE(api::parse(R"({"type":"key","key":"i"})", wasd, m), "");  // a ros key, not a wasd one
}

TEST(ServeApi, AnErrorIsOneJsonObjectNamingWhatAndAbout) {
  const nlohmann::json j = nlohmann::json::parse(api::errorMessage("push: missing 'direction'", "push"));
  EXPECT_EQ(j["type"], "error");
  EXPECT_EQ(j["error"], "push: missing 'direction'");
  EXPECT_EQ(j["about"], "push");
}

TEST(Session, ACommandSetsTheTargetTheCommandRampsTo) {
  const Session s = parseSession(
      "duration: 2\nteleop: {accel_linear: 0.5, max_vx: 0.3}\nevents:\n  - {t: 0, command: {vx: 1.0, wz: 0.1}}\n", "c.yaml");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].kind, SessionEvent::Kind::Command);
  EXPECT_EQ(*s.events[0].vy, 0.0);  // omitted: zero
  SessionPlayer player(s, 0.001);
  walker::VelocityCommand c = player.commandAt(0.0);
  EXPECT_NEAR(c.vx, 0.5 * 0.001, 1e-12);  // ramps at accel_linear
  for (int n = 1; n <= 1000; ++n) c = player.commandAt(n * 0.001);
  EXPECT_DOUBLE_EQ(c.vx, 0.3);  // clamped to the teleop bound, as the keyboard's target is
  EXPECT_DOUBLE_EQ(c.wz, 0.1);
  EXPECT_THROW(parseSession("duration: 2\nevents:\n  - {t: 0, command: {vx: 9}}\n", "c.yaml"), SessionError);
}

TEST(Session, APushInTheHeadingFrameIsSaidSo) {
  const Session s =
      parseSession("duration: 2\nevents:\n  - {t: 1, push: {force: [100, 0, 0], duration: 0.1, frame: heading}}\n", "h.yaml");
  EXPECT_TRUE(s.events[0].heading_frame);
  EXPECT_EQ(toJson(s)["events"][0]["push"]["frame"], "heading");
  try {
    parseSession("duration: 2\nevents:\n  - {t: 1, push: {force: [1, 0, 0], duration: 0.1, frame: robot}}\n", "h.yaml");
    FAIL() << "an unknown frame was taken";
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("h.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frame: expected world (the default) or heading"), std::string::npos) << e.what();
  }
}

TEST(Session, AWrittenSessionReadsBackToTheSameEventsBitForBit) {
  Session s;
  s.duration = 12.345678901234567;
  s.teleop.max_vx = 0.27;
  auto add = [&](SessionEvent::Kind k, double t) -> SessionEvent& {
    SessionEvent e;
    e.kind = k;
    e.t = t;
    s.events.push_back(e);
    return s.events.back();
  };
  SessionEvent& c = add(SessionEvent::Kind::Command, 0.1 + 0.2);
  c.vx = 1.0 / 3.0, c.vy = -0.0, c.wz = std::nextafter(0.1, 1.0);
  add(SessionEvent::Kind::Key, 1.001).key = "<";
  add(SessionEvent::Kind::Key, 1.002).key = "up";
  SessionEvent& p = add(SessionEvent::Kind::Push, 2.5);
  p.force = {70.71067811865476, 70.71067811865474, 0};
  p.push_duration = 0.1;
  p.heading_frame = true;
  add(SessionEvent::Kind::Stop, 3.0);
  SessionEvent& set = add(SessionEvent::Kind::Set, 4.0);
  set.vy = 0.05;
  const std::string path = (std::filesystem::temp_directory_path() / "walksim-written-session.yaml").string();
  writeSession(path, s, "a test");
  const Session r = loadSession(path);
  std::remove(path.c_str());
  EXPECT_EQ(r.duration, s.duration);
  EXPECT_EQ(r.teleop.max_vx, 0.27);
  ASSERT_EQ(r.events.size(), s.events.size());
  for (size_t k = 0; k < s.events.size(); ++k) {
    const SessionEvent &a = s.events[k], &b = r.events[k];
    EXPECT_EQ(a.kind, b.kind) << k;
    EXPECT_EQ(a.t, b.t) << k;
    EXPECT_EQ(a.vx, b.vx) << k;
    EXPECT_EQ(a.vy, b.vy) << k;
    EXPECT_EQ(a.wz, b.wz) << k;
    EXPECT_EQ(a.key, b.key) << k;
    EXPECT_EQ(a.force, b.force) << k;
    EXPECT_EQ(a.push_duration, b.push_duration) << k;
    EXPECT_EQ(a.heading_frame, b.heading_frame) << k;
  }
}

}  // namespace
}  // namespace walksim
