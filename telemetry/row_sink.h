#pragma once
// A sink that acts at the trace rows: every `every`-th control tick, and the run's last tick
// (a fall, a quit) whether or not it falls on one. The trace, the figures, the video and the
// live window all see the same rows, so that what is drawn from a finished run's trace is what
// was drawn live.
#include <cstdint>

#include "sim/sink.h"

namespace telemetry {

class RowSink : public walksim::Sink {
 public:
  explicit RowSink(int64_t every) : every_(every) {}
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) final {
    if (tick.n % every_ == 0) take(sim);
  }
  void onEnd(const walksim::Simulation& sim) final {
    if (sim.nextTick() > 0 && last_ != sim.last().n) take(sim);
    onFinish(sim);
  }

 protected:
  // One row: the simulation's state at its tick, sim.last().
  virtual void onRow(const walksim::Simulation& sim) = 0;
  // After the last row.
  virtual void onFinish(const walksim::Simulation& sim) { (void)sim; }

 private:
  void take(const walksim::Simulation& sim) {
    onRow(sim);
    last_ = sim.last().n;
  }
  int64_t every_;
  int64_t last_ = -1;  // the tick of the last row
};

}  // namespace telemetry
