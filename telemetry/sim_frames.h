#pragma once
// What a frame (and a figure) shows of the running simulation: the same values trace.csv and
// footsteps.csv have for this tick, so that a finished run's files give the same frames.
#include <vector>

#include "sim/simulation.h"
#include "telemetry/render/frame.h"

namespace telemetry {

void frameOf(const walksim::Simulation& sim, FrameState& f);
// Appends the footsteps landed since the last call.
void stepsOf(const walksim::Simulation& sim, std::vector<FrameStep>& steps);

}  // namespace telemetry
