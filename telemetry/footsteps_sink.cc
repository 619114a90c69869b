#include "telemetry/footsteps_sink.h"

namespace telemetry {

FootstepsSink::FootstepsSink(const std::string& path, const walksim::Simulation& sim) {
  std::vector<std::string> cols = {"index", "foot", "t_liftoff", "t_touchdown", "x", "y", "yaw"};
  if (sim.physics()) cols.insert(cols.end(), {"meas_x", "meas_y", "meas_yaw", "est_x", "est_y", "est_yaw"});
  csv_.open(path, cols);
}

// Each footstep as it lands (the initial stances at the first tick, when their soles are
// measured), flushed: a run killed outright leaves the steps it made.
void FootstepsSink::onTick(const walksim::Simulation& sim, const walksim::Tick&) {
  if (written_ < sim.walker().footsteps().size()) writeUpTo(sim, sim.walker().footsteps().size());
}

void FootstepsSink::writeUpTo(const walksim::Simulation& sim, size_t end) {
  const auto& steps = sim.walker().footsteps();
  for (; written_ < end; ++written_) {
    const walker::Footstep& s = steps[written_];
    csv_.integer(s.index).text(walker::name(s.foot).data());
    if (s.t_liftoff < 0) csv_.empty();
    else csv_.num(s.t_liftoff);
    csv_.num(s.t_touchdown).num(s.x).num(s.y).num(s.yaw);
    if (sim.physics()) {
      const Eigen::Vector3d &m = sim.landings()[s.index], &e = sim.estimatedLandings()[s.index];
      csv_.num(m.x()).num(m.y()).num(m.z()).num(e.x()).num(e.y()).num(e.z());
    }
    csv_.endRow();
  }
  csv_.flush();
}

void FootstepsSink::onEnd(const walksim::Simulation& sim) {
  writeUpTo(sim, sim.walker().footsteps().size());
  csv_.close();
}

}  // namespace telemetry
