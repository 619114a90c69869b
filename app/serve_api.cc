#include "app/serve_api.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

namespace walksim::api {
namespace {

using json = nlohmann::json;

// Deeper nesting than any message has is garbage (and the parser's recursion is not ours to
// spend on it): refused before parsing.
constexpr int kMaxDepth = 4;

int depthOf(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return deepest;
}

struct Refused {
  std::string what;
};

void onlyFields(const json& m, const std::string& type, std::initializer_list<const char*> allowed) {
  for (const auto& [k, v] : m.items()) {
    if (k == "type") continue;
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || k == a;
      list += std::string(list.empty() ? "" : ", ") + a;
    }
    if (!known)
      throw Refused{"unknown field '" + k + "' (a " + type + " has " + (list.empty() ? "none but 'type'" : list) + ")"};
  }
}

// A finite number within [lo, hi] (or absent: `fallback`).
double number(const json& m, const char* field, double lo, double hi, const char* unit, double fallback, bool required) {
  const auto it = m.find(field);
  if (it == m.end()) {
    if (required) throw Refused{std::string("missing '") + field + "' (" + unit + ")"};
    return fallback;
  }
  if (!it->is_number()) throw Refused{std::string("'") + field + "': expected a number (" + unit + "), got " + it->dump()};
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "'%s': expected %g to %g %s, got %s", field, lo, hi, unit, it->dump().c_str());
    throw Refused{buf};
  }
  return v;
}

}  // namespace

const char* name(ClientMessage::Type t) {
  switch (t) {
    case ClientMessage::Type::Command: return "command";
    case ClientMessage::Type::Key: return "key";
    case ClientMessage::Type::Push: return "push";
    case ClientMessage::Type::Stop: return "stop";
    case ClientMessage::Type::Subscribe: return "subscribe";
    case ClientMessage::Type::Heartbeat: return "heartbeat";
  }
  return "?";
}

std::string parse(std::string_view text, const Limits& limits, ClientMessage& out) {
  if (text.size() > limits.max_message)
    return "a message of " + std::to_string(text.size()) + " bytes: at most " + std::to_string(limits.max_message) +
           " are taken";
  if (depthOf(text) > kMaxDepth) return "malformed message: nested deeper than any message of the API";
  const json m = json::parse(text, nullptr, false);
  if (m.is_discarded()) return "malformed JSON: expected one object like {\"type\":\"command\",\"vx\":0.2}";
  if (!m.is_object()) return "expected a JSON object with a 'type', got " + std::string(m.type_name());
  const auto type = m.find("type");
  if (type == m.end() || !type->is_string()) return "missing 'type' (a string: command, key, push, stop, subscribe or heartbeat)";
  const std::string t = type->get<std::string>();
  ClientMessage c;
  try {
    if (t == "command") {
      c.type = ClientMessage::Type::Command;
      onlyFields(m, t, {"vx", "vy", "wz"});
      c.vx = number(m, "vx", -limits.absurd_speed, limits.absurd_speed, "m/s", 0, false);
      c.vy = number(m, "vy", -limits.absurd_speed, limits.absurd_speed, "m/s", 0, false);
      c.wz = number(m, "wz", -limits.absurd_rate, limits.absurd_rate, "rad/s", 0, false);
    } else if (t == "key") {
      c.type = ClientMessage::Type::Key;
      onlyFields(m, t, {"key"});
      const auto k = m.find("key");
      if (k == m.end() || !k->is_string()) throw Refused{"missing 'key' (a key name: up, down, left, right, space, or a letter)"};
      c.key = k->get<std::string>();
      TeleopParams p;
      p.keys = limits.keys;
      if (c.key.size() > 16 || !KeyTeleop(p).knows(c.key))
        throw Refused{"'key': " + json(c.key).dump() + " is not a key of the " + limits.keys +
                      " layout (arrows up, down, left, right, space, or the layout's letters)"};
    } else if (t == "push") {
      c.type = ClientMessage::Type::Push;
      onlyFields(m, t, {"impulse", "force", "direction", "duration"});
      c.duration = number(m, "duration", 1e-3, limits.max_push_duration, "s", 0.1, false);
      const bool by_impulse = m.contains("impulse"), by_force = m.contains("force");
      if (by_impulse == by_force) throw Refused{"expected one of 'impulse' [N s] or 'force' [N]"};
      c.force = by_impulse ? number(m, "impulse", 0, limits.max_impulse, "N s", 0, true) / c.duration
                           : number(m, "force", 0, limits.max_force, "N", 0, true);
      if (c.force > limits.max_force)
        throw Refused{"'impulse' over 'duration' is a force over " + std::to_string(static_cast<int>(limits.max_force)) +
                      " N: a longer duration"};
      c.direction_deg = number(m, "direction", -360, 360, "degrees, 0 the robot's forward, 90 its left", 0, true);
    } else if (t == "stop") {
      c.type = ClientMessage::Type::Stop;
      onlyFields(m, t, {});
    } else if (t == "subscribe") {
      c.type = ClientMessage::Type::Subscribe;
      onlyFields(m, t, {"state_hz", "frames", "frame_hz"});
      c.state_hz = number(m, "state_hz", 0, limits.max_state_hz, "Hz", 0, false);
      const auto f = m.find("frames");
      if (f != m.end() && !f->is_boolean()) throw Refused{"'frames': expected true or false, got " + f->dump()};
      c.frames = f != m.end() && f->get<bool>();
      c.frame_hz = number(m, "frame_hz", 1, limits.max_frame_hz, "Hz", limits.max_frame_hz, false);
    } else if (t == "heartbeat") {
      c.type = ClientMessage::Type::Heartbeat;
      onlyFields(m, t, {});
    } else {
      return "unknown type " + json(t.substr(0, 40)).dump() + " (expected command, key, push, stop, subscribe or heartbeat)";
    }
  } catch (const Refused& r) {
    return t + ": " + r.what;
  }
  out = c;
  return {};
}

std::string errorMessage(const std::string& what, const std::string& about) {
  return json{{"type", "error"}, {"error", what}, {"about", about}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace walksim::api
