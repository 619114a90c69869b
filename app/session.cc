#include "app/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "walker/mpc/params.h"

namespace walksim {
namespace {

// bounds what a session expands to (held keys), far beyond any scripted or recorded one
constexpr size_t kMaxSessionEvents = 1000000;

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& msg) {
  const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
  throw SessionError(path, line, msg);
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
  std::map<std::string, int> seen;  // key -> its line: a key given twice is a mistake, not a choice
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (const auto [it, fresh] = seen.emplace(k, kv.first.Mark().line + 1); !fresh)
      fail(path, kv.first, "'" + k + "' given twice in " + where + " (first at line " + std::to_string(it->second) + ")");
    if (std::find_if(keys.begin(), keys.end(), [&](const char* a) { return k == a; }) == keys.end()) {
      std::string allowed;
      for (const char* a : keys) allowed += std::string(allowed.empty() ? "" : ", ") + a;
      fail(path, kv.first, "unknown key '" + k + "' in " + where + " (expected one of: " + allowed + ")");
    }
  }
}

// The teleop section: the keyboard's layout and ramps.
TeleopParams readTeleop(const std::string& path, const YAML::Node& n) {
  TeleopParams p;
  if (!n.IsMap()) fail(path, n, "teleop: expected a mapping like {keys: ros, step_vx: 0.05}");
  onlyKeys(path, n,
           {"keys", "step_vx", "step_vy", "step_wz", "max_vx", "max_vy", "max_wz", "accel_linear", "accel_angular",
            "repeat", "push_impulse", "push_duration"},
           "'teleop'");
  if (n["keys"]) {
    p.keys = n["keys"].as<std::string>();
    if (!knownLayout(p.keys)) fail(path, n["keys"], "keys: expected ros or wasd, got '" + p.keys + "'");
  }
  const std::pair<const char*, double*> fields[] = {
      {"step_vx", &p.step_vx}, {"step_vy", &p.step_vy}, {"step_wz", &p.step_wz}, {"max_vx", &p.max_vx},
      {"max_vy", &p.max_vy},   {"max_wz", &p.max_wz},   {"accel_linear", &p.accel_linear},
      {"accel_angular", &p.accel_angular}, {"repeat", &p.repeat}, {"push_impulse", &p.push_impulse},
      {"push_duration", &p.push_duration}};
  for (const auto& [name, dst] : fields)
    if (n[name]) {
      *dst = number(path, n[name], name);
      if (!(*dst > 0)) fail(path, n[name], std::string(name) + ": expected a positive number");
    }
  // a key repeated faster than the control loop runs is pressed no more often than once a tick
  if (n["repeat"] && p.repeat < walker::WalkerParams{}.control_dt)
    fail(path, n["repeat"], "repeat: expected at least one control tick (0.001 s), got " + n["repeat"].Scalar());
  return p;
}

// A key event, {t, key: NAME} or {t, key: {name: NAME, hold: S}}: one press, or a press every
// repeat interval while it is held.
void readKey(const std::string& path, const YAML::Node& k, const SessionEvent& at, const KeyTeleop& keys,
             double duration, std::vector<SessionEvent>& out) {
  SessionEvent ev = at;
  ev.kind = SessionEvent::Kind::Key;
  double hold = 0.0;
  if (k.IsMap()) {
    onlyKeys(path, k, {"name", "hold"}, "'key'");
    if (!k["name"]) fail(path, k, "key: missing 'name'");
    ev.key = k["name"].as<std::string>();
    if (k["hold"]) hold = number(path, k["hold"], "hold");
    if (hold < 0) fail(path, k["hold"], "hold: expected seconds >= 0");
  } else if (k.IsScalar()) {
    ev.key = k.as<std::string>();
  } else {
    fail(path, k, "key: expected a key name, or {name: NAME, hold: SECONDS}");
  }
  if (!keys.knows(ev.key))
    fail(path, k, "key: '" + ev.key + "' is not a key of the " + keys.params().keys +
                      " layout (arrows up, down, left, right, space, or the layout's letters)");
  const double repeat = keys.params().repeat;
  // the presses it makes, counted before any is made
  const double presses = std::floor((std::min(hold, duration - at.t) + 1e-9) / repeat) + 1;
  if (static_cast<double>(out.size()) + presses > kMaxSessionEvents)
    fail(path, k, "key: holding it makes the session longer than " + std::to_string(kMaxSessionEvents) +
                      " events (a shorter hold or a longer teleop repeat)");
  for (int64_t r = 0; r == 0 || r * repeat < hold - 1e-9; ++r) {
    ev.t = at.t + r * repeat;
    if (ev.t > duration + 1e-9) break;
    out.push_back(ev);
  }
}

