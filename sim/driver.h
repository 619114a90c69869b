#pragma once
// The one run loop of every front end (`walksim run`, `teleop`, the sweep's step timing, the
// tests): a command source says what each tick is asked -- the velocity command and any
// pushes -- the Simulation steps, a sink watches, until the last tick, a fall, a non-finite
// state, or a stop (a signal, a quit). Paced to real time or as fast as it goes.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/sink.h"
#include "sim/tick_record.h"

namespace walksim {

// A push asked of the robot: a force at the CoM of a link for a while (physics only).
struct PushCommand {
  std::string link;                // empty: the trunk
  Eigen::Vector3d force{0, 0, 0};  // [N], or [N/kg] with per_kg
  bool per_kg = false;             // the force is per kilogram of the robot's mass
  bool heading_frame = false;      // in the measured trunk's heading frame (x forward), not the world's
  double duration = 0;             // [s]
};

// What one tick is asked.
struct TickCommand {
  walker::VelocityCommand velocity;
  std::vector<PushCommand> pushes;  // due on this tick
  ServoRecord servo;                // a visual servo's view of the tick (for the trace)
};

class CommandSource {
 public:
  virtual ~CommandSource() = default;
  // The command of the tick at time t, once per tick, t increasing (out.pushes comes empty).
  virtual void next(double t, const Simulation& sim, TickCommand& out) = 0;
  // Whether the source ends the run (a quit), asked after next() and before that tick's step.
  virtual bool done() const { return false; }
};

struct DriveOptions {
  int64_t last_tick = std::numeric_limits<int64_t>::max();  // the ticks run are 0 .. last_tick
  bool real_time = false;  // each tick waits for its wall time
  // asked before every tick but the first: a stop from outside (a signal)
  std::function<bool()> stop;
  // after every tick; behind: more than 100 ms late on real time
  std::function<void(const Simulation&, bool behind)> after_tick;
};

enum class DriveEnd { LastTick, Fell, Diverged, Stopped };

// Runs the loop; the sink's onTick sees every tick (its onEnd is the caller's to call).
DriveEnd drive(Simulation& sim, CommandSource& source, Sink& sink, const DriveOptions& o = {});

}  // namespace walksim
