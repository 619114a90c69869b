// The video's cost per frame on this machine (Google Benchmark): drawing the 3-D view with its
// overlays, reading it back, and encoding it as H.264, for our humanoid mid-walk at 1280x720.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <opencv2/videoio.hpp>

#include "walker/robot/description_reader.h"
#include "sim/simulation.h"
#include "telemetry/video.h"

namespace {

struct Scene {
  walksim::RobotDescription robot = walksim::loadRobot(walksim::defaultRobotPath());
  telemetry::FrameState frame;
  std::vector<telemetry::FrameStep> steps;
  telemetry::FrameHistory history;
  walker::WalkerParams params;
  Scene() {
    walksim::adaptToRobot(robot, params, {});
    walksim::Simulation sim(&robot, params);
    for (int n = 0; n < 3000; ++n) {  // 3 s walking forward
      sim.step({n < 300 ? 0.0 : 0.25, 0.0, 0.0});
      if (n % 5 == 0) {
        frame = sim.record();
        history.add(frame);
      }
    }
    frame = sim.record();
    walksim::stepsOf(sim, steps);
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_DrawFrame(benchmark::State& state) {
  Scene& s = scene();
  telemetry::ViewOptions o;
  o.camera = state.range(0) == 0 ? "follow" : "top";
  telemetry::FrameRenderer r(o, &s.robot, s.params.foot_length, s.params.foot_width);
  cv::Mat img;
  for (auto _ : state) r.draw(s.frame, s.history, s.steps, img);
  const auto& t = r.times();
  state.counters["render_ms"] = t.render / t.frames;
  state.counters["readback_ms"] = t.readback / t.frames;
  state.counters["overlay_ms"] = t.overlay / t.frames;
}
BENCHMARK(BM_DrawFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EncodeFrame(benchmark::State& state) {
  Scene& s = scene();
  telemetry::FrameRenderer r({}, &s.robot, s.params.foot_length, s.params.foot_width);
  cv::Mat img;
  r.draw(s.frame, s.history, s.steps, img);
  const std::string path = (std::filesystem::temp_directory_path() / "walksim-bench.mp4").string();
  cv::VideoWriter w(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 30, img.size());
  int k = 0;
  for (auto _ : state) {
    img.at<cv::Vec3b>(k % img.rows, 0) = cv::Vec3b(k, k, k);  // frames that differ a little
    w.write(img);
    ++k;
  }
}
BENCHMARK(BM_EncodeFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
