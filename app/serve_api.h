#pragma once
// `walksim serve`'s WebSocket API, JSON text messages (README: "The WebSocket API"):
//   client -> server
//     {"type":"command","vx":0.2,"vy":0,"wz":-0.3}     a joystick's target, trunk frame; clamped
//                                                      to the teleop bounds, the command ramps to it
//     {"type":"key","key":"i"}                         a key of the teleop layout (sim/teleop.h)
//     {"type":"push","impulse":20,"direction":90,"duration":0.1}   [N s], [deg] in the robot's
//     {"type":"push","force":150,"direction":0}                     heading frame (0 forward, 90
//                                                      its left), [s] (default 0.1); or [N]
//     {"type":"stop"}                                  every reference to zero at once
//     {"type":"subscribe","state_hz":30,"frames":true,"frame_hz":30}
//     {"type":"heartbeat"}                             the driver is there (the deadman's)
//   server -> client: hello, state, frame (then the binary JPEG), event, error.
// Parsing checks everything before anything acts: a message is taken whole or refused whole,
// with an error that names the field and what was expected.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim/teleop.h"

namespace walksim::api {

struct Limits {
  size_t max_message = 64 * 1024;  // [bytes]
  std::string keys = "ros";        // the layout whose keys are taken
  // beyond these a value is a mistake (a unit error, garbage), not a wish: refused
  double absurd_speed = 5.0, absurd_rate = 10.0;  // [m/s], [rad/s]
  double max_impulse = 100.0;    // [N s]
  double max_force = 2000.0;     // [N]
  double max_push_duration = 1.0;  // [s]
  double max_state_hz = 100.0, max_frame_hz = 30.0;
};

struct ClientMessage {
  enum class Type { Command, Key, Push, Stop, Subscribe, Heartbeat } type = Type::Heartbeat;
  double vx = 0, vy = 0, wz = 0;  // Command
  std::string key;                // Key
  double force = 0, direction_deg = 0, duration = 0.1;  // Push: force [N] over duration
  double state_hz = 0, frame_hz = 30;  // Subscribe (0: no state)
  bool frames = false;
};

// The message's type name, as the API spells it.
const char* name(ClientMessage::Type t);

// Parses one text message; empty when taken (out filled), else the error's text.
std::string parse(std::string_view text, const Limits& limits, ClientMessage& out);

// {"type":"error","error":WHAT,"about":ABOUT}, serialised.
std::string errorMessage(const std::string& what, const std::string& about);

}  // namespace walksim::api
