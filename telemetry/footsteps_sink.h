#pragma once
// footsteps.csv: one row per landed step, `index, foot, t_liftoff, t_touchdown, x, y, yaw`;
// rows 0 and 1 are the initial stances (empty t_liftoff). In physics it adds the measured sole
// at touch-down, `meas_x, meas_y, meas_yaw`. Each row is written as its step lands.
#include <string>

#include "sim/sink.h"
#include "telemetry/csv_writer.h"

namespace telemetry {

class FootstepsSink : public walksim::Sink {
 public:
  // Opens `path` (throws std::runtime_error naming it).
  FootstepsSink(const std::string& path, const walksim::Simulation& sim);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  void onEnd(const walksim::Simulation& sim) override;

 private:
  void writeUpTo(const walksim::Simulation& sim, size_t end);
  CsvWriter csv_;
  size_t written_ = 0;  // footsteps written so far
};

}  // namespace telemetry
