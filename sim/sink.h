#pragma once
// What watches the simulation: the trace, the footsteps, the plots, the run summary, the QP
// dump, the progress line (telemetry/), and any front end's own. A driver steps the
// Simulation and hands every tick to its sinks, then tells them the run is over.
#include <nlohmann/json.hpp>

#include "sim/simulation.h"

namespace walksim {

class Sink {
 public:
  virtual ~Sink() = default;
  // After each step(): `tick` is what it returned; the rest of the state is in `sim`.
  virtual void onTick(const Simulation& sim, const Tick& tick) = 0;
  // The run is over: the last onTick was its last tick (the end of a session, a fall, a quit).
  virtual void onEnd(const Simulation& sim) { (void)sim; }
  // After onEnd: what this sink adds to run.json's summary (its own statistics), if anything.
  virtual void report(nlohmann::json& summary) const { (void)summary; }
};

}  // namespace walksim
