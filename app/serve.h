#pragma once
// `walksim serve`: the simulation paced to real time as a server. A browser console at `/`
// and a WebSocket API at `/ws` (app/serve_api.h) drive it and watch it: one client drives at
// a time, the others watch; a driver silent for the deadman's time, or gone, brings the
// command to zero. What the driver did is played through a session (the --session's events
// too), so that --record writes it as a session `walksim run` replays to the identical trace.
#include <string>
#include <vector>

#include "app/run.h"
#include "sim/teleop.h"

namespace walksim {

struct ServeOptions {
  RunOptions run;                   // the robot, the control loops, the outputs
  TeleopParams keys;                // the layout and ramps of keys and commands
  std::string session_path;         // empty: none; else its events play at their times
  std::string record;               // empty: none
  double max_duration = 3600.0;     // [s] of simulated time, then the server ends
  std::string listen = "127.0.0.1:8080";  // ADDR:PORT (port 0: any free one)
  std::string token;                // empty: none (loopback only); "auto": one is made
  std::vector<std::string> origins; // browser origins allowed besides the server's own
  double deadman = 0.5;             // [s] of a driver's silence that zeroes the command
  double rate_limit = 100.0;        // messages per second per client (bursts of twice that)
  std::string stream_size = "640x360";  // the frames' size
  int jpeg_quality = 80;
};

int runServe(ServeOptions opt);

}  // namespace walksim
