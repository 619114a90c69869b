#pragma once
// `walksim run SESSION --no-physics`: the walker alone, open loop, writing trace.csv,
// footsteps.csv, run.json and the plots into the output folder.
#include <string>

#include "app/session.h"
#include "walker/params.h"

namespace walksim {

struct RunOptions {
  std::string session_path;
  std::string out_dir;       // empty: out/<session name>/
  std::string config_path;   // empty: defaults
  double trace_rate = 200.0; // rows per simulated second
  std::string dump_qp;       // empty: no dump
  bool plots = true;
};

// Returns the process exit code; throws SessionError / ConfigError / std::runtime_error
// for bad input.
int runOpenLoop(const RunOptions& opt);

}  // namespace walksim