// One event of the list: {t, set | stop | push | key}.
void readEvent(const std::string& path, const YAML::Node& e, double duration, const KeyTeleop& keys,
               std::vector<SessionEvent>& out) {
  if (!e.IsMap()) fail(path, e, "event: expected a mapping like {t: 0.0, set: {vx: 0.2}}");
  onlyKeys(path, e, {"t", "set", "stop", "push", "key", "command"}, "an event");
  SessionEvent ev;
  ev.line = e.Mark().line + 1;
  if (!e["t"]) fail(path, e, "event: missing 't' (seconds from the start)");
  ev.t = number(path, e["t"], "t");
  if (ev.t < 0) fail(path, e["t"], "t: expected a time >= 0");
  if (ev.t > duration) fail(path, e["t"], "t: this event comes after the session's duration");
  const int kinds = (e["set"] ? 1 : 0) + (e["stop"] ? 1 : 0) + (e["push"] ? 1 : 0) + (e["key"] ? 1 : 0) +
                    (e["command"] ? 1 : 0);
  if (kinds != 1) fail(path, e, "event: expected exactly one of 'set', 'command', 'stop', 'push' or 'key'");
  if (const YAML::Node key = e["key"]) return readKey(path, key, ev, keys, duration, out);
  const YAML::Node set = e["set"] ? e["set"] : e["command"];
  if (set) {
    const char* what = e["set"] ? "set" : "command";
    ev.kind = e["set"] ? SessionEvent::Kind::Set : SessionEvent::Kind::Command;
    if (!set.IsMap()) fail(path, set, std::string(what) + ": expected a mapping like {vx: 0.25, vy: 0.0, wz: 0.0}");
    onlyKeys(path, set, {"vx", "vy", "wz"}, std::string("'") + what + "'");
    // far beyond what any walker reaches (it saturates well below): a typo, or a unit error
    auto speed = [&](const char* k, double bound, const char* unit) {
      const double v = number(path, set[k], k);
      if (!(std::abs(v) <= bound))
        fail(path, set[k], std::string(k) + ": expected a reference within +-" + std::to_string(static_cast<int>(bound)) +
                               " " + unit + ", got " + set[k].Scalar());
      return v;
    };
    if (set["vx"]) ev.vx = speed("vx", 5, "m/s");
    if (set["vy"]) ev.vy = speed("vy", 5, "m/s");
    if (set["wz"]) ev.wz = speed("wz", 10, "rad/s");
    if (ev.kind == SessionEvent::Kind::Command) {  // a joystick's whole target: what it omits is zero
      ev.vx = ev.vx.value_or(0.0);
      ev.vy = ev.vy.value_or(0.0);
      ev.wz = ev.wz.value_or(0.0);
    }
  } else if (const YAML::Node stop = e["stop"]) {
    ev.kind = SessionEvent::Kind::Stop;
    if (!(stop.IsNull() || (stop.IsMap() && stop.size() == 0)))
      fail(path, stop, "stop: expected an empty mapping {}");
  } else {
    const YAML::Node push = e["push"];
    ev.kind = SessionEvent::Kind::Push;
    if (!push.IsMap()) fail(path, push, "push: expected {force: [fx, fy, fz], duration: s, link: name}");
    onlyKeys(path, push, {"force", "force_per_kg", "duration", "link", "frame"}, "'push'");
    if (const YAML::Node fr = push["frame"]) {
      const std::string f = fr.IsScalar() ? fr.Scalar() : "";
      if (f != "world" && f != "heading")
        fail(path, fr, "frame: expected world (the default) or heading (x the robot's forward, z up)");
      ev.heading_frame = f == "heading";
    }
    // in newtons, or per kilogram of the robot (the same push for a 5 kg robot as for a 60 kg one)
    ev.per_kg = static_cast<bool>(push["force_per_kg"]);
    if (ev.per_kg && push["force"]) fail(path, push, "push: expected one of 'force' [N] or 'force_per_kg' [N/kg], not both");
    const char* name = ev.per_kg ? "force_per_kg" : "force";
    const YAML::Node f = push[name];
    if (!f || !f.IsSequence() || f.size() != 3)
      fail(path, f ? f : push, ev.per_kg ? "force_per_kg: expected [fx, fy, fz] in newtons per kilogram of the robot"
                                         : "force: expected [fx, fy, fz] in newtons");
    for (int k = 0; k < 3; ++k) ev.force[k] = number(path, f[k], name);
    if (!push["duration"]) fail(path, push, "push: missing 'duration' (seconds)");
    ev.push_duration = number(path, push["duration"], "duration");
    if (ev.push_duration <= 0) fail(path, push["duration"], "duration: expected a positive number of seconds");
    if (push["link"]) ev.link = push["link"].as<std::string>();
  }
  if (out.size() >= kMaxSessionEvents)
    fail(path, e, "event: a session of at most " + std::to_string(kMaxSessionEvents) + " events was expected");
  out.push_back(ev);
}

