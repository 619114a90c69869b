#pragma once
// The run's figures (telemetry/figures.h), drawn when it ends from the simulation's state at
// the trace rows: the figures `walksim plot` draws from the run's files.
#include <string>
#include <vector>

#include "telemetry/figures.h"
#include "telemetry/row_sink.h"

namespace telemetry {

class PlotSink : public RowSink {
 public:
  // dir: the output folder; title: the run's name; `every`: the trace's row interval in ticks.
  PlotSink(const std::string& dir, const std::string& title, int64_t every)
      : RowSink(every), dir_(dir), title_(title) {}

 private:
  void onRow(const walksim::Simulation& sim) override;
  void onFinish(const walksim::Simulation& sim) override;
  std::string dir_, title_;
  RunSeries series_;
  std::vector<FrameStep> steps_;
};

}  // namespace telemetry
