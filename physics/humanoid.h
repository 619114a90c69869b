#pragma once
// The humanoid simulated by Bullet: a btMultiBodyDynamicsWorld with a floating-base
// btMultiBody built from walker::RobotModel (same masses, inertias, axes, limits), a ground
// plane with friction, solid boxes, a fixed 1 ms step, a torque PD servo re-applied every step within the
// URDF's effort limits, sensors that report what a real robot's would, and pushes.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/mpc/types.h"
#include "walker/robot/physics_params.h"
#include "walker/robot/robot_model.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace physics {

// A link's body frame for Bullet: at its CoM, along the eigenvectors of its inertia (a right-
// handed frame; any one for equal moments), and the principal moments in that frame. A link
// without products of inertia keeps its own axes.
void principalAxes(const walker::RobotLink& l, Eigen::Isometry3d& body, Eigen::Vector3d& moments);

struct ContactPoint {
  Eigen::Vector3d position{0, 0, 0};  // on the ground, world frame [m]
  Eigen::Vector3d force{0, 0, 0};     // on the robot, world frame [N]
};

struct FootSensor {
  static constexpr int kMaxPoints = 8;
  Eigen::Vector3d force{0, 0, 0};  // total contact force on the sole, world frame [N]
  Eigen::Vector2d cop{0, 0};       // centre of pressure on the ground (valid when force.z() > 0)
  int points = 0;                  // contact points carrying force (the first kMaxPoints are kept)
  double spin_torque = 0;          // the ground's torque on the sole about z from its spinning friction [N m]
  ContactPoint point[kMaxPoints];
};

class Humanoid {
 public:
  // feet: the link indices of the two soles' links (left, right), for the contact sensors.
  Humanoid(const walker::RobotModel& model, const int feet[2], const PhysicsParams& p,
           const Eigen::Isometry3d& base, const Eigen::VectorXd& q0);
  ~Humanoid();
  Humanoid(const Humanoid&) = delete;
  Humanoid& operator=(const Humanoid&) = delete;

  // Servo targets (positions and feed-forward velocities), held until changed; the
  // feed-forward torques are reset to zero.
  void setTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& dq);
  // The same with feed-forward torques added to the PD's (e.g. walker::StaticTorques).
  void setTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau);
  // Standing (both feet down and staying down): the leg joints' implicit damping (motor_damping)
  // is solved soft, row by row, so that the two legs, closed through the ground, do not trade
  // impulses from one step to the next (contact chatter); walking, it is solved hard, with the
  // contacts (see LegDamper in humanoid.cc). Held until changed; false at the start.
  void setStanding(bool standing) { standing_ = standing; }
  // A solid box in the world (size: its sides; pose: its centre's at t = 0), sliding at a
  // constant velocity (world frame [m/s]; zero: it stands), whatever pushes on it: the robot
  // collides with it as with the ground.
  void addObstacle(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, const Eigen::Vector3d& velocity);
  // A force at the CoM of `link`, world frame, for `duration` seconds from now.
  void push(int link, const Eigen::Vector3d& force, double duration);
  // One physics step: servo torques, pushes, Bullet, then the sensors.
  void step();

  // sensors (after the last step)
  const Eigen::Isometry3d& basePose() const { return base_; }   // root link frame
  const Eigen::Vector3d& baseLinearVelocity() const { return v_; }  // of the root link frame origin
  const Eigen::Vector3d& baseAngularVelocity() const { return w_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& dq() const { return dq_; }
  const Eigen::VectorXd& torques() const { return tau_; }
  const FootSensor& foot(int f) const { return feet_[f]; }
  // CoP of all contact forces together; false when nothing touches the ground.
  bool cop(Eigen::Vector2d& out) const;
  double normalForce() const { return feet_[0].force.z() + feet_[1].force.z(); }
  // World pose of a link frame as Bullet has it.
  Eigen::Isometry3d linkPose(int link) const;
  // Whole-body CoM of the model on the measured state (base pose and joint positions).
  const Eigen::Vector3d& com() const { return com_; }
  // Its velocity: the model's CoM Jacobian times the measured generalised velocity (computed
  // once per step, on first use).
  const Eigen::Vector3d& comVelocity();
  // What each link collides as (model order), as built.
  const std::vector<std::vector<walker::CollisionShape>>& collisionShapes() const { return shapes_; }
  // The servo gains in use, per q (after the caps for light loads and the overrides).
  const Eigen::VectorXd& kp() const { return kp_; }
  const Eigen::VectorXd& kd() const { return kd_; }
  // Whole-body CoM from Bullet's own link poses and masses.
  Eigen::Vector3d bulletCom() const;
  double bulletMass() const;
  double time() const { return steps_ * p_.dt; }

 private:
  // the parts of the constructor, in their order
  struct Legs {
    std::vector<bool> leg;       // by q index: on the chain from the base to a foot
    std::vector<int> chain[2];   // the q indices of each foot's chain
  };
  void addBody();
  void addColliders();
  void addGround();
  Legs setInitialState(const Eigen::Isometry3d& base, const Eigen::VectorXd& q0);
  void setServoGains(const Eigen::VectorXd& q0, const Legs& legs);
  void addLegDampers(const Legs& legs);
  void readState();

  const walker::RobotModel& m_;
  // each link's body in Bullet, in its link frame: at its CoM, along the principal axes of its
  // inertia (a btMultiBody link takes a diagonal inertia; CAD exports products of inertia)
  std::vector<Eigen::Isometry3d> body_;
  PhysicsParams p_;
  int feet_link_[2];
  struct Impl;
  std::unique_ptr<Impl> w_impl_;
  btMultiBody* mb_ = nullptr;
  Eigen::VectorXd q_, dq_, qref_, dqref_, tauff_, tau_, kp_, kd_;
  std::vector<std::vector<walker::CollisionShape>> shapes_;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_{0, 0, 0}, w_{0, 0, 0};
  FootSensor feet_[2];
  walker::RobotData data_;  // the model on the measured state (kinematics of the last step)
  Eigen::Vector3d com_{0, 0, 0};
  Eigen::Vector3d com_vel_{0, 0, 0};
  long com_vel_step_ = -1;  // the step com_vel_ belongs to
  struct Push {
    int link;
    Eigen::Vector3d force;
    long until;            // whole steps at the force before this one
    double last_fraction;  // of the force on step `until` (the push's end within it)
  };
  std::vector<Push> pushes_;
  long steps_ = 0;
  bool standing_ = false;
};

}  // namespace physics
