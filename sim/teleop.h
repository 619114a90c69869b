#pragma once
// Driving by keyboard, like a joystick: each key press steps a target velocity by an increment
// (clamped to maxima), and the command handed to the walker ramps towards the target under
// acceleration limits. The same mapping and ramps serve the live keyboard (`walksim teleop`)
// and the key events of a scripted session, so that a recorded session replays exactly.
//   arrows      up/down: forward/back, left/right: turn left/right (always)
//   ros         teleop_twist_keyboard's layout: i , forward/back, j l turn, u o m . forward or
//               back while turning, shift (I < J L U O M >) sideways instead of turning,
//               k stop, q/z all speeds 10% up/down, w/x linear only, e/c angular only
//   wasd        w/s forward/back, a/d turn, q/e sideways left/right
//   space stops (every layout); 8 4 2 6 push the robot (physics): forward, to its left,
//   backward, to its right, in its heading frame, push_impulse over push_duration.
#include <string>
#include <string_view>

#include "sim/driver.h"
#include "walker/mpc/types.h"

namespace walksim {

struct TeleopParams {
  std::string keys = "ros";          // the layout besides the arrows: ros or wasd
  double step_vx = 0.05;             // forward increment per press [m/s]
  double step_vy = 0.025;            // sideways [m/s]
  double step_wz = 0.1;              // turn [rad/s]
  double max_vx = 0.3, max_vy = 0.1, max_wz = 0.5;  // the target's bounds (backwards: max_vx / 2)
  double accel_linear = 0.5;         // the command's ramp [m/s^2]
  double accel_angular = 1.0;        // [rad/s^2]
  double repeat = 0.1;               // a held key's auto-repeat interval [s]
  double push_impulse = 15.0;        // a push key's impulse [N s]
  double push_duration = 0.1;        // over this long [s]
};

class KeyTeleop {
 public:
  explicit KeyTeleop(const TeleopParams& p = {});
  // Whether `key` (a key name: up, down, left, right, space, or one character) means something
  // in this layout.
  bool knows(std::string_view key) const;
  // A key press: the target steps (unknown keys are ignored).
  void press(std::string_view key);
  // Both the target and the command set at once (a session's `set` and `stop`).
  void set(const walker::VelocityCommand& v);
  // The target alone, clamped to the bounds as key presses are; the command ramps towards it
  // (a session's `command`, a joystick's or a network client's analogue command).
  void setTarget(const walker::VelocityCommand& v);
  // The command after one control tick of ramping towards the target.
  const walker::VelocityCommand& step(double dt);
  // The push a push key asked for since the last call, if one did (then true).
  bool takePush(PushCommand& out);

  const walker::VelocityCommand& target() const { return target_; }
  const walker::VelocityCommand& command() const { return cmd_; }
  const TeleopParams& params() const { return p_; }
  // The key map, a line per key, for the help screen.
  std::string help() const;

 private:
  void add(double vx, double vy, double wz);
  void scale(double linear, double angular);
  TeleopParams p_;
  double step_[3];  // the increments, after q/z w/x e/c scaling
  walker::VelocityCommand target_, cmd_;
  int push_key_ = -1;  // the direction of a push asked and not taken [degrees], -1: none
};

// The layouts, for errors naming what is allowed.
bool knownLayout(const std::string& keys);

}  // namespace walksim
