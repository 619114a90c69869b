#pragma once
// A robot's kinematic tree from URDF (parsed with urdfdom): links with inertials and
// geometry, joints with axes and limits. The model is const; kinematics write into a
// separate RobotData workspace and allocate nothing once it is sized.
//
// Configuration: a floating base (the root link's pose) and q, one entry per revolute,
// continuous or prismatic joint, in the order of RobotModel::joints. Velocities: the base's
// linear and angular velocity in the world frame, then dq. Jacobians have 6 + nq columns in
// that order.
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/mpc/input_error.h"

namespace walker {

struct RobotModelError : InputError {  // bad input (walker/mpc/input_error.h): exit 2
  using InputError::InputError;
  const char* kind() const noexcept override { return "robot error"; }
};

struct Geometry {
  enum class Kind { Box, Cylinder, Sphere, Mesh } kind = Kind::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d size{0, 0, 0};  // box
  double radius = 0, length = 0;  // cylinder (along z), sphere
  std::string mesh;                  // the URDF's file name (package:// or relative to the URDF)
  Eigen::Vector3d scale{1, 1, 1};    // mesh
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1};
};

struct RobotLink {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  double mass = 0;        // 0: a massless frame (no <inertial>)
  Eigen::Vector3d com{0, 0, 0};               // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the CoM, link-frame axes
  std::vector<Geometry> visuals, collisions;
};

struct RobotJoint {
  enum class Type { Revolute, Continuous, Prismatic, Fixed } type = Type::Fixed;
  std::string name;
  int parent = -1, child = -1;  // link indices
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in parent frame at q = 0
  Eigen::Vector3d axis{1, 0, 0};  // unit, in the child frame
  double lower = -1e300, upper = 1e300, effort = 0, velocity = 0;
  int q = -1;  // index in q; -1 for a fixed joint
  // A URDF <mimic> joint: not actuated, held where it is with its master at zero (offset,
  // folded into `origin`; its type is then Fixed). The master's name, or empty.
  std::string mimic_of;
  double mimic_offset = 0.0;
};

class RobotModel {
 public:
  // Throws RobotModelError naming the file (or `source`) and the offending element.
  static RobotModel fromUrdfFile(const std::string& path);
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source);

  const std::string& name() const { return name_; }
  const std::vector<RobotLink>& links() const { return links_; }    // parents before children
  const std::vector<RobotJoint>& joints() const { return joints_; } // joints_[i] moves links_[joint child]
  int nq() const { return nq_; }
  int nv() const { return 6 + nq_; }
  double mass() const { return mass_; }
  // The mass of a link and of everything that hangs from it.
  double subtreeMass(int link) const { return subtree_mass_[link]; }
  int linkIndex(const std::string& name) const;   // -1 if absent
  int jointIndex(const std::string& name) const;  // -1 if absent
  // The actuated joint of q entry k.
  const RobotJoint& qJoint(int k) const { return joints_[qjoint_[k]]; }
  // The link a link hangs from (-1 for the root): walk it up to go from a foot to the base.
  int parentLink(int link) const {
    const int j = links_[link].parent_joint;
    return j < 0 ? -1 : joints_[j].parent;
  }

 private:
  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  std::vector<int> qjoint_;
  int nq_ = 0;
  double mass_ = 0;
  std::vector<double> subtree_mass_;
};

struct RobotData {
  explicit RobotData(const RobotModel& m);
  std::vector<Eigen::Isometry3d> pose;  // world pose of each link frame
  std::vector<Eigen::Vector3d> axis;    // world axis of each joint (valid after FK)
  Eigen::Vector3d com{0, 0, 0};
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jcom;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  std::vector<Eigen::Vector3d> v, w;  // each link frame origin's linear and angular velocity (comVelocity)
  std::vector<Eigen::Vector3d> sub_moment;  // each link's subtree's first moment, sum of m p, world frame (comJacobian)
};

// World poses of every link for base pose `base` and joint positions q.
void forwardKinematics(const RobotModel& m, const Eigen::Isometry3d& base, const Eigen::VectorXd& q, RobotData& d);
// Whole-body CoM, from the poses of the last forwardKinematics.
const Eigen::Vector3d& centerOfMass(const RobotModel& m, RobotData& d);
// d.J: [linear; angular] world-frame Jacobian of the point `p_local` of `link` (after FK).
void frameJacobian(const RobotModel& m, RobotData& d, int link, const Eigen::Vector3d& p_local);
// d.Jcom: the CoM Jacobian (after FK), the mass-weighted mean of the links' CoM Jacobians, by
// one pass up the tree: a joint moves the CoM as it moves its subtree's mass centre.
void comJacobian(const RobotModel& m, RobotData& d);
// The CoM's velocity for the base's twist (its frame origin's linear velocity and its angular
// velocity, world frame) and joint rates dq, after FK: d.Jcom times (v, w, dq), by one pass
// down the tree (linear in the links, where the Jacobian is quadratic).
Eigen::Vector3d comVelocity(const RobotModel& m, RobotData& d, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                            const Eigen::VectorXd& dq);
// The joint-space inertia matrix (nv x nv, the floating base's 6 first) in the posture of the
// last forwardKinematics: the sum over links of m Jv'Jv + Jw' I_world Jw at each link's CoM
// (d.J is overwritten). Not for the control loop: it allocates and costs nv^2 per link.
Eigen::MatrixXd massMatrix(const RobotModel& m, RobotData& d);

}  // namespace walker