// [x, y, z, yaw_deg]
void readPose(const std::string& path, const YAML::Node& n, const std::string& what, Eigen::Vector3d& at, double& yaw) {
  if (!n || !n.IsSequence() || n.size() != 4) fail(path, n ? n : YAML::Node(), what + ": expected [x, y, z, yaw_deg]");
  for (int k = 0; k < 3; ++k) at[k] = number(path, n[k], what);
  yaw = number(path, n[3], what) * M_PI / 180.0;
}

World readWorld(const std::string& path, const YAML::Node& w) {
  World world;
  if (!w.IsMap()) fail(path, w, "world: expected a mapping with markers and boxes");
  onlyKeys(path, w, {"markers", "boxes"}, "'world'");
  if (const YAML::Node ms = w["markers"]) {
    if (!ms.IsSequence()) fail(path, ms, "markers: expected a list like [{id: 7, size: 0.3, pose: [3, 0, 1.2, 180]}]");
    for (const auto& m : ms) {
      if (!m.IsMap()) fail(path, m, "marker: expected {id, size, pose}");
      onlyKeys(path, m, {"id", "size", "pose"}, "a marker");
      Marker k;
      if (!m["id"]) fail(path, m, "marker: missing 'id' (0 to 49, OpenCV's DICT_4X4_50)");
      const double id = number(path, m["id"], "id");
      if (!(id >= 0 && id <= 49) || id != std::floor(id))
        fail(path, m["id"], "id: expected a whole number from 0 to 49 (OpenCV's DICT_4X4_50)");
      k.id = static_cast<int>(id);
      for (const Marker& o : world.markers)
        if (o.id == k.id) fail(path, m["id"], "id: marker " + std::to_string(k.id) + " is placed twice");
      if (!m["size"]) fail(path, m, "marker: missing 'size' (its printed side [m])");
      k.size = number(path, m["size"], "size");
      if (!(k.size > 0 && k.size <= 5)) fail(path, m["size"], "size: expected a printed side of more than 0 and at most 5 m");
      readPose(path, m["pose"], "pose", k.centre, k.yaw);
      world.markers.push_back(k);
    }
  }
  if (const YAML::Node bs = w["boxes"]) {
    if (!bs.IsSequence()) fail(path, bs, "boxes: expected a list like [{size: [0.4, 0.4, 1], pose: [1.5, 0.6, 0.5, 0]}]");
    for (const auto& b : bs) {
      if (!b.IsMap()) fail(path, b, "box: expected {size, pose}");
      onlyKeys(path, b, {"size", "pose", "velocity"}, "a box");
      Box box;
      const YAML::Node sz = b["size"];
      if (!sz || !sz.IsSequence() || sz.size() != 3) fail(path, sz ? sz : b, "size: expected [x, y, z] [m]");
      for (int k = 0; k < 3; ++k) {
        box.size[k] = number(path, sz[k], "size");
        if (!(box.size[k] > 0 && box.size[k] <= 100)) fail(path, sz[k], "size: expected sides of more than 0 and at most 100 m");
      }
      readPose(path, b["pose"], "pose", box.centre, box.yaw);
      if (const YAML::Node v = b["velocity"]) {
        if (!v.IsSequence() || v.size() != 2) fail(path, v, "velocity: expected [vx, vy] along the ground [m/s]");
        for (int k = 0; k < 2; ++k) {
          box.velocity[k] = number(path, v[k], "velocity");
          if (!(std::abs(box.velocity[k]) <= 10)) fail(path, v[k], "velocity: expected at most 10 m/s");
        }
      }
      world.boxes.push_back(box);
    }
  }
  return world;
}

