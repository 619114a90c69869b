#pragma once
// Whole-body inverse kinematics on a RobotModel: the walker's targets -- the whole-body CoM
// (not the pelvis), the trunk orientation and both soles' full 6-D poses -- become a
// floating-base pose and joint positions. The unknowns are the base and the joints between
// the base and the feet (the rest hold their posture). Damped Newton steps on the stacked
// task errors with analytic Jacobians, warm-started from the last solution; joint limits
// clamp the step and are reported; an unreachable target gives the closest pose found,
// flagged, never a NaN.
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/robot/robot_model.h"

namespace walker {

struct IkTargets {
  Eigen::Vector3d com{0, 0, 0};
  Eigen::Matrix3d trunk = Eigen::Matrix3d::Identity();  // orientation of the trunk link
  Eigen::Isometry3d sole[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};  // left, right
};

struct IkResult {
  int iterations = 0;
  double residual = 0;      // |task error| after the last step (m and rad, stacked)
  bool converged = false;   // residual below the tolerance
  bool limited = false;     // some joint sits at a limit
};

struct IkOptions {
  double tolerance = 1e-6;  // stop below this residual
  int max_iterations = 20;
  double damping = 1e-6;    // Levenberg-Marquardt damping (grows when a step fails)
};

class WholeBodyIk {
 public:
  // trunk: link index; feet: link indices and the sole centres in their frames.
  WholeBodyIk(const RobotModel& m, int trunk, const int feet[2], const Eigen::Vector3d sole_center[2],
              const IkOptions& o = {});

  // base and q: the start (warm) and, on return, the solution.
  IkResult solve(const IkTargets& t, Eigen::Isometry3d& base, Eigen::VectorXd& q);

  const std::vector<int>& freeJoints() const { return free_; }  // q indices solved for
  // The kinematics (link poses, joint axes, CoM) of the last solution solve() returned.
  const RobotData& data() const { return d_; }

 private:
  double error(const IkTargets& t, const Eigen::Isometry3d& base, const Eigen::VectorXd& q);

  const RobotModel& m_;
  int trunk_;
  int feet_[2];
  Eigen::Vector3d sole_[2];
  IkOptions opt_;
  std::vector<int> free_;
  RobotData d_;
  Eigen::MatrixXd J_, JtJ_;
  Eigen::VectorXd e_, g_, dx_, qtry_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

// The rotation vector of R (log map), robust near 0 and pi.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R);

}  // namespace walker
