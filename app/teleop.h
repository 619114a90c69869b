#pragma once
// `walksim teleop`: the simulation paced to real time, driven from the terminal's keyboard
// (sim/teleop.h's layouts and ramps), a status line redrawn in place; quitting (Esc, Ctrl-C,
// SIGINT, SIGTERM) or a fall writes the usual outputs, and --record the keystrokes with their
// tick times as a session that `walksim run` replays to the identical trace.
#include <string>

#include "app/run.h"
#include "sim/teleop.h"

namespace walksim {

struct TeleopOptions {
  RunOptions run;       // the robot, the control loops, the outputs (its session_path unused)
  TeleopParams keys;
  std::string record;   // empty: none
  bool live = false;    // a window with the 3-D view
  double max_duration = 3600.0;  // the session ends by itself then [s]
};

int runTeleop(TeleopOptions opt);

}  // namespace walksim
