#include "telemetry/plot_sink.h"

#include "sim/simulation.h"

namespace telemetry {

void PlotSink::onRow(const walksim::Simulation& sim) {
  series_.add(sim.record());
}

void PlotSink::onFinish(const walksim::Simulation& sim) {
  walksim::stepsOf(sim, steps_);
  const walker::WalkerParams& p = sim.params();
  drawFigures(dir_, title_, series_, steps_, {p.foot_length, p.foot_width, p.N * p.T});
}

}  // namespace telemetry
