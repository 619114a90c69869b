#pragma once
// The joint torques that hold a configuration still against gravity while the ground pushes
// on the soles: the static part of the equations of motion,
//   tau = -[ sum_b J_b^T m_b g  +  sum_c J_c^T f_c ]_q   (the joint rows),
// gathered subtree by subtree in one sweep from the leaves to the root (no Jacobians). Fed
// forward to the joint servo they supply up front the load the plan calls for (the robot's
// weight on the stance leg, the swing leg's and the arms' own), which a PD supplies only once
// an error has built up.
#include <vector>
#include <Eigen/Core>
#include "walker/robot/robot_model.h"

namespace walker {

struct ContactForce {
  int link = -1;                     // the link the ground pushes on
  Eigen::Vector3d point{0, 0, 0};    // where, world frame [m]
  Eigen::Vector3d force{0, 0, 0};    // on the robot, world frame [N]
};

class StaticTorques {
 public:
  StaticTorques(const RobotModel& m, double g);
  // d: the kinematics of the configuration (forwardKinematics). One torque per q entry,
  // the torque the joint's motor applies to its child link. Allocates nothing.
  const Eigen::VectorXd& compute(const RobotData& d, const ContactForce* contacts, int n);

 private:
  const RobotModel& m_;
  double g_;
  std::vector<Eigen::Vector3d> f_, n_;  // per link: the subtree's external force and moment about the origin
  Eigen::VectorXd tau_;
};

// A sole on the ground: the link, the sole frame's world pose (origin at the sole centre,
// z up) and the half extents of its rectangle.
struct SoleOnGround {
  int link = -1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double half_length = 0, half_width = 0;
  double distance(const Eigen::Vector2d& p) const;  // from p to the rectangle, 0 inside
};

// The ground reaction that gives the CoM the acceleration `com_acc` (the LIPM's, (7)-(8))
// applied at the CoP `cop`, shared by the soles in contact: all on one sole in single support;
// in double support in inverse proportion to the CoP's distance from each rectangle, so a CoP
// inside one sole puts all the weight there and the shares change without a jump when a foot
// lands or lifts. Each share keeps the CoP's offset from the line between the sole centres.
// Writes 0, 1 or 2 contacts.
int groundReaction(double mass, double g, const Eigen::Vector3d& com_acc, const Eigen::Vector2d& cop,
                   const SoleOnGround sole[2], const bool in_contact[2], ContactForce out[2]);

}  // namespace walker
