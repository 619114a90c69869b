#include "sim/robot.h"

#include <algorithm>
#include <cmath>

namespace walksim {

SimulatedRobot::SimulatedRobot(const RobotDescription& robot, double gravity, double dt) : r_(robot) {
  const auto feet = r_.footLinks();
  physics::PhysicsParams p = r_.physics;
  p.gravity = gravity;
  h_ = std::make_unique<physics::Humanoid>(r_.model, feet.data(), p, r_.half_sitting_base, r_.half_sitting);
  sensors_ = std::make_unique<SimulatedSensors>(r_, gravity, dt, *h_);
  walker::RobotData d(r_.model);
  walker::forwardKinematics(r_.model, r_.half_sitting_base, r_.half_sitting, d);
  nominal_height_ = d.pose[r_.trunk_index].translation().z();
  measure();
}

void SimulatedRobot::step() {
  h_->step();
  measure();
  sensors_->read(*h_);
}

Eigen::Vector4d SimulatedRobot::sole(int f) const {
  const Eigen::Isometry3d T = h_->linkPose(r_.feet[f].link_index);
  const Eigen::Vector3d c = T * r_.feet[f].center;
  return {c.x(), c.y(), c.z(), yawOf(T.linear())};
}

bool SimulatedRobot::fallen(const Eigen::Isometry3d& T) const {
  const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
  // (negated: a NaN pose counts as a fall)
  return !(T.translation().z() >= 0.8 * nominal_height_) || !(tilt <= 30.0 * M_PI / 180.0);
}

void SimulatedRobot::measure() {
  m_.com = h_->com();
  m_.com_vel = h_->comVelocity();
  if (!h_->cop(m_.cop)) m_.cop = m_.com.head<2>();
  for (int f = 0; f < 2; ++f) m_.sole[f] = sole(f);
  m_.trunk = h_->linkPose(r_.trunk_index);
  m_.fallen = fallen(m_.trunk);
}

}  // namespace walksim
