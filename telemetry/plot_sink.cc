#include "telemetry/plot_sink.h"

#include "telemetry/sim_frames.h"
#include "telemetry/trace_sink.h"

namespace telemetry {

PlotSink::PlotSink(const std::string& dir, const std::string& title, int64_t every, int64_t)
    : dir_(dir), title_(title), every_(every) {}

void PlotSink::onTick(const walksim::Simulation& sim, const walksim::Tick& tick) {
  if (tracedTick(tick.n, every_)) sample(sim);
}

void PlotSink::sample(const walksim::Simulation& sim) {
  frameOf(sim, f_);
  series_.add(f_);
  last_ = sim.last().n;
}

void PlotSink::onEnd(const walksim::Simulation& sim) {
  if (sim.nextTick() > 0 && last_ != sim.last().n) sample(sim);
  stepsOf(sim, steps_);
  const walker::WalkerParams& p = sim.params();
  drawFigures(dir_, title_, series_, steps_, {p.foot_length, p.foot_width, p.N * p.T});
}

}  // namespace telemetry
