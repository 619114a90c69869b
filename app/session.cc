#include "app/session.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace walksim {
namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& msg) {
  const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
  throw SessionError(path + ":" + std::to_string(line) + ": " + msg);
}

double number(const std::string& path, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(path, n, what + ": expected a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, n, what + ": expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(path, n, what + ": expected a finite number, got '" + n.Scalar() + "'");
  return v;
}

void onlyKeys(const std::string& path, const YAML::Node& map, std::initializer_list<const char*> keys,
              const std::string& where) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (std::find_if(keys.begin(), keys.end(), [&](const char* a) { return k == a; }) == keys.end()) {
      std::string allowed;
      for (const char* a : keys) allowed += std::string(allowed.empty() ? "" : ", ") + a;
      fail(path, kv.first, "unknown key '" + k + "' in " + where + " (expected one of: " + allowed + ")");
    }
  }
}

// One event of the list: {t, set | stop | push}.
SessionEvent readEvent(const std::string& path, const YAML::Node& e, double duration) {
  if (!e.IsMap()) fail(path, e, "event: expected a mapping like {t: 0.0, set: {vx: 0.2}}");
  onlyKeys(path, e, {"t", "set", "stop", "push"}, "an event");
  SessionEvent ev;
  ev.line = e.Mark().line + 1;
  if (!e["t"]) fail(path, e, "event: missing 't' (seconds from the start)");
  ev.t = number(path, e["t"], "t");
  if (ev.t < 0) fail(path, e["t"], "t: expected a time >= 0");
  if (ev.t > duration) fail(path, e["t"], "t: this event comes after the session's duration");
  const int kinds = (e["set"] ? 1 : 0) + (e["stop"] ? 1 : 0) + (e["push"] ? 1 : 0);
  if (kinds != 1) fail(path, e, "event: expected exactly one of 'set', 'stop' or 'push'");
  if (const YAML::Node set = e["set"]) {
    ev.kind = SessionEvent::Kind::Set;
    if (!set.IsMap()) fail(path, set, "set: expected a mapping like {vx: 0.25, vy: 0.0, wz: 0.0}");
    onlyKeys(path, set, {"vx", "vy", "wz"}, "'set'");
    if (set["vx"]) ev.vx = number(path, set["vx"], "vx");
    if (set["vy"]) ev.vy = number(path, set["vy"], "vy");
    if (set["wz"]) ev.wz = number(path, set["wz"], "wz");
  } else if (const YAML::Node stop = e["stop"]) {
    ev.kind = SessionEvent::Kind::Stop;
    if (!(stop.IsNull() || (stop.IsMap() && stop.size() == 0)))
      fail(path, stop, "stop: expected an empty mapping {}");
  } else {
    const YAML::Node push = e["push"];
    ev.kind = SessionEvent::Kind::Push;
    if (!push.IsMap()) fail(path, push, "push: expected {force: [fx, fy, fz], duration: s, link: name}");
    onlyKeys(path, push, {"force", "duration", "link"}, "'push'");
    const YAML::Node f = push["force"];
    if (!f || !f.IsSequence() || f.size() != 3) fail(path, f ? f : push, "force: expected [fx, fy, fz] in newtons");
    for (int k = 0; k < 3; ++k) ev.force[k] = number(path, f[k], "force");
    if (!push["duration"]) fail(path, push, "push: missing 'duration' (seconds)");
    ev.push_duration = number(path, push["duration"], "duration");
    if (ev.push_duration <= 0) fail(path, push["duration"], "duration: expected a positive number of seconds");
    if (push["link"]) ev.link = push["link"].as<std::string>();
  }
  return ev;
}

}  // namespace

Session parseSession(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SessionError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  Session s;
  s.path = path;
  const auto slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  s.name = dot == std::string::npos ? base : base.substr(0, dot);
  if (!root.IsMap()) throw SessionError(path + ":1: expected a mapping with 'duration' and 'events'");
  onlyKeys(path, root, {"duration", "events"}, "the session");
  if (!root["duration"]) throw SessionError(path + ":1: missing 'duration' (simulated seconds)");
  s.duration = number(path, root["duration"], "duration");
  if (s.duration <= 0) fail(path, root["duration"], "duration: expected a positive number of seconds");
  const YAML::Node events = root["events"];
  if (events && !events.IsNull()) {
    if (!events.IsSequence()) fail(path, events, "events: expected a list");
    for (const auto& e : events) s.events.push_back(readEvent(path, e, s.duration));
  }
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const SessionEvent& a, const SessionEvent& b) { return a.t < b.t; });
  return s;
}

const walker::VelocityCommand& SessionPlayer::commandAt(double t) {
  while (next_ < s_.events.size() && s_.events[next_].t <= t + 1e-9) {
    const SessionEvent& e = s_.events[next_++];
    if (e.kind == SessionEvent::Kind::Set) {
      if (e.vx) cmd_.vx = *e.vx;
      if (e.vy) cmd_.vy = *e.vy;
      if (e.wz) cmd_.wz = *e.wz;
    } else if (e.kind == SessionEvent::Kind::Stop) {
      cmd_ = {};
    }  // pushes act on the physics only
  }
  return cmd_;
}

const SessionEvent* SessionPlayer::nextPush(double t) {
  for (; next_push_ < s_.events.size() && s_.events[next_push_].t <= t + 1e-9; ++next_push_)
    if (s_.events[next_push_].kind == SessionEvent::Kind::Push) return &s_.events[next_push_++];
  return nullptr;
}

nlohmann::json toJson(const Session& s) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : s.events) {
    nlohmann::json x = {{"t", e.t}};
    if (e.kind == SessionEvent::Kind::Set) {
      nlohmann::json set;
      if (e.vx) set["vx"] = *e.vx;
      if (e.vy) set["vy"] = *e.vy;
      if (e.wz) set["wz"] = *e.wz;
      x["set"] = set;
    } else if (e.kind == SessionEvent::Kind::Stop) {
      x["stop"] = nlohmann::json::object();
    } else {
      x["push"] = {{"force", e.force}, {"duration", e.push_duration}, {"link", e.link}};
    }
    ev.push_back(x);
  }
  return {{"name", s.name}, {"path", s.path}, {"duration", s.duration}, {"events", ev}};
}

Session loadSession(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SessionError(path + ": cannot open the session file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSession(ss.str(), path);
}

}  // namespace walksim
