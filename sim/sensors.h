#pragma once
// The simulated robot's proprioceptive sensors, as the description's `sensors:` gives them
// (walker/robot/sensor_params.h): an IMU on a link -- its gyroscope the link's angular
// velocity in its own frame, its accelerometer the link's acceleration less gravity in its own
// frame, both from Bullet's link poses of consecutive physics steps, at the IMU's rate, with
// their bias and white noise -- the joint encoders with their noise, and each sole's force
// sensor (the ground's force in the sole's frame) with its noise. What the state estimator
// reads (walker/control/state_estimator.h).
#include <random>

#include <Eigen/Geometry>

#include "physics/humanoid.h"
#include "walker/control/state_estimator.h"
#include "walker/robot/robot_description.h"

namespace walksim {

// A link's motion over one step from its poses at consecutive steps, as an IMU on it senses it:
// its rotation over the step as an angular velocity (the link's frame), and the change of its
// velocity over the step (world frame). Its first pose is the link at rest.
class LinkMotion {
 public:
  explicit LinkMotion(const Eigen::Isometry3d& first = Eigen::Isometry3d::Identity()) : prev_(first) {}
  void step(const Eigen::Isometry3d& T, double dt) {
    const Eigen::AngleAxisd turn(prev_.linear().transpose() * T.linear());
    w = turn.angle() * turn.axis() / dt;
    const Eigen::Vector3d v = (T.translation() - prev_.translation()) / dt;
    a = (v - vel_) / dt;
    prev_ = T;
    vel_ = v;
  }
  Eigen::Vector3d w{0, 0, 0}, a{0, 0, 0};  // of the last step

 private:
  Eigen::Isometry3d prev_;          // the link, one step ago
  Eigen::Vector3d vel_{0, 0, 0};    // its velocity over the last step
};

class SimulatedSensors {
 public:
  // dt: the control tick (one physics step); the robot at rest in its first pose.
  SimulatedSensors(const RobotDescription& robot, double gravity, double dt, const physics::Humanoid& h);
  // The readings after the physics step that made h's state.
  const SensorReadings& read(const physics::Humanoid& h);
  const SensorReadings& readings() const { return out_; }

 private:
  void readSole(const physics::Humanoid& h, int f);

  const RobotDescription& r_;
  const double g_, dt_;
  const int every_;  // control ticks per IMU sample
  int64_t tick_ = 0;
  LinkMotion imu_motion_;  // of the IMU's link
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  SensorReadings out_;
};

}  // namespace walksim
