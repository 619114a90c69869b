#pragma once
// A driver's sinks, in order, with the run summary last: it times the others on every tick
// and ends after them (its wall time includes their final writes).
#include <vector>

#include "sim/sink.h"
#include "telemetry/run_summary.h"

namespace telemetry {

class Sinks : public walksim::Sink {
 public:
  explicit Sinks(RunSummary& summary) : summary_(summary) {}
  void add(walksim::Sink& s) { sinks_.push_back(&s); }
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override {
    const auto t0 = RunSummary::Clock::now();
    for (walksim::Sink* s : sinks_) s->onTick(sim, tick);
    summary_.addSinkTime(std::chrono::duration<double, std::micro>(RunSummary::Clock::now() - t0).count());
    summary_.onTick(sim, tick);
  }
  void onEnd(const walksim::Simulation& sim) override {
    for (walksim::Sink* s : sinks_) s->onEnd(sim);
    summary_.onEnd(sim, sinks_);
  }

 private:
  RunSummary& summary_;
  std::vector<walksim::Sink*> sinks_;
};

}  // namespace telemetry
