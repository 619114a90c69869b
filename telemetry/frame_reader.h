#pragma once
// Footsteps read back from a finished run's footsteps.csv (its trace's rows: TraceRows,
// telemetry/trace_schema.h).
#include <vector>

#include "telemetry/render/frame.h"
#include "telemetry/trace_reader.h"
#include "telemetry/trace_schema.h"
#include "walker/robot/robot_model.h"

namespace telemetry {

std::vector<FrameStep> readSteps(const CsvTable& footsteps);

}  // namespace telemetry