ServoParams readServo(const std::string& path, const YAML::Node& n, const World& world) {
  ServoParams s;
  s.line = n.Mark().line + 1;
  if (!n.IsMap()) fail(path, n, "servo: expected a mapping like {marker: 7, goal: {distance: 1.0}}");
  onlyKeys(path, n,
           {"marker", "goal", "gain", "yaw_gain", "max_vx", "max_vy", "max_wz", "tolerance", "yaw_tolerance",
            "search_rate", "lost_timeout", "sway_cancel"},
           "'servo'");
  if (!n["marker"]) fail(path, n, "servo: missing 'marker' (the id of a marker of world.markers)");
  const double id = number(path, n["marker"], "marker");
  std::string ids;
  bool placed = false;
  for (const Marker& m : world.markers) {
    ids += (ids.empty() ? "" : ", ") + std::to_string(m.id);
    placed = placed || m.id == id;
  }
  if (!placed)
    fail(path, n["marker"], "marker: no marker " + n["marker"].Scalar() + " in world.markers (" +
                                (ids.empty() ? std::string("none placed") : "placed: " + ids) + ")");
  s.marker = static_cast<int>(id);
  if (const YAML::Node g = n["goal"]) {
    if (!g.IsMap()) fail(path, g, "goal: expected {distance: D}");
    onlyKeys(path, g, {"distance"}, "'goal'");
    if (g["distance"]) s.distance = number(path, g["distance"], "distance");
    if (!(s.distance >= 0.3 && s.distance <= 20))
      fail(path, g["distance"], "distance: expected 0.3 to 20 m in front of the marker");
  }
  const std::pair<const char*, double*> fields[] = {
      {"gain", &s.gain},         {"yaw_gain", &s.yaw_gain},   {"max_vx", &s.max_vx},
      {"max_vy", &s.max_vy},     {"max_wz", &s.max_wz},       {"tolerance", &s.tolerance},
      {"yaw_tolerance", &s.yaw_tolerance}, {"search_rate", &s.search_rate}, {"lost_timeout", &s.lost_timeout}};
  for (const auto& [name, dst] : fields)
    if (n[name]) {
      *dst = number(path, n[name], name);
      if (!(*dst > 0 && *dst <= 100)) fail(path, n[name], std::string(name) + ": expected a positive number (at most 100)");
    }
  if (const YAML::Node sc = n["sway_cancel"]) {
    if (!sc.IsScalar() || (sc.Scalar() != "true" && sc.Scalar() != "false"))
      fail(path, sc, "sway_cancel: expected true or false");
    s.sway_cancel = sc.Scalar() == "true";
  }
  return s;
}

}  // namespace

static Session parseSessionYaml(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SessionError(path, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
  }
  Session s;
  s.path = path;
  const auto slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  s.name = dot == std::string::npos ? base : base.substr(0, dot);
  if (!root.IsMap()) throw SessionError(path, 1, "expected a mapping with 'duration' and 'events'");
  onlyKeys(path, root, {"duration", "events", "teleop", "world", "servo"}, "the session");
  if (!root["duration"]) throw SessionError(path, 1, "missing 'duration' (simulated seconds)");
  s.duration = number(path, root["duration"], "duration");
  if (s.duration <= 0 || s.duration > 1e6)
    fail(path, root["duration"], "duration: expected a positive number of seconds, at most 1e6 (11 days)");
  if (root["teleop"]) s.teleop = readTeleop(path, root["teleop"]);
  if (root["world"]) s.world = readWorld(path, root["world"]);
  if (root["servo"]) s.servo = readServo(path, root["servo"], s.world);
  const YAML::Node events = root["events"];
  if (events && !events.IsNull()) {
    if (!events.IsSequence()) fail(path, events, "events: expected a list");
    const KeyTeleop keys(s.teleop);
    for (const auto& e : events) readEvent(path, e, s.duration, keys, s.events);
  }
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const SessionEvent& a, const SessionEvent& b) { return a.t < b.t; });
  return s;
}

