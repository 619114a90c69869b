#include "telemetry/plot_sink.h"

#include "sim/simulation.h"

namespace telemetry {

void PlotSink::onRow(const walksim::Simulation& sim) {
  series_.add(sim.record());
}

void PlotSink::onFinish(const walksim::Simulation& sim) {
  walksim::stepsOf(sim, steps_);
  const walker::WalkerParams& p = sim.params();
  FigureParams fp{p.foot_length, p.foot_width, p.N * p.T, p.omega(), {}};
  for (const auto& push : sim.pushLog()) {
    const double n = push.force.head<2>().norm();
    if (n > 0) fp.pushes.push_back({push.t, push.force.x() / n, push.force.y() / n});
  }
  drawFigures(dir_, title_, series_, steps_, fp);
}

}  // namespace telemetry
