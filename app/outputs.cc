#include "app/outputs.h"

namespace walksim {
namespace {

std::unique_ptr<telemetry::VideoSink> makeVideo(const OutputOptions& o, const Simulation& sim) {
  if (o.video.path.empty() && o.video.snapshots.empty()) return nullptr;
  telemetry::VideoOptions vo = o.video;
  vo.snapshot_dir = o.dir.string();
  return std::make_unique<telemetry::VideoSink>(vo, sim, o.every);
}

}  // namespace

Outputs::Outputs(const OutputOptions& o, const Simulation& sim, nlohmann::json head, Clock::time_point started)
    : o_(o),
      video_(makeVideo(o, sim)),
      trace_((o.dir / "trace.csv").string(), sim, o.every, o.servo),
      footsteps_((o.dir / "footsteps.csv").string(), sim),
      summary_((o.dir / "run.json").string(), std::move(head), started),
      sinks_(summary_),
      timings_((o.dir / "timings.csv").string(), started) {
  sinks_.add(trace_);
  sinks_.add(footsteps_);
  if (o.plots) sinks_.add(plots_.emplace(o.dir.string(), o.title, o.every));
  sinks_.add(timings_);
  if (video_) sinks_.add(video_->use(timings_));
  if (!o.dump_qp.empty()) sinks_.add(dump_.emplace(o.dump_qp));
  if (o.progress) sinks_.add(progress_.emplace(o.duration));
}

void Outputs::end(const Simulation& sim) {
  sinks_.onEnd(sim);
  summary_.print(o_.title, o_.dir.string());
}

}  // namespace walksim