const walker::VelocityCommand& SessionPlayer::commandAt(double t) {
  while (next_ < s_.events.size() && s_.events[next_].t <= t + 1e-9) {
    const SessionEvent& e = s_.events[next_++];
    if (e.kind == SessionEvent::Kind::Set) {
      walker::VelocityCommand v = keys_.command();
      if (e.vx) v.vx = *e.vx;
      if (e.vy) v.vy = *e.vy;
      if (e.wz) v.wz = *e.wz;
      keys_.set(v);
    } else if (e.kind == SessionEvent::Kind::Command) {
      keys_.setTarget({e.vx.value_or(0.0), e.vy.value_or(0.0), e.wz.value_or(0.0)});
    } else if (e.kind == SessionEvent::Kind::Stop) {
      keys_.set({});
    } else if (e.kind == SessionEvent::Kind::Key) {
      keys_.press(e.key);
    }  // pushes act on the physics only
  }
  return keys_.step(dt_);
}

void SessionPlayer::next(double t, const Simulation&, TickCommand& out) {
  while (const SessionEvent* e = nextPush(t)) {
    PushCommand p;
    p.link = e->link;
    p.force = Eigen::Vector3d(e->force[0], e->force[1], e->force[2]);
    p.per_kg = e->per_kg;
    p.heading_frame = e->heading_frame;
    p.duration = e->push_duration;
    out.pushes.push_back(p);
  }
  out.velocity = commandAt(t);
  for (PushCommand p; keys_.takePush(p);) out.pushes.push_back(p);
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
    if (e.kind == SessionEvent::Kind::Set || e.kind == SessionEvent::Kind::Command) {
      nlohmann::json set;
      if (e.vx) set["vx"] = *e.vx;
      if (e.vy) set["vy"] = *e.vy;
      if (e.wz) set["wz"] = *e.wz;
      x[e.kind == SessionEvent::Kind::Set ? "set" : "command"] = set;
    } else if (e.kind == SessionEvent::Kind::Stop) {
      x["stop"] = nlohmann::json::object();
    } else if (e.kind == SessionEvent::Kind::Key) {
      x["key"] = e.key;
    } else {
      x["push"] = {{e.per_kg ? "force_per_kg" : "force", e.force}, {"duration", e.push_duration}, {"link", e.link},
                   {"frame", e.heading_frame ? "heading" : "world"}};
    }
    ev.push_back(x);
  }
  const TeleopParams& k = s.teleop;
  const nlohmann::json teleop = {{"keys", k.keys}, {"step_vx", k.step_vx}, {"step_vy", k.step_vy},
                                 {"step_wz", k.step_wz}, {"max_vx", k.max_vx}, {"max_vy", k.max_vy},
                                 {"max_wz", k.max_wz}, {"accel_linear", k.accel_linear},
                                 {"accel_angular", k.accel_angular}, {"repeat", k.repeat},
                                 {"push_impulse", k.push_impulse}, {"push_duration", k.push_duration}};
  nlohmann::json j = {{"name", s.name}, {"path", s.path}, {"duration", s.duration}, {"events", ev}, {"teleop", teleop}};
  if (!s.world.empty()) {
    nlohmann::json markers = nlohmann::json::array(), boxes = nlohmann::json::array();
    const double deg = 180.0 / M_PI;
    for (const Marker& m : s.world.markers)
      markers.push_back({{"id", m.id}, {"size", m.size}, {"pose", {m.centre.x(), m.centre.y(), m.centre.z(), m.yaw * deg}}});
    for (const Box& b : s.world.boxes)
      boxes.push_back({{"size", {b.size.x(), b.size.y(), b.size.z()}}, {"pose", {b.centre.x(), b.centre.y(), b.centre.z(), b.yaw * deg}},
                       {"velocity", {b.velocity.x(), b.velocity.y()}}});
    j["world"] = {{"markers", markers}, {"boxes", boxes}};
  }
  if (s.servo) {
    const ServoParams& v = *s.servo;
    j["servo"] = {{"marker", v.marker}, {"goal", {{"distance", v.distance}}}, {"gain", v.gain}, {"yaw_gain", v.yaw_gain},
                  {"max_vx", v.max_vx}, {"max_vy", v.max_vy}, {"max_wz", v.max_wz}, {"tolerance", v.tolerance},
                  {"yaw_tolerance", v.yaw_tolerance}, {"search_rate", v.search_rate}, {"lost_timeout", v.lost_timeout},
                  {"sway_cancel", v.sway_cancel}};
  }
  return j;
}

