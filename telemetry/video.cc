#include "telemetry/video.h"

#include "walker/mpc/input_error.h"

#include <fstream>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "telemetry/csv_writer.h"
#include "telemetry/png.h"

namespace telemetry {
namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// A folder that can be written into, or std::invalid_argument naming the path.
void checkWritable(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(path).parent_path();
  if (!fs::is_directory(dir)) throw walker::OptionError(what, path, "no folder " + dir.string());
  const fs::path probe = dir / ".walksim-write-test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw walker::OptionError(what, path, "the folder " + dir.string() + " is not writable");
  std::fclose(f);
  fs::remove(probe);
}

}  // namespace

void parseVideoSize(const std::string& s, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
      w > 8192 || h > 8192 || w % 2 || h % 2)
    throw walker::OptionError("video size", s, "expected WIDTHxHEIGHT, even numbers from 16 to 8192 (e.g. 1280x720)");
  width = w;
  height = h;
}

AsyncVideoWriter::AsyncVideoWriter(const std::string& path, double fps, cv::Size size) {
  writer_ = media().openVideo(path, fps, size);
  if (!writer_)
    throw RenderError(path + ": OpenCV cannot write H.264 (avc1) MP4 here: its FFmpeg back end " +
                      "or the libx264 encoder is missing (Debian: libopencv-videoio4.6 with ffmpeg)");
  ring_.resize(4);
  for (cv::Mat& m : ring_) m.create(size, CV_8UC3);
  thread_ = std::thread([this] { run(); });
}

AsyncVideoWriter::~AsyncVideoWriter() {
  if (thread_.joinable()) close();
}

void AsyncVideoWriter::write(const cv::Mat& frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return count_ < ring_.size(); });
  frame.copyTo(ring_[(head_ + count_) % ring_.size()]);
  ++count_;
  changed_.notify_all();
}

void AsyncVideoWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return count_ > 0 || closing_; });
    if (count_ == 0) return;  // closing, and nothing left
    cv::Mat& m = ring_[head_];
    lock.unlock();  // the slot stays ours until count_ drops
    const auto t0 = Clock::now();
    writer_->write(m);
    const double dt = ms(t0, Clock::now());
    lock.lock();
    encode_ms_ += dt;
    head_ = (head_ + 1) % ring_.size();
    --count_;
    changed_.notify_all();
  }
}

namespace {
// Whether an MP4 is whole: its top-level boxes (size, type) tile the file exactly and one of
// them is the index, 'moov'. FFmpeg writes the index last and says nothing through OpenCV when
// it cannot (a full disk left a truncated file, "moov atom not found", and exit 0).
bool wholeMp4(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const uint64_t size = static_cast<uint64_t>(in.tellg());
  uint64_t at = 0;
  bool moov = false;
  while (at + 8 <= size) {
    unsigned char h[16];
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(reinterpret_cast<char*>(h), 8)) return false;
    uint64_t box = (uint64_t{h[0]} << 24) | (uint64_t{h[1]} << 16) | (uint64_t{h[2]} << 8) | h[3];
    if (box == 1) {  // a 64-bit size follows the type
      if (!in.read(reinterpret_cast<char*>(h + 8), 8)) return false;
      box = 0;
      for (int k = 8; k < 16; ++k) box = box << 8 | h[k];
    } else if (box == 0) {
      box = size - at;  // to the end of the file
    }
    if (box < 8 || at + box > size) return false;
    moov = moov || std::string(reinterpret_cast<char*>(h + 4), 4) == "moov";
    at += box;
  }
  return at == size && moov;
}
}  // namespace

double AsyncVideoWriter::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
  writer_->release();
  return encode_ms_;
}

VideoRecorder::VideoRecorder(const VideoOptions& o, const walksim::RobotDescription* robot, double foot_length,
                             double foot_width)
    : o_(o), renderer_(o.view, robot, foot_length, foot_width) {
  renderer_.setWorld(o.world);
  if (!(o_.fps > 0 && o_.fps <= 240)) throw walker::OptionError("fps", "", "expected a rate above 0 and at most 240 frames per second, got " + std::to_string(o_.fps));
  std::sort(o_.snapshots.begin(), o_.snapshots.end());
  if (!o_.snapshots.empty()) checkWritable((std::filesystem::path(o_.snapshot_dir) / "snapshot.png").string(), "snapshot");
  if (o_.path.empty()) return;
  // an MP4 by name: anything else (a command line can take its next flag for the file) would fail
  // below as if the encoder were missing
  std::string ext = std::filesystem::path(o_.path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".mp4") throw walker::OptionError("video", o_.path, "expected a file name ending in .mp4");
  checkWritable(o_.path, "video");
  writer_ = std::make_unique<AsyncVideoWriter>(o_.path, o_.fps, cv::Size(o_.view.width, o_.view.height));
}

