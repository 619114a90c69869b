#include "app/render.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/robot_description.h"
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

}  // namespace

int renderRun(RenderOptions opt) {
  const fs::path dir = opt.dir;
  const nlohmann::json run = readRunJson(dir);
  std::unique_ptr<RobotDescription> robot;
  if (run.contains("robot")) robot = std::make_unique<RobotDescription>(loadRobot(run["robot"]["description"].get<std::string>()));
  const CsvTable trace = CsvTable::load((dir / "trace.csv").string());
  const CsvTable footsteps = CsvTable::load((dir / "footsteps.csv").string());
  const bool have_timings = fs::exists(dir / "timings.csv");
  const CsvTable timings = have_timings ? CsvTable::load((dir / "timings.csv").string()) : CsvTable();
  if (!opt.video_given && opt.video.snapshots.empty()) opt.video.path = (dir / "video.mp4").string();
  opt.video.snapshot_dir = dir.string();
  telemetry::VideoRecorder rec(opt.video, robot.get(), run["params"]["foot_length"].get<double>(),
                               run["params"]["foot_width"].get<double>());
  const std::vector<telemetry::FrameStep> steps = telemetry::readSteps(footsteps);
  const telemetry::TraceFrames frames(trace, robot ? &robot->model : nullptr);
  telemetry::FrameState f;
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
  const nlohmann::json run = readRunJson(dir);
  const CsvTable trace = CsvTable::load((dir / "trace.csv").string());
  const CsvTable footsteps = CsvTable::load((dir / "footsteps.csv").string());
  const telemetry::TraceFrames frames(trace, nullptr);
  telemetry::FrameState f;
  telemetry::RunSeries series;
  for (size_t r = 0; r < trace.rows(); ++r) {
    frames.read(r, f);
    series.add(f);
  }
  const auto& p = run["params"];
  telemetry::drawFigures(dir.string(), run["session"]["name"].get<std::string>(), series, telemetry::readSteps(footsteps),
                         {p["foot_length"].get<double>(), p["foot_width"].get<double>(),
                          p["N"].get<int>() * p["T"].get<double>()});
  std::printf("walksim: figures of %s redrawn in %s\n", run["session"]["name"].get<std::string>().c_str(), dir.c_str());
  return 0;
}

}  // namespace walksim
