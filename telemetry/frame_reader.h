#pragma once
// Frames read back from a finished run's files: each trace.csv row as the FrameState the live
// run had at that tick (the numbers read back exactly), footsteps.csv as its footsteps.
#include <vector>

#include "telemetry/render/frame.h"
#include "telemetry/trace_reader.h"
#include "telemetry/trace_schema.h"
#include "walker/robot_model.h"

namespace telemetry {

std::vector<FrameStep> readSteps(const CsvTable& footsteps);

// A trace's rows as frames (model: the robot's, for its joints' q_ columns; null: the frames
// have no joint positions, as open loop).
using TraceFrames = TraceRows;

}  // namespace telemetry
