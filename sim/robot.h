#pragma once
// The simulated robot: the humanoid in Bullet (physics::Humanoid) as its description lays it
// out, and what a tick reads of it -- the whole-body CoM and its velocity, the CoP of the
// contact forces, each sole's pose, the trunk's pose -- and the fall test.
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "physics/humanoid.h"
#include "sim/sensors.h"
#include "walker/robot/robot_description.h"

namespace walksim {

// The robot's state after the last physics step, as its sensors give it.
struct Measurement {
  Eigen::Vector3d com{0, 0, 0};      // the model's CoM on the measured joint state [m]
  Eigen::Vector3d com_vel{0, 0, 0};  // its velocity [m/s]
  Eigen::Vector2d cop{0, 0};         // of all contact forces; the CoM's ground projection when nothing touches
  Eigen::Vector4d sole[2];           // left, right: sole centre x, y, z and yaw
  Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
  bool fallen = false;               // fallen() on this state
};

class SimulatedRobot {
 public:
  // The robot stands in half-sitting, soles flat on the ground, under `gravity` (the walker's g,
  // so that the plan and the physics agree). The description must outlive it.
  // dt: the control tick, one physics step (the IMU's rate is counted in them).
  SimulatedRobot(const RobotDescription& robot, double gravity, double dt);

  // Servo targets, held until changed (tau: feed-forward torques, one per q entry).
  void setTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau) {
    h_->setTargets(q, dq, tau);
  }
  // Whether the robot stands (physics::Humanoid::setStanding), from the next step on.
  void setStanding(bool standing) { h_->setStanding(standing); }
  // A force at the CoM of `link`, world frame, for `duration` seconds from the next step.
  void push(int link, const Eigen::Vector3d& force, double duration) { h_->push(link, force, duration); }
  // A solid box (physics::Humanoid::addObstacle).
  void addObstacle(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, const Eigen::Vector3d& velocity) {
    h_->addObstacle(size, pose, velocity);
  }
  // One physics step, then the measurement.
  void step();

  // The ground truth (Bullet's state): the telemetry's and `--state truth`'s.
  const Measurement& measured() const { return m_; }
  // What the robot's own sensors read after the last step (the state estimator's input).
  const SensorReadings& sensors() const { return sensors_->readings(); }
  const physics::Humanoid& humanoid() const { return *h_; }
  const RobotDescription& description() const { return r_; }
  // Sole f's measured pose: the sole centre's position and the link's yaw.
  Eigen::Vector4d sole(int f) const;
  // A fall: the trunk below 80% of its half-sitting height or tilted more than 30 degrees.
  bool fallen() const { return m_.fallen; }

 private:
  void measure();
  bool fallen(const Eigen::Isometry3d& trunk) const;

  const RobotDescription& r_;
  std::unique_ptr<physics::Humanoid> h_;
  std::unique_ptr<SimulatedSensors> sensors_;
  double nominal_height_ = 0;  // trunk link height in half-sitting
  Measurement m_;
};

}  // namespace walksim
