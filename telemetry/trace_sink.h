#pragma once
// trace.csv, the contract between the simulation, the plots, the video and the regression
// tests: one row per trace tick (every `every`-th control tick, and the last one), header row,
// SI units, %.17g; the columns are those of telemetry/trace_schema.h (listed in README.md).
// Open loop it has the walker's columns; in physics the measured robot's follow; a servo's
// run ends with the servo's.
#include <string>
#include <vector>

#include "telemetry/csv_writer.h"
#include "telemetry/render/frame.h"
#include "telemetry/row_sink.h"

namespace telemetry {

class TraceSink : public RowSink {
 public:
  // Opens `path` (throws std::runtime_error naming it) with the columns of `sim`'s mode (servo:
  // a visual servo drives it).
  TraceSink(const std::string& path, const walksim::Simulation& sim, int64_t every, bool servo = false);

  // The header of a trace of this simulation.
  static std::vector<std::string> columns(const walksim::Simulation& sim, bool servo = false);

 private:
  void onRow(const walksim::Simulation& sim) override;
  void onFinish(const walksim::Simulation&) override { csv_.close(); }
  CsvWriter csv_;
};

}  // namespace telemetry
