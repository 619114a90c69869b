#pragma once
// The run's PNG plots, drawn when it ends from samples taken at the trace ticks:
// topview.png (paper Fig. 3: CoM, CoP, footsteps), velocity.png (the CoM velocity against its
// reference, world frame), orientation.png (yaw of the trunk and the feet); in physics each
// with the measured robot beside the plan.
#include <string>
#include <vector>

#include "sim/sink.h"

namespace telemetry {

class PlotSink : public walksim::Sink {
 public:
  // dir: the output folder; title: the run's name; `every`: the trace's row interval in ticks.
  PlotSink(const std::string& dir, const std::string& title, int64_t every, int64_t expected_ticks = 0);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  void onEnd(const walksim::Simulation& sim) override;

 private:
  void sample(const walksim::Simulation& sim, double t);
  std::string dir_, title_;
  int64_t every_;
  int64_t last_ = -1;  // the tick of the last sample
  // the walker's plan, and (m*) the measured robot
  std::vector<double> t_, vx_, vy_, rvx_, rvy_, cx_, cy_, zx_, zy_, yaw_, lyaw_, ryaw_, mx_, my_, mvx_, mvy_, myaw_;
};

}  // namespace telemetry
