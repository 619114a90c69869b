#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace walksim {
namespace {

using Clock = std::chrono::steady_clock;
double us(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::micro>(b - a).count(); }

}  // namespace

bool Simulation::finite(const walker::WalkingReference& r) const {
  bool ok = r.com.allFinite() && r.com_vel.allFinite() && r.com_acc.allFinite() && r.cop.allFinite() &&
            std::isfinite(r.trunk_yaw);
  for (const auto& f : r.foot) ok = ok && std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z) && std::isfinite(f.yaw);
  if (robot_) {
    const Measurement& m = robot_->measured();
    ok = ok && m.com.allFinite() && m.com_vel.allFinite() && m.trunk.matrix().allFinite();
  }
  return ok;
}

Simulation::Simulation(const RobotDescription* robot, const walker::WalkerParams& params, const SimulationOptions& o)
    : p_(params), o_(o) {
  if (robot) {
    robot_ = std::make_unique<SimulatedRobot>(*robot, p_.g, p_.control_dt);
    if (o_.world)
      for (const Box& b : o_.world->boxes) robot_->addObstacle(b.size, b.poseAt(0), Eigen::Vector3d(b.velocity.x(), b.velocity.y(), 0));
    controller_ = std::make_unique<WholeBodyController>(*robot, p_, o_.control);
    estimator_ = std::make_unique<StateEstimator>(*robot, p_.g, p_.control_dt);
    estimator_->reset(robot_->humanoid().basePose(), robot_->humanoid().q());
    observe();
    // the walker starts from the simulated robot's stance
    pg_ = std::make_unique<walker::PatternGenerator>(p_, startPose(*robot));
  } else {
    pg_ = std::make_unique<walker::PatternGenerator>(p_);
  }
  pushes_.reserve(16);
  landed_.reserve(1024);
  landed_est_.reserve(1024);
}

void Simulation::observe() {
  if (o_.state == StateSource::Truth) {
    const Measurement& m = robot_->measured();
    observed_.com = m.com;
    observed_.com_vel = m.com_vel;
    for (int f = 0; f < 2; ++f) observed_.sole[f] = m.sole[f];
  } else {
    const StateEstimate& e = estimator_->estimate();
    observed_.com = e.com;
    observed_.com_vel = e.com_vel;
    for (int f = 0; f < 2; ++f) observed_.sole[f] = e.sole[f];
  }
}

Simulation::EstimateError Simulation::estimateError() const {
  const StateEstimate& e = estimator_->estimate();
  const Measurement& m = robot_->measured();
  const Eigen::Vector3d up = e.base.linear().transpose().row(2),
                        true_up = robot_->humanoid().basePose().linear().transpose().row(2);
  return {(e.com - m.com).norm(), (e.com_vel - m.com_vel).head<2>().norm(),
          std::acos(std::clamp(up.dot(true_up), -1.0, 1.0))};
}

void Simulation::push(int link, const Eigen::Vector3d& force, double duration) {
  if (!robot_) return;
  pushes_.push_back({link, force, duration});
  if (push_log_.size() < 1024) push_log_.push_back({nextTime(), force, duration});
}

const Tick& Simulation::step(const walker::VelocityCommand& cmd) {
  tick_ = {};
  tick_.n = n_;
  tick_.t = n_ * p_.control_dt;
  tick_.sample = n_ % p_.ticksPerSample() == 0;
  pg_->setCommand(cmd);
  if (drivesRobot()) {
    if (const auto fb = controller_->footFeedback(*pg_, n_, observed_.sole)) pg_->setMeasuredFoot(fb->foot, fb->measured);
    // the MPC's initial state from the robot's, every sample (within its dead band: the plan's)
    if (tick_.sample && n_ > 0 && o_.control.com_feedback)
      pg_->setMeasuredCom(observed_.com.head<2>(), observed_.com_vel.head<2>());
  }

  // the walker: interpolation, and the MPC at a sample
  const auto t0 = Clock::now();
  const walker::WalkingReference& r = pg_->tick();
  tick_.times.walker = us(t0, Clock::now());
  if (tick_.sample) tick_.times.qp = pg_->lastQpMicroseconds();
  tick_.cop_outside = r.copOutside(pg_->copPolygons());

  if (robot_) {
    for (const Push& p : pushes_) robot_->push(p.link, p.force, p.duration);
    pushes_.clear();
    // the controller's servo targets, then the physics step (none at t = 0: the robot starts
    // where it stands)
    const auto k0 = Clock::now();
    if (o_.drive_robot) controller_->measureSoles(observed_.sole);
    const ServoTargets& s =
        o_.drive_robot ? controller_->track(r, observed_.com, observed_.com_vel, p_.control_dt) : controller_->hold();
    robot_->setTargets(s.q, s.dq, s.tau);
    // standing: the walker's (walker::SupportState::standing), or the servo holding half-sitting
    robot_->setStanding(!o_.drive_robot || pg_->support().standing());
    const auto p0 = Clock::now();
    tick_.times.ik = us(k0, p0);
    if (n_ > 0) robot_->step();
    tick_.times.physics = us(p0, Clock::now());
    if (n_ > 0) estimator_->update(robot_->sensors());
    observe();
    // the measured sole of each footstep that landed
    const auto& steps = pg_->footsteps();
    while (landed_.size() < steps.size()) {
      const int f = static_cast<int>(steps[landed_.size()].foot);
      const Eigen::Vector4d &so = robot_->measured().sole[f], &se = estimator_->estimate().sole[f];
      landed_.emplace_back(so[0], so[1], so[3]);
      landed_est_.emplace_back(se[0], se[1], se[3]);
    }
    if (fall_tick_ < 0 && robot_->measured().fallen) {
      fall_tick_ = n_;
      tick_.fell = true;
    }
  }
  if (diverge_tick_ < 0 && !finite(r)) {
    diverge_tick_ = n_;
    tick_.diverged = true;
  }
  tick_.landed = pg_->footsteps().size() - footsteps_;
  footsteps_ = pg_->footsteps().size();
  ++n_;
  return tick_;
}

}  // namespace walksim
