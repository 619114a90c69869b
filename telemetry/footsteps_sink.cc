#include "telemetry/footsteps_sink.h"

namespace telemetry {

FootstepsSink::FootstepsSink(const std::string& path, const walksim::Simulation& sim) {
  std::vector<std::string> cols = {"index", "foot", "t_liftoff", "t_touchdown", "x", "y", "yaw"};
  if (sim.physics()) cols.insert(cols.end(), {"meas_x", "meas_y", "meas_yaw"});
  csv_.open(path, cols);
}

void FootstepsSink::onEnd(const walksim::Simulation& sim) {
  for (const auto& s : sim.walker().footsteps()) {
    csv_.integer(s.index).text(walker::name(s.foot).data());
    if (s.t_liftoff < 0) csv_.empty();
    else csv_.num(s.t_liftoff);
    csv_.num(s.t_touchdown).num(s.x).num(s.y).num(s.yaw);
    if (sim.physics()) {
      const Eigen::Vector3d& m = sim.landings()[s.index];
      csv_.num(m.x()).num(m.y()).num(m.z());
    }
    csv_.endRow();
  }
  csv_.close();
}

}  // namespace telemetry
