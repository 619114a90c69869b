#pragma once
// trace.csv, the contract between the simulation, the plots, the video and the regression
// tests: one row per trace tick (every `every`-th control tick, and the last one), header row,
// SI units, %.17g; the columns are listed in README.md. Open loop it has the walker's columns;
// in physics the measured robot's follow.
#include <string>
#include <vector>

#include "sim/sink.h"
#include "telemetry/csv_writer.h"

namespace telemetry {

// Whether tick n is traced at one row every `every` ticks.
inline bool tracedTick(int64_t n, int64_t every) { return n % every == 0; }

class TraceSink : public walksim::Sink {
 public:
  // Opens `path` (throws std::runtime_error naming it) with the columns of `sim`'s mode.
  TraceSink(const std::string& path, const walksim::Simulation& sim, int64_t every);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  void onEnd(const walksim::Simulation& sim) override;

  // The header of a trace of this simulation.
  static std::vector<std::string> columns(const walksim::Simulation& sim);

 private:
  void row(const walksim::Simulation& sim, double t);
  CsvWriter csv_;
  int64_t every_;
  int64_t last_row_ = -1;  // the tick of the last row written
};

}  // namespace telemetry
