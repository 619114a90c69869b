#pragma once
// The run's figures (telemetry/figures.h), drawn when it ends from the simulation's state at
// the trace rows: the figures `walksim plot` draws from the run's files.
#include <string>
#include <vector>

#include "sim/sink.h"
#include "telemetry/figures.h"

namespace telemetry {

class PlotSink : public walksim::Sink {
 public:
  // dir: the output folder; title: the run's name; `every`: the trace's row interval in ticks.
  PlotSink(const std::string& dir, const std::string& title, int64_t every, int64_t expected_ticks = 0);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  void onEnd(const walksim::Simulation& sim) override;

 private:
  void sample(const walksim::Simulation& sim);
  std::string dir_, title_;
  int64_t every_;
  int64_t last_ = -1;  // the tick of the last sample
  FrameState f_;
  RunSeries series_;
  std::vector<FrameStep> steps_;
};

}  // namespace telemetry
