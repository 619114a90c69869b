#pragma once
// `walksim render DIR`: a finished run's video and stills, re-rendered from its files
// (trace.csv, footsteps.csv, timings.csv, run.json) without simulating again; the frames are
// those the live run (`walksim run --video`) drew.
#include <string>

#include "telemetry/video.h"

namespace walksim {

struct RenderOptions {
  std::string dir;              // the run's output folder
  telemetry::VideoOptions video;  // path empty: DIR/video.mp4 (unless only stills are asked for)
  bool video_given = false;
};

int renderRun(RenderOptions opt);

// `walksim plot DIR`: every figure of telemetry/figures.h redrawn from the run's files.
int plotRun(const std::string& dir);

}  // namespace walksim