VideoRecorder::~VideoRecorder() = default;

// The inset, a quarter of the frame's width, at its top right with a white rim.
void VideoRecorder::drawInset() {
  const cv::Mat* in = o_.inset ? o_.inset() : nullptr;
  if (!in || in->empty()) return;
  const int w = frame_.cols / 4, h = w * in->rows / in->cols, m = 10;
  if (w < 16 || h + 2 * m > frame_.rows) return;
  const cv::Rect where(frame_.cols - w - m, m, w, h);
  cv::resize(*in, inset_, where.size(), 0, 0, cv::INTER_AREA);
  inset_.copyTo(frame_(where));
  cv::rectangle(frame_, where, cv::Scalar(255, 255, 255), 2);
  cv::putText(frame_, "robot's camera", {where.x + 6, where.y + h - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void VideoRecorder::offer(const FrameState& f, const std::vector<FrameStep>& steps) {
  history_.add(f);
  bool drawn = false;
  auto draw = [&] {
    if (!drawn) {
      renderer_.draw(f, history_, steps, frame_);
      drawInset();
    }
    drawn = true;
  };
  // each frame time at the first row at or after it (a sparse trace repeats a frame)
  while (!o_.path.empty() && f.t >= frames_ / o_.fps - 1e-9) {
    draw();
    const auto t0 = Clock::now();
    writer_->write(frame_);
    wait_ms_ += ms(t0, Clock::now());
    ++frames_;
  }
  while (next_snapshot_ < o_.snapshots.size() && f.t >= o_.snapshots[next_snapshot_] - 1e-9) {
    draw();
    char name[64];
    std::snprintf(name, sizeof name, "snapshot-%g.png", o_.snapshots[next_snapshot_++]);
    const std::string path = (std::filesystem::path(o_.snapshot_dir) / name).string();
    try {
      writePng(path, frame_);
    } catch (const std::runtime_error&) {
      throw RenderError(path + ": cannot write the still");
    }
  }
  // a fall ends the run: its frame is drawn, to stay on screen when the video closes
  if (f.fallen) draw();
  last_fallen_ = f.fallen;
}

nlohmann::json VideoRecorder::finish() {
  if (writer_) {
    if (last_fallen_ && !frame_.empty())
      for (int k = 0; k < static_cast<int>(o_.fps); ++k, ++frames_) writer_->write(frame_);  // the fall stays a second on screen
    const auto t0 = Clock::now();
    encode_ms_ = writer_->close();
    wait_ms_ += ms(t0, Clock::now());
    writer_.reset();
    if (!wholeMp4(o_.path))
      throw std::runtime_error(o_.path + ": the video could not be written whole (is the disk full?): it is no playable MP4");
  }
  const FrameTimes& t = renderer_.times();
  const double n = std::max(1, t.frames);
  // the wall time the video took from the run: drawing, and waiting for the encoder (which
  // encodes on its own thread meanwhile)
  const double total = t.render + t.readback + t.overlay + wait_ms_;
  return {{"path", o_.path},
          {"frames", frames_},
          {"fps", o_.fps},
          {"size", {o_.view.width, o_.view.height}},
          {"camera", o_.view.camera},
          {"renderer", renderer_.renderer()},
          {"frame_ms", {{"render", t.render / n}, {"readback", t.readback / n}, {"overlay", t.overlay / n},
                        {"encode", encode_ms_ / std::max(1, frames_)},
                        {"encoder_wait", wait_ms_ / std::max(1, frames_)}}},
          {"wall_s", total / 1000.0},
          {"frames_per_s", total > 0 ? 1000.0 * frames_ / total : 0.0}};
}

TimingsSink::TimingsSink(const std::string& path, Clock::time_point started) : started_(started) {
  csv_.open(path, {"t", "qp_us", "realtime_factor"});
}

void TimingsSink::onTick(const walksim::Simulation&, const walksim::Tick& tick) {
  if (!tick.sample) return;
  qp_us_ = tick.times.qp;
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  rtf_ = wall > 0 ? tick.t / wall : 0.0;
  csv_.num(tick.t).num(qp_us_).num(rtf_).endRow();
}

void TimingsSink::onEnd(const walksim::Simulation&) { csv_.close(); }

VideoSink::VideoSink(const VideoOptions& o, const walksim::Simulation& sim, int64_t every)
    : RowSink(every),
      rec_(o, sim.robot() ? &sim.robot()->description() : nullptr, sim.params().foot_length, sim.params().foot_width) {}

void VideoSink::onRow(const walksim::Simulation& sim) {
  f_ = sim.record();
  if (timings_) {
    f_.qp_us = timings_->qpMicroseconds();
    f_.realtime_factor = timings_->realtimeFactor();
  }
  walksim::stepsOf(sim, steps_);
  rec_.offer(f_, steps_);
}

}  // namespace telemetry
