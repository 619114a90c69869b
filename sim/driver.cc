#include "sim/driver.h"

#include <chrono>
#include <thread>

#include "walker/mpc/check.h"

namespace walksim {

namespace {

// The link a push acts on: the one it names, or the trunk (-1: none of that name).
int pushLink(const PushCommand& p, const RobotDescription& robot) {
  return p.link.empty() ? robot.trunk_index : robot.model.linkIndex(p.link);
}

// The pushes of a tick handed to the simulation, in the world frame and in newtons.
void applyPushes(Simulation& sim, const std::vector<PushCommand>& pushes) {
  const SimulatedRobot* robot = sim.robot();
  if (!robot) return;  // pushes act on the physics only
  for (const PushCommand& p : pushes) {
    const int link = pushLink(p, robot->description());
    if (link < 0) throw std::invalid_argument("push: no link '" + p.link + "' in the robot");
    Eigen::Vector3d f = p.force * (p.per_kg ? robot->description().model.mass() : 1.0);
    if (p.heading_frame) f.head<2>() = walker::rot2(yawOf(sim.measured().trunk.linear())) * f.head<2>().eval();
    sim.push(link, f, p.duration);
  }
}

}  // namespace

DriveEnd drive(Simulation& sim, CommandSource& source, Sink& sink, const DriveOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double dt = sim.params().control_dt;
  TickCommand cmd;
  cmd.pushes.reserve(8);
  for (int64_t n = 0; n <= o.last_tick; ++n) {
    if (n > 0 && o.stop && o.stop()) return DriveEnd::Stopped;
    WALKSIM_CHECK(sim.nextTick() == n, "drive() takes a simulation that has not stepped yet");
    cmd.pushes.clear();
    source.next(sim.nextTime(), sim, cmd);
    if (n > 0 && source.done()) return DriveEnd::Stopped;
    applyPushes(sim, cmd.pushes);
    sim.noteServo(cmd.servo);
    sink.onTick(sim, sim.step(cmd.velocity));
    if (sim.diverged()) return DriveEnd::Diverged;
    if (sim.fallen()) return DriveEnd::Fell;
    // paced: this tick's wall time is due at start + (n + 1) dt
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((n + 1) * dt));
    const auto now = o.real_time ? Clock::now() : due;
    if (o.after_tick) o.after_tick(sim, now > due + std::chrono::milliseconds(100));
    if (now < due) std::this_thread::sleep_until(due);
  }
  return DriveEnd::LastTick;
}

}  // namespace walksim