World worldFromJson(const nlohmann::json& session) {
  World w;
  if (!session.contains("world")) return w;
  const nlohmann::json& j = session["world"];
  const double rad = M_PI / 180.0;
  for (const auto& m : j.value("markers", nlohmann::json::array())) {
    const auto& p = m.at("pose");
    w.markers.push_back({m.at("id").get<int>(), m.at("size").get<double>(),
                         {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()}, p.at(3).get<double>() * rad});
  }
  for (const auto& b : j.value("boxes", nlohmann::json::array())) {
    const auto &p = b.at("pose"), &s = b.at("size"), &v = b.at("velocity");
    w.boxes.push_back({{s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>()},
                       {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()},
                       p.at(3).get<double>() * rad,
                       {v.at(0).get<double>(), v.at(1).get<double>()}});
  }
  return w;
}

// yaml-cpp's own errors (a wrong type where a name was expected) with the file and line
Session parseSession(const std::string& text, const std::string& path) {
  try {
    return parseSessionYaml(text, path);
  } catch (const YAML::Exception& e) {
    throw SessionError(path, e.mark.line + 1, e.msg);
  }
}

void writeSession(const std::string& path, const Session& s, const std::string& header) {
  std::ofstream f(path);
  char buf[512];
  f << "# " << header << "\n";
  std::snprintf(buf, sizeof buf, "duration: %.17g\n", s.duration);
  f << buf;
  const TeleopParams& k = s.teleop;
  std::snprintf(buf, sizeof buf,
                "teleop: {keys: %s, step_vx: %.17g, step_vy: %.17g, step_wz: %.17g, max_vx: %.17g, max_vy: %.17g, ",
                k.keys.c_str(), k.step_vx, k.step_vy, k.step_wz, k.max_vx, k.max_vy);
  f << buf;
  std::snprintf(buf, sizeof buf,
                "max_wz: %.17g, accel_linear: %.17g, accel_angular: %.17g, repeat: %.17g, push_impulse: %.17g, "
                "push_duration: %.17g}\n",
                k.max_wz, k.accel_linear, k.accel_angular, k.repeat, k.push_impulse, k.push_duration);
  f << buf << "events:\n";
  for (const SessionEvent& e : s.events) {
    int n = std::snprintf(buf, sizeof buf, "  - {t: %.17g, ", e.t);
    switch (e.kind) {
      case SessionEvent::Kind::Key:
        n += std::snprintf(buf + n, sizeof buf - n, "key: \"%s\"}", e.key == "\"" ? "\\\"" : e.key.c_str());
        break;
      case SessionEvent::Kind::Stop:
        n += std::snprintf(buf + n, sizeof buf - n, "stop: {}}");
        break;
      case SessionEvent::Kind::Set:
      case SessionEvent::Kind::Command: {
        n += std::snprintf(buf + n, sizeof buf - n, "%s: {", e.kind == SessionEvent::Kind::Set ? "set" : "command");
        const char* sep = "";
        for (const auto& [name, v] : {std::pair{"vx", e.vx}, std::pair{"vy", e.vy}, std::pair{"wz", e.wz}})
          if (v) {
            n += std::snprintf(buf + n, sizeof buf - n, "%s%s: %.17g", sep, name, *v);
            sep = ", ";
          }
        n += std::snprintf(buf + n, sizeof buf - n, "}}");
        break;
      }
      case SessionEvent::Kind::Push:
        n += std::snprintf(buf + n, sizeof buf - n, "push: {%s: [%.17g, %.17g, %.17g], duration: %.17g, frame: %s",
                           e.per_kg ? "force_per_kg" : "force", e.force[0], e.force[1], e.force[2], e.push_duration,
                           e.heading_frame ? "heading" : "world");
        if (!e.link.empty()) n += std::snprintf(buf + n, sizeof buf - n, ", link: \"%s\"", e.link.c_str());
        n += std::snprintf(buf + n, sizeof buf - n, "}}");
        break;
    }
    f << buf << "\n";
  }
  if (!f) throw std::runtime_error(path + ": cannot write the recorded session");
}

Session loadSession(const std::string& path) {
  std::ifstream in(path, std::ios::ate);
  if (!in) throw SessionError(path, 0, "cannot open the session file");
  if (in.tellg() > (16 << 20)) throw SessionError(path, 0, "a session file of at most 16 MiB was expected");
  in.seekg(0);
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSession(ss.str(), path);
}

}  // namespace walksim
