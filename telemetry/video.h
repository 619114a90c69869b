#pragma once
// Video and stills of a run: trace rows are offered one by one (from the running simulation,
// or read back from a finished run's files) and a frame is drawn at each frame time, 1/fps
// apart (at the first trace row at or after it), encoded as H.264 MP4 through OpenCV's FFmpeg
// back end (telemetry/media.h); a still is written at each snapshot time. Everything is checked when it is built:
// no EGL device, no H.264 encoder or an unwritable file fail before the run starts.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sink.h"
#include "telemetry/csv_writer.h"
#include "telemetry/media.h"
#include "telemetry/render/frame_renderer.h"
#include "telemetry/row_sink.h"
#include "sim/simulation.h"

namespace telemetry {

struct VideoOptions {
  std::string path;             // the MP4; empty: stills only
  double fps = 30.0;
  ViewOptions view;
  std::vector<double> snapshots;  // times of the stills [s]
  std::string snapshot_dir;       // where they go, as snapshot-<t>.png
  const walksim::World* world = nullptr;  // markers and boxes to draw; null: none
  // a picture in the picture, top right (what the robot's camera saw); null or empty: none
  std::function<const cv::Mat*()> inset;
};

// Parses "WxH" (e.g. 1280x720); throws std::invalid_argument saying what was expected.
void parseVideoSize(const std::string& s, int& width, int& height);

// Encodes frames on a thread of its own, so that the simulation and the rendering go on
// meanwhile; a few frames are buffered (preallocated), and a full buffer waits.
class AsyncVideoWriter {
 public:
  // Throws RenderError when OpenCV cannot write H.264 MP4 to `path`.
  AsyncVideoWriter(const std::string& path, double fps, cv::Size size);
  ~AsyncVideoWriter();
  void write(const cv::Mat& frame);
  // Waits for every frame to be encoded and closes the file; the encoder's wall time [ms].
  double close();

 private:
  void run();
  std::unique_ptr<VideoEncoder> writer_;
  std::vector<cv::Mat> ring_;
  size_t head_ = 0, count_ = 0;  // the oldest frame waiting, and how many wait
  bool closing_ = false;
  double encode_ms_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread thread_;
};

class VideoRecorder {
 public:
  VideoRecorder(const VideoOptions& o, const walksim::RobotDescription* robot, double foot_length, double foot_width);
  ~VideoRecorder();
  // The next trace row; `steps`: the footsteps landed so far (and any later: those are skipped).
  void offer(const FrameState& f, const std::vector<FrameStep>& steps);
  // Closes the video; its statistics (frames, and the wall time of each part per frame).
  nlohmann::json finish();
  const cv::Mat& lastFrame() const { return frame_; }
  int frames() const { return frames_; }

 private:
  void drawInset();
  cv::Mat inset_;
  VideoOptions o_;
  FrameRenderer renderer_;
  std::unique_ptr<AsyncVideoWriter> writer_;
  FrameHistory history_;
  cv::Mat frame_;
  int frames_ = 0;
  size_t next_snapshot_ = 0;
  double encode_ms_ = 0, wait_ms_ = 0;
  bool last_fallen_ = false;
};

// Per MPC sample: the translation QP's solve time and the real-time factor so far, for the
// HUD (timings.csv: t, qp_us, realtime_factor; never in the trace).
class TimingsSink : public walksim::Sink {
 public:
  TimingsSink(const std::string& path, std::chrono::steady_clock::time_point started);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  void onEnd(const walksim::Simulation& sim) override;
  double qpMicroseconds() const { return qp_us_; }
  double realtimeFactor() const { return rtf_; }

 private:
  CsvWriter csv_;
  std::chrono::steady_clock::time_point started_;
  double qp_us_ = NAN, rtf_ = NAN;
};

// The live video: a frame state from the simulation at each trace row.
class VideoSink : public RowSink {
 public:
  VideoSink(const VideoOptions& o, const walksim::Simulation& sim, int64_t every);
  // The HUD shows the QP time and real-time factor these timings keep (a sink before this one).
  VideoSink& use(const TimingsSink& timings) {
    timings_ = &timings;
    return *this;
  }
  void report(nlohmann::json& summary) const override { summary["video"] = stats_; }

 private:
  void onRow(const walksim::Simulation& sim) override;
  void onFinish(const walksim::Simulation&) override { stats_ = rec_.finish(); }
  VideoRecorder rec_;
  const TimingsSink* timings_ = nullptr;
  FrameState f_;
  std::vector<FrameStep> steps_;
  nlohmann::json stats_;
};

}  // namespace telemetry
