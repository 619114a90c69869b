#include "telemetry/video.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

namespace telemetry {
namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// A folder that can be written into, or std::invalid_argument naming the path.
void checkWritable(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(path).parent_path();
  if (!fs::is_directory(dir)) throw std::invalid_argument(what + " " + path + ": no folder " + dir.string());
  const fs::path probe = dir / ".walksim-write-test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw std::invalid_argument(what + " " + path + ": the folder " + dir.string() + " is not writable");
  std::fclose(f);
  fs::remove(probe);
}

}  // namespace

void parseVideoSize(const std::string& s, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
      w > 8192 || h > 8192 || w % 2 || h % 2)
    throw std::invalid_argument("--video-size " + s + ": expected WIDTHxHEIGHT, even numbers from 16 to 8192 (e.g. 1280x720)");
  width = w;
  height = h;
}

AsyncVideoWriter::AsyncVideoWriter(const std::string& path, double fps, cv::Size size) {
  writer_.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
  if (!writer_.isOpened())
    throw RenderError("--video " + path + ": OpenCV cannot write H.264 (avc1) MP4 here: its FFmpeg back end " +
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
    writer_.write(m);
    const double dt = ms(t0, Clock::now());
    lock.lock();
    encode_ms_ += dt;
    head_ = (head_ + 1) % ring_.size();
    --count_;
    changed_.notify_all();
  }
}

double AsyncVideoWriter::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
  writer_.release();
  return encode_ms_;
}

VideoRecorder::VideoRecorder(const VideoOptions& o, const walksim::RobotDescription* robot, double foot_length,
                             double foot_width)
    : o_(o), renderer_(o.view, robot, foot_length, foot_width) {
  if (!(o_.fps > 0 && o_.fps <= 240)) throw std::invalid_argument("--fps: expected a rate from 0 to 240 frames per second");
  std::sort(o_.snapshots.begin(), o_.snapshots.end());
  if (!o_.snapshots.empty()) checkWritable((std::filesystem::path(o_.snapshot_dir) / "snapshot.png").string(), "--snapshot");
  if (o_.path.empty()) return;
  checkWritable(o_.path, "--video");
  writer_ = std::make_unique<AsyncVideoWriter>(o_.path, o_.fps, cv::Size(o_.view.width, o_.view.height));
}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::offer(const FrameState& f, const std::vector<FrameStep>& steps) {
  history_.add(f);
  bool drawn = false;
  auto draw = [&] {
    if (!drawn) renderer_.draw(f, history_, steps, frame_);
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
    if (!cv::imwrite(path, frame_)) throw RenderError(path + ": cannot write the still");
  }
  last_fallen_ = f.fallen;
}

nlohmann::json VideoRecorder::finish() {
  if (writer_) {
    if (last_fallen_ && !frame_.empty())
      for (int k = 0; k < static_cast<int>(o_.fps); ++k) writer_->write(frame_);  // the fall stays a second on screen
    const auto t0 = Clock::now();
    encode_ms_ = writer_->close();
    wait_ms_ += ms(t0, Clock::now());
    writer_.reset();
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

TimingsSink::TimingsSink(const std::string& path, Clock::time_point started) : path_(path), started_(started) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot open for writing");
  std::fputs("t,qp_us,realtime_factor\n", f_);
}

void TimingsSink::onTick(const walksim::Simulation&, const walksim::Tick& tick) {
  if (!tick.sample) return;
  qp_us_ = tick.times.qp;
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  rtf_ = wall > 0 ? tick.t / wall : 0.0;
  std::fprintf(f_, "%.17g,%.17g,%.17g\n", tick.t, qp_us_, rtf_);
}

void TimingsSink::onEnd(const walksim::Simulation&) {
  const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
  std::fclose(f_);
  f_ = nullptr;
  if (!ok) throw std::runtime_error(path_ + ": cannot write");
}

void frameOf(const walksim::Simulation& sim, FrameState& f) {
  const walker::WalkingReference& r = sim.reference();
  const walker::VelocityCommand& cmd = sim.command();
  const walker::MpcSample& s = sim.walker().lastSample();
  f.t = sim.last().t;
  f.phase = r.phase;
  f.ref = {cmd.vx, cmd.vy, cmd.wz};
  f.com = r.com;
  f.com_vel = r.com_vel.head<2>();
  f.cop = r.cop;
  f.trunk_yaw = r.trunk_yaw;
  for (int k = 0; k < 2; ++k) f.foot[k] = {r.foot[k].x, r.foot[k].y, r.foot[k].z, r.foot[k].yaw, r.foot[k].contact};
  f.qp_iters = s.iterations;
  f.qp_status = walker::toString(s.status);
  const auto& steps = sim.walker().previewedSteps();
  const auto& feet = sim.walker().previewedFeet();
  f.next_count = static_cast<int>(std::min<size_t>({2, steps.size(), feet.size()}));
  for (int k = 0; k < f.next_count; ++k) {
    f.next[k].left = feet[k] == walker::Foot::Left;
    f.next[k].x = steps[k].x;
    f.next[k].y = steps[k].y;
    f.next[k].yaw = steps[k].yaw;
  }
  f.measured = sim.physics();
  if (!f.measured) return;
  const walksim::Measurement& m = sim.measured();
  const physics::Humanoid& h = sim.robot()->humanoid();
  f.meas_com = m.com;
  f.meas_cop = m.cop;
  f.meas_com_vel = m.com_vel.head<2>();
  f.meas_trunk_yaw = walksim::yawOf(m.trunk.linear());
  f.fallen = sim.fallen();
  // the base as the trace has it: position and unit quaternion
  const Eigen::Quaterniond bq(h.basePose().linear());
  f.base = Eigen::Isometry3d::Identity();
  f.base.linear() = bq.toRotationMatrix();
  f.base.translation() = h.basePose().translation();
  f.q = h.q();
}

void stepsOf(const walksim::Simulation& sim, std::vector<FrameStep>& steps) {
  const auto& fs = sim.walker().footsteps();
  for (size_t k = steps.size(); k < fs.size(); ++k) {
    FrameStep s;
    s.left = fs[k].foot == walker::Foot::Left;
    s.t_touchdown = fs[k].t_touchdown;
    s.x = fs[k].x;
    s.y = fs[k].y;
    s.yaw = fs[k].yaw;
    if (sim.physics()) {
      s.measured = true;
      const Eigen::Vector3d& m = sim.landings()[k];
      s.meas_x = m.x();
      s.meas_y = m.y();
      s.meas_yaw = m.z();
    }
    steps.push_back(s);
  }
}

VideoSink::VideoSink(const VideoOptions& o, const walksim::Simulation& sim, int64_t every)
    : rec_(o, sim.robot() ? &sim.robot()->description() : nullptr, sim.params().foot_length, sim.params().foot_width),
      every_(every) {}

void VideoSink::offer(const walksim::Simulation& sim) {
  frameOf(sim, f_);
  if (timings_) {
    f_.qp_us = timings_->qpMicroseconds();
    f_.realtime_factor = timings_->realtimeFactor();
  }
  stepsOf(sim, steps_);
  rec_.offer(f_, steps_);
  last_row_ = sim.last().n;
}

void VideoSink::onTick(const walksim::Simulation& sim, const walksim::Tick& tick) {
  if (tick.n % every_ == 0) offer(sim);
}

void VideoSink::onEnd(const walksim::Simulation& sim) {
  if (sim.nextTick() > 0 && last_row_ != sim.last().n) offer(sim);
  stats_ = rec_.finish();
}

}  // namespace telemetry
