#include "telemetry/plot_sink.h"

#include "telemetry/plots.h"
#include "telemetry/trace_sink.h"
#include "walker/types.h"

namespace telemetry {

PlotSink::PlotSink(const std::string& dir, const std::string& title, int64_t every, int64_t expected_ticks)
    : dir_(dir), title_(title), every_(every) {
  for (auto* v : {&t_, &vx_, &vy_, &rvx_, &rvy_, &cx_, &cy_, &zx_, &zy_, &yaw_, &lyaw_, &ryaw_, &mx_, &my_, &mvx_,
                  &mvy_, &myaw_})
    v->reserve(expected_ticks / every + 2);
}

void PlotSink::onTick(const walksim::Simulation& sim, const walksim::Tick& tick) {
  if (!tracedTick(tick.n, every_)) return;
  sample(sim, tick.t);
  last_ = tick.n;
}

void PlotSink::sample(const walksim::Simulation& sim, double t) {
  const walker::WalkingReference& r = sim.reference();
  const walker::VelocityCommand& cmd = sim.command();
  t_.push_back(t);
  vx_.push_back(r.com_vel[0]);
  vy_.push_back(r.com_vel[1]);
  const Eigen::Vector2d v = walker::rot2(r.trunk_yaw) * Eigen::Vector2d(cmd.vx, cmd.vy);
  rvx_.push_back(v.x());
  rvy_.push_back(v.y());
  cx_.push_back(r.com[0]);
  cy_.push_back(r.com[1]);
  if (const auto* robot = sim.robot()) {
    const walksim::Measurement& m = robot->measured();
    mx_.push_back(m.com.x());
    my_.push_back(m.com.y());
    mvx_.push_back(m.com_vel.x());
    mvy_.push_back(m.com_vel.y());
    myaw_.push_back(walksim::yawOf(m.trunk.linear()));
  }
  zx_.push_back(r.cop[0]);
  zy_.push_back(r.cop[1]);
  yaw_.push_back(r.trunk_yaw);
  lyaw_.push_back(r.foot[0].yaw);
  ryaw_.push_back(r.foot[1].yaw);
}

void PlotSink::onEnd(const walksim::Simulation& sim) {
  if (sim.nextTick() > 0 && last_ != sim.last().n) sample(sim, sim.last().t);
  const bool measured = sim.physics();
  const walker::WalkerParams& p = sim.params();
  std::vector<FootRect> feet;
  for (const auto& s : sim.walker().footsteps()) feet.push_back({s.x, s.y, s.yaw, s.foot == walker::Foot::Left});
  std::vector<Series> top = {{zx_, zy_, 0, 0, 0, "CoP", 1}, {cx_, cy_, 30, 30, 220, "CoM", 2}};
  if (measured) top.push_back({mx_, my_, 0, 150, 255, "measured CoM", 1});
  plotTopView(dir_ + "/topview.png",
              title_ + ": CoM (red" + (measured ? ", measured orange" : "") + "), CoP (black), footsteps", top, feet,
              p.foot_length, p.foot_width);
  std::vector<Series> vel = {{t_, rvx_, 220, 120, 30, "ref vx", 1},
                             {t_, rvy_, 140, 200, 90, "ref vy", 1},
                             {t_, vx_, 30, 30, 220, "com vx", 2},
                             {t_, vy_, 30, 140, 240, "com vy", 2}};
  std::vector<Series> yaw = {{t_, yaw_, 30, 30, 220, "trunk", 2},
                             {t_, lyaw_, 200, 140, 60, "left foot", 2},
                             {t_, ryaw_, 60, 160, 60, "right foot", 2}};
  if (measured) {
    vel.push_back({t_, mvx_, 140, 140, 255, "measured vx", 1});
    vel.push_back({t_, mvy_, 140, 210, 255, "measured vy", 1});
    yaw.push_back({t_, myaw_, 0, 0, 0, "measured trunk", 1});
  }
  plotLines(dir_ + "/velocity.png", title_ + ": CoM velocity and reference (world frame)", "t [s]", "m/s", vel);
  plotLines(dir_ + "/orientation.png", title_ + ": yaw of trunk and feet", "t [s]", "rad", yaw);
}

}  // namespace telemetry
