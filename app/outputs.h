#pragma once
// The outputs every driver writes, as sinks of the loop, in their order: the video first (so
// that no EGL, no encoder or an unwritable file stop the run before it starts), then the
// trace, footsteps, figures, timings, video, QP dump and progress line, the run summary last.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"
#include "telemetry/footsteps_sink.h"
#include "telemetry/plot_sink.h"
#include "telemetry/progress_line.h"
#include "telemetry/qp_dump.h"
#include "telemetry/sinks.h"
#include "telemetry/trace_sink.h"
#include "telemetry/video.h"

namespace walksim {

struct OutputOptions {
  std::filesystem::path dir;
  std::string title;           // the run's name, for the figures
  int64_t every = 1;           // control ticks per trace row
  bool plots = true;
  telemetry::VideoOptions video;  // no path and no snapshots: none
  std::string dump_qp;
  bool progress = false;       // a progress line on stderr
  double duration = 0;         // for the progress line (<= 0: unknown)
  bool servo = false;          // a visual servo drives the run: the trace has its columns
};

class Outputs {
 public:
  using Clock = std::chrono::steady_clock;
  // head: run.json's top level from the driver (session, parameters).
  Outputs(const OutputOptions& o, const Simulation& sim, nlohmann::json head, Clock::time_point started);
  telemetry::Sinks& sinks() { return sinks_; }
  const telemetry::TimingsSink& timings() const { return timings_; }
  telemetry::RunSummary& summary() { return summary_; }
  // Ends the run: every sink's last words, then the summary's lines on stdout.
  void end(const Simulation& sim);

 private:
  OutputOptions o_;
  std::unique_ptr<telemetry::VideoSink> video_;
  telemetry::TraceSink trace_;
  telemetry::FootstepsSink footsteps_;
  telemetry::RunSummary summary_;
  telemetry::Sinks sinks_;
  telemetry::TimingsSink timings_;
  std::optional<telemetry::PlotSink> plots_;
  std::optional<telemetry::QpDumpSink> dump_;
  std::optional<telemetry::ProgressLine> progress_;
};

}  // namespace walksim
