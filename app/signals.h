#pragma once
// SIGINT and SIGTERM turned into a request to stop, while one of these lives: the driver ends
// its run at the next tick boundary, its files whole, instead of dying mid-row.
#include <csignal>

namespace walksim {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  // The signal that asked to stop (SIGINT, SIGTERM), or 0.
  static int received();
};

}  // namespace walksim
