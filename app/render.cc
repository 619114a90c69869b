#include "app/render.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/session.h"
#include "app/visual_servo.h"
#include "walker/robot/description_reader.h"
#include "telemetry/run_summary.h"
#include "telemetry/figures.h"
#include "telemetry/frame_reader.h"

namespace walksim {
namespace {

namespace fs = std::filesystem;
using telemetry::CsvTable;

nlohmann::json readRunJson(const fs::path& dir) {
  std::ifstream in(dir / "run.json");
  if (!in) throw std::invalid_argument((dir / "run.json").string() + ": cannot open (expected a walksim run's folder)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument((dir / "run.json").string() + ": " + e.what());
  }
}

// What render and plot read of a finished run.
struct RunFiles {
  nlohmann::json run;
  CsvTable trace, footsteps;
  explicit RunFiles(const fs::path& dir)
      : run(readRunJson(dir)),
        trace(CsvTable::load((dir / "trace.csv").string())),
        footsteps(CsvTable::load((dir / "footsteps.csv").string())) {
    // nothing to draw is no video: a 0-frame MP4 and exit 0 looked like one
    if (trace.rows() == 0)
      throw std::invalid_argument((dir / "trace.csv").string() + ": no rows after its header (expected a run's trace)");
  }
  double param(const char* name) const { return run["params"][name].get<double>(); }
};

}  // namespace

int renderRun(RenderOptions opt) {
  const fs::path dir = opt.dir;
  const RunFiles files(dir);
  const CsvTable& trace = files.trace;
  std::unique_ptr<RobotDescription> robot;
  if (files.run.contains("robot"))
    robot = std::make_unique<RobotDescription>(loadRobot(files.run["robot"]["description"].get<std::string>()));
  const bool have_timings = fs::exists(dir / "timings.csv");
  const CsvTable timings = have_timings ? CsvTable::load((dir / "timings.csv").string()) : CsvTable();
  if (!opt.video_given && opt.video.snapshots.empty()) opt.video.path = (dir / "video.mp4").string();
  opt.video.snapshot_dir = dir.string();
  // the session's markers and boxes; a servo's run in physics: its head camera in the corner,
  // drawn again from the traced robot (the run's frames had the camera's noise and blur), with
  // what the servo knew written on it
  const World world = worldFromJson(files.run["session"]);
  opt.video.world = &world;
  telemetry::FrameState f;
  std::unique_ptr<telemetry::FrameRenderer> head;
  cv::Mat seen;
  const int marker = files.run["session"].contains("servo") ? files.run["session"]["servo"]["marker"].get<int>() : -1;
  if (robot && marker >= 0 && !robot->camera.empty()) {
    head = std::make_unique<telemetry::FrameRenderer>(headCameraView(robot->camera_params, true), robot.get(),
                                                      files.param("foot_length"), files.param("foot_width"));
    head->setWorld(&world);
    opt.video.inset = [&]() -> const cv::Mat* {
      static const std::vector<telemetry::FrameStep> none;
      head->draw(f, telemetry::FrameHistory{}, none, seen);
      if (f.servo.active) drawServoState(seen, f.t, marker, f.servo);
      return &seen;
    };
  }
  telemetry::VideoRecorder rec(opt.video, robot.get(), files.param("foot_length"), files.param("foot_width"));
  const std::vector<telemetry::FrameStep> steps = telemetry::readSteps(files.footsteps);
  const telemetry::TraceRows frames(trace, robot ? &robot->model : nullptr);
  size_t timing = 0;  // the last timings row at or before the frame
  for (size_t r = 0; r < trace.rows(); ++r) {
    frames.read(r, f);
    while (have_timings && timing < timings.rows() && timings.number(timing, 0) <= f.t + 1e-12) {
      f.qp_us = timings.number(timing, 1);
      f.realtime_factor = timings.number(timing, 2);
      ++timing;
    }
    rec.offer(f, steps);
  }
  telemetry::printVideo(rec.finish());
  return 0;
}

int plotRun(const std::string& d) {
  const fs::path dir = d;
  const RunFiles files(dir);
  const telemetry::TraceRows frames(files.trace, nullptr);
  telemetry::FrameState f;
  telemetry::RunSeries series;
  for (size_t r = 0; r < files.trace.rows(); ++r) {
    frames.read(r, f);
    series.add(f);
  }
  const std::string name = files.run["session"]["name"].get<std::string>();
  telemetry::FigureParams fp{files.param("foot_length"), files.param("foot_width"), files.param("N") * files.param("T"), 0.0, {}};
  // the session's pushes, in the world frame (a heading-frame one turned by the trunk's yaw then),
  // for the push figures (which need the DCM's omega: none from a run.json without g and com_height)
  const nlohmann::json& params = files.run["params"];
  if (params.contains("g") && params.contains("com_height")) fp.omega = std::sqrt(files.param("g") / files.param("com_height"));
  const nlohmann::json& session = files.run["session"];
  for (const auto& e : session.value("events", nlohmann::json::array())) {
    if (!e.contains("push") || !series.measured) continue;
    const auto& push = e["push"];
    const auto& f = push.contains("force") ? push["force"] : push["force_per_kg"];
    const double t = e["t"].get<double>();
    double x = f.at(0).get<double>(), y = f.at(1).get<double>();
    if (push.value("frame", "world") == "heading") {
      size_t k = 0;
      while (k + 1 < series.t.size() && series.t[k + 1] <= t) ++k;
      const Eigen::Vector2d w = walker::rot2(series.meas_yaw[k]) * Eigen::Vector2d(x, y);
      x = w.x(), y = w.y();
    }
    const double n = std::hypot(x, y);
    if (n > 0) fp.pushes.push_back({t, x / n, y / n});
  }
  telemetry::drawFigures(dir.string(), name, series, telemetry::readSteps(files.footsteps), fp);
  std::printf("walksim: figures of %s redrawn in %s\n", name.c_str(), dir.c_str());
  return 0;
}

}  // namespace walksim
