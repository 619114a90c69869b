#pragma once
// A progress line on stderr, redrawn in place: simulated time out of the run's duration, the
// percentage, the real-time factor and the steps so far. Only on a terminal (a log stays
// clean) and only once the run has lasted a second; cleared when the run ends.
#include <chrono>
#include <cstdio>

#include "sim/sink.h"

namespace telemetry {

class ProgressLine : public walksim::Sink {
 public:
  using Clock = std::chrono::steady_clock;
  // duration: the run's simulated length [s] (<= 0: unknown); out: where to draw it (a
  // terminal; isTerminal() says whether stderr is one).
  ProgressLine(double duration, std::FILE* out = stderr);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  void onEnd(const walksim::Simulation& sim) override;
  static bool isTerminal(std::FILE* f);
  // The line for simulated time t after `wall` seconds, with `steps` steps made.
  static void format(char* buf, size_t size, double t, double duration, double wall, int steps);

 private:
  double duration_;
  std::FILE* out_;
  Clock::time_point start_, next_;
  bool drawn_ = false;
};

}  // namespace telemetry
