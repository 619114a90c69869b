#include "telemetry/trace_sink.h"

#include "telemetry/trace_schema.h"

namespace telemetry {

std::vector<std::string> TraceSink::columns(const walksim::Simulation& sim, bool servo) {
  return traceHeader(sim.robot() ? &sim.robot()->description().model : nullptr, servo);
}

TraceSink::TraceSink(const std::string& path, const walksim::Simulation& sim, int64_t every, bool servo)
    : RowSink(every) {
  csv_.open(path, columns(sim, servo));
}

void TraceSink::onRow(const walksim::Simulation& sim) {
  writeTraceRow(sim.record(), csv_);
}

}  // namespace telemetry
