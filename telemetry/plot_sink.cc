#include "telemetry/plot_sink.h"

#include "telemetry/sim_frames.h"

namespace telemetry {

void PlotSink::onRow(const walksim::Simulation& sim) {
  frameOf(sim, f_);
  series_.add(f_);
}

void PlotSink::onFinish(const walksim::Simulation& sim) {
  stepsOf(sim, steps_);
  const walker::WalkerParams& p = sim.params();
  drawFigures(dir_, title_, series_, steps_, {p.foot_length, p.foot_width, p.N * p.T});
}

}  // namespace telemetry
