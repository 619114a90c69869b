#pragma once
// A scripted teleop session (YAML):
//   duration: 20.0
//   events:
//     - {t: 0.0, set: {vx: 0.25, vy: 0.0, wz: 0.0}}   # trunk-frame reference; omitted fields keep their value
//     - {t: 6.0, push: {force: [0, 50, 0], duration: 0.1, link: trunk}}
//     - {t: 6.0, push: {force_per_kg: [0, 0.8525, 0], duration: 0.1}}  # 50 N on 58.65 kg
//     - {t: 17.0, stop: {}}                           # every reference back to zero
//     - {t: 3.0, key: up}                             # a key press, as on the teleop keyboard
//     - {t: 4.0, key: {name: j, hold: 0.5}}           # a key held: auto-repeated
//     - {t: 5.0, command: {vx: 0.2, wz: -0.3}}        # a joystick's target: clamped to the teleop
//                                                     # bounds, the command ramps to it (omitted: 0)
//     - {t: 7.0, push: {force: [150, 0, 0], duration: 0.1, frame: heading}}  # x: the robot's forward
//   teleop: {keys: ros, step_vx: 0.05, ...}           # the keyboard's layout and ramps (sim/teleop.h)
//   world:                                            # what stands about (sim/world.h)
//     markers: [{id: 7, size: 0.3, pose: [3.0, 0.0, 1.2, 180]}]   # centre [m], yaw [deg]: where its face looks
//     boxes: [{size: [0.4, 0.4, 1.0], pose: [1.5, 0.6, 0.5, 0], velocity: [0, -0.5]}]  # solid in physics
//   servo: {marker: 7, goal: {distance: 1.0}}         # walk to it by the camera (app/visual_servo.h)
// Bad input throws SessionError with "file:line: what was expected".
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "walker/mpc/input_error.h"
#include "sim/teleop.h"
#include "sim/world.h"
#include "walker/mpc/types.h"

namespace walksim {

struct SessionError : walker::InputError {  // bad input (walker/mpc/input_error.h): exit 2
  using walker::InputError::InputError;
  const char* kind() const noexcept override { return "session error"; }
};

struct SessionEvent {
  enum class Kind { Set, Stop, Push, Key, Command } kind = Kind::Set;
  double t = 0.0;
  int line = 0;  // 1-based line in the session file
  std::optional<double> vx, vy, wz;  // Set, Command (Command: all three given)
  std::array<double, 3> force{0, 0, 0};  // Push [N], world frame; [N/kg] with per_kg
  bool per_kg = false;                   // Push: given as force_per_kg, times the robot's mass
  double push_duration = 0.0;            // Push [s]
  std::string link;                      // Push: empty = the trunk
  bool heading_frame = false;            // Push: the force in the measured trunk's heading frame
  std::string key;                       // Key: its name (a held key is one event per repeat)
};

// A visual servo's task and tuning (app/visual_servo.h): walk to where the feet are centred
// `distance` in front of marker `marker`, along the direction its face looks, facing it.
struct ServoParams {
  int marker = -1;
  int line = 0;                 // of `servo:` in the session file
  double distance = 1.0;        // [m]
  double gain = 1.0;            // of the position error [1/s]
  double yaw_gain = 1.5;        // of the heading error [1/s]
  double max_vx = 0.3, max_vy = 0.1, max_wz = 0.5;  // the command's bounds (and the walker's own)
  double tolerance = 0.01;      // the goal is reached within this [m] ...
  double yaw_tolerance = 1.0;   // ... and this [deg]
  double search_rate = 0.45;    // turning to look for the marker [rad/s] (at most the walker's own limit)
  double lost_timeout = 6.0;    // [s] without the marker, then it stops
  bool sway_cancel = true;      // servo a sway-less virtual camera (the walker knows its sway)
};

struct Session {
  std::string name;  // file name without extension
  std::string path;
  double duration = 0.0;
  std::vector<SessionEvent> events;  // sorted by t (stable)
  TeleopParams teleop;               // how key events move the command
  World world;                       // markers and boxes
  std::optional<ServoParams> servo;  // walk by the camera instead of the events' commands
};

// Plays a session's velocity events forward in time, one control tick (dt) per call: `set` and
// `stop` take effect at once, key presses step a target the command ramps towards.
class SessionPlayer : public CommandSource {
 public:
  SessionPlayer(const Session& s, double dt) : s_(s), dt_(dt), keys_(s.teleop) {}
  // The command source of drive(): the reference in force, the pushes due (push events and
  // push keys).
  void next(double t, const Simulation& sim, TickCommand& out) override;
  // The reference in force at time t (call once per tick, t increasing).
  const walker::VelocityCommand& commandAt(double t);
  // The next push due by time t, each once; null when none is (t must not decrease).
  const SessionEvent* nextPush(double t);

 private:
  const Session& s_;
  double dt_;
  size_t next_ = 0, next_push_ = 0;
  KeyTeleop keys_;
};

Session loadSession(const std::string& path);
// Writes a session that loadSession reads back to the same events (times and numbers printed
// to read back to the same doubles, so that a recorded session replays to the identical
// trace); `header` is its first comment line. Throws std::runtime_error when it cannot write.
void writeSession(const std::string& path, const Session& s, const std::string& header);
// The session as run.json has it: name, path, duration and its events.
nlohmann::json toJson(const Session& s);
// The world of a session as toJson wrote it (run.json's session.world; absent: an empty one).
World worldFromJson(const nlohmann::json& session);
Session parseSession(const std::string& text, const std::string& path);

}  // namespace walksim
