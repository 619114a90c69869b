#include "telemetry/trace_sink.h"

#include "telemetry/trace_schema.h"

namespace telemetry {

std::vector<std::string> TraceSink::columns(const walksim::Simulation& sim) {
  return traceHeader(sim.robot() ? &sim.robot()->description().model : nullptr);
}

TraceSink::TraceSink(const std::string& path, const walksim::Simulation& sim, int64_t every) : RowSink(every) {
  csv_.open(path, columns(sim));
}

void TraceSink::onRow(const walksim::Simulation& sim) {
  writeTraceRow(sim.record(), csv_);
}

}  // namespace telemetry
