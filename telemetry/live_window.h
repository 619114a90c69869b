#pragma once
// The live view: the video's frames (the 3-D view, overlays, HUD, top view) shown in a window
// as the simulation runs, at `fps` frames per simulated second. Needs a display: build it only
// once that is checked (hasDisplay), since OpenCV aborts without one.
#include <string>
#include <vector>

#include "telemetry/render/frame_renderer.h"
#include "telemetry/row_sink.h"

namespace telemetry {

class LiveWindowSink : public RowSink {
 public:
  LiveWindowSink(const ViewOptions& view, double fps, const walksim::Simulation& sim, int64_t every);
  ~LiveWindowSink() override;
  int frames() const { return frames_; }

  // Whether a window can be opened: an X display named by DISPLAY that answers.
  static bool hasDisplay();

 private:
  void onRow(const walksim::Simulation& sim) override;
  FrameRenderer renderer_;
  double fps_;
  int frames_ = 0;
  FrameHistory history_;
  std::vector<FrameStep> steps_;
  cv::Mat image_;
};

}  // namespace telemetry
