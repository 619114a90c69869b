#include "sim/teleop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace walksim {
namespace {

// Steps of (vx, vy, wz), in units of the increments, of the ROS layout's motion keys.
struct Motion {
  char key;
  int vx, vy, wz;
};
constexpr Motion kRos[] = {{'i', 1, 0, 0},  {',', -1, 0, 0}, {'j', 0, 0, 1},  {'l', 0, 0, -1}, {'u', 1, 0, 1},
                           {'o', 1, 0, -1}, {'m', -1, 0, -1}, {'.', -1, 0, 1}, {'I', 1, 0, 0},  {'<', -1, 0, 0},
                           {'J', 0, 1, 0},  {'L', 0, -1, 0}, {'U', 1, 1, 0},  {'O', 1, -1, 0}, {'M', -1, 1, 0},
                           {'>', -1, -1, 0}};
constexpr Motion kWasd[] = {{'w', 1, 0, 0}, {'s', -1, 0, 0}, {'a', 0, 0, 1}, {'d', 0, 0, -1}, {'q', 0, 1, 0}, {'e', 0, -1, 0}};

const Motion* find(const Motion* begin, const Motion* end, char c) {
  const Motion* m = std::find_if(begin, end, [c](const Motion& x) { return x.key == c; });
  return m == end ? nullptr : m;
}

double towards(double from, double to, double max_step) {
  if (from == to) return from;  // (exactly: a command that was set stays as it was)
  return from + std::clamp(to - from, -max_step, max_step);
}

// The push keys, the same in every layout: the direction each pushes the robot towards, in its
// heading frame [degrees counterclockwise from forward], laid out as a numeric keypad's arrows.
int pushDirection(char c) { return c == '8' ? 0 : c == '4' ? 90 : c == '2' ? 180 : c == '6' ? 270 : -1; }

}  // namespace

bool knownLayout(const std::string& keys) { return keys == "ros" || keys == "wasd"; }

KeyTeleop::KeyTeleop(const TeleopParams& p) : p_(p), step_{p.step_vx, p.step_vy, p.step_wz} {}

bool KeyTeleop::knows(std::string_view key) const {
  if (key == "up" || key == "down" || key == "left" || key == "right" || key == "space") return true;
  if (key.size() != 1) return false;
  const char c = key[0];
  if (pushDirection(c) >= 0) return true;
  if (p_.keys == "wasd") return find(std::begin(kWasd), std::end(kWasd), c) != nullptr;
  return find(std::begin(kRos), std::end(kRos), c) != nullptr || std::string_view("kqzwxec").find(c) != std::string_view::npos;
}

void KeyTeleop::add(double vx, double vy, double wz) {
  target_.vx = std::clamp(target_.vx + vx * step_[0], -0.5 * p_.max_vx, p_.max_vx);
  target_.vy = std::clamp(target_.vy + vy * step_[1], -p_.max_vy, p_.max_vy);
  target_.wz = std::clamp(target_.wz + wz * step_[2], -p_.max_wz, p_.max_wz);
}

void KeyTeleop::scale(double linear, double angular) {
  step_[0] *= linear;
  step_[1] *= linear;
  step_[2] *= angular;
  target_.vx = std::clamp(target_.vx * linear, -0.5 * p_.max_vx, p_.max_vx);
  target_.vy = std::clamp(target_.vy * linear, -p_.max_vy, p_.max_vy);
  target_.wz = std::clamp(target_.wz * angular, -p_.max_wz, p_.max_wz);
}

void KeyTeleop::press(std::string_view key) {
  if (key == "up") return add(1, 0, 0);
  if (key == "down") return add(-1, 0, 0);
  if (key == "left") return add(0, 0, 1);
  if (key == "right") return add(0, 0, -1);
  if (key == "space") {
    target_ = {};
    return;
  }
  if (key.size() != 1) return;
  const char c = key[0];
  if (pushDirection(c) >= 0) {
    push_key_ = pushDirection(c);
    return;
  }
  const bool wasd = p_.keys == "wasd";
  const Motion* m = wasd ? find(std::begin(kWasd), std::end(kWasd), c) : find(std::begin(kRos), std::end(kRos), c);
  if (m) return add(m->vx, m->vy, m->wz);
  if (wasd) return;
  switch (c) {
    case 'k': target_ = {}; break;
    case 'q': scale(1.1, 1.1); break;
    case 'z': scale(0.9, 0.9); break;
    case 'w': scale(1.1, 1.0); break;
    case 'x': scale(0.9, 1.0); break;
    case 'e': scale(1.0, 1.1); break;
    case 'c': scale(1.0, 0.9); break;
    default: break;
  }
}

void KeyTeleop::set(const walker::VelocityCommand& v) { target_ = cmd_ = v; }
void KeyTeleop::setTarget(const walker::VelocityCommand& v) {
  target_.vx = std::clamp(v.vx, -0.5 * p_.max_vx, p_.max_vx);
  target_.vy = std::clamp(v.vy, -p_.max_vy, p_.max_vy);
  target_.wz = std::clamp(v.wz, -p_.max_wz, p_.max_wz);
}

const walker::VelocityCommand& KeyTeleop::step(double dt) {
  cmd_.vx = towards(cmd_.vx, target_.vx, p_.accel_linear * dt);
  cmd_.vy = towards(cmd_.vy, target_.vy, p_.accel_linear * dt);
  cmd_.wz = towards(cmd_.wz, target_.wz, p_.accel_angular * dt);
  return cmd_;
}

bool KeyTeleop::takePush(PushCommand& out) {
  if (push_key_ < 0) return false;
  const double a = push_key_ * M_PI / 180.0, f = p_.push_impulse / p_.push_duration;
  out = PushCommand{};
  out.force = {f * std::cos(a), f * std::sin(a), 0.0};
  out.heading_frame = true;
  out.duration = p_.push_duration;
  push_key_ = -1;
  return true;
}

std::string KeyTeleop::help() const {
  std::string h = "arrows: forward / back / turn left / turn right    space: stop    Esc or Ctrl-C: quit    h: this help\r\n";
  char push[160];
  std::snprintf(push, sizeof push, "push (%.3g N s over %.3g s): 8 forward, 4 to the left, 2 backward, 6 to the right\r\n",
                p_.push_impulse, p_.push_duration);
  h += push;
  if (p_.keys == "wasd")
    h += "w s: forward / back    a d: turn left / right    q e: sideways left / right\r\n";
  else
    h += "u i o / j k l / m , . : forward, turn, back (k: stop)    shift: sideways instead of turning\r\n"
         "q/z: all speeds +-10%    w/x: linear only    e/c: angular only\r\n";
  return h;
}

}  // namespace walksim
