#pragma once
// Paper §IV: the orientations of the trunk and both feet over the preview, solved as a QP
// before the translation QP (so that the CoP constraints (22) stay linear).
//   objective: trunk yaw rate follows the reference, instantly and on average (27); the
//   feet follow the trunk (28); small jerks.
//   equalities: a foot keeps its yaw while it supports (29) -- its yaw jerk is zero on every
//   interval it spends on the ground, and it lands with zero yaw rate and acceleration; when
//   the preview ends in double support, both feet stop at the same yaw.
//   inequalities: angle between the feet (30); foot-to-trunk angle, rate and acceleration
//   (31)-(33). Foot yaws follow (2)-(4) like the trunk, so swing feet turn smoothly.
// When a limit binds, the trunk turns more slowly rather than breaking it (paper Fig. 5).
#include <vector>

#include <Eigen/Core>

#include "walker/mpc/jerk_integration.h"
#include "walker/mpc/params.h"
#include "walker/mpc/preview.h"
#include "walker/mpc/qp_solver.h"

namespace walker {

struct OrientationPlan {
  Eigen::VectorXd trunk, trunk_rate;  // N+1: yaw and yaw rate at t_i ... t_{i+N}
  Eigen::VectorXd foot[2];            // N+1: yaw of the left and right foot
  double jerk_trunk = 0.0;            // yaw jerks on [t_i, t_{i+1})
  double jerk_foot[2] = {0.0, 0.0};
  QpStatus status = QpStatus::Optimal;
  int iterations = 0;
  int relaxed = 0;  // 0: every constraint; 1: without the equal-yaw stop; 2: limits dropped
};

class OrientationPreview {
 public:
  OrientationPreview(const WalkerParams& p, const JerkIntegration& m);

  // trunk, foot[]: (yaw, rate, acc) at t_i; wz: the yaw-rate reference.
  void solve(const SupportFsm& fsm, const Preview& pv, const Eigen::Vector3d& trunk,
             const Eigen::Vector3d foot[2], double wz, OrientationPlan& out);

  const QpProblem& problem() const { return qp_; }
  const QpResult& result() const { return res_; }

 private:
  void build(const SupportFsm& fsm, const Preview& pv, const Eigen::Vector3d& trunk,
             const Eigen::Vector3d foot[2], double wz, int relax);
  // the parts of build: the variables (returns their number), the objective, the rows
  int layout(const SupportFsm& fsm, const Preview& pv);
  void objective(const Eigen::Vector3d& trunk, const Eigen::Vector3d foot[2], double wz, int n);
  void equalities(const SupportFsm& fsm, const Preview& pv, const Eigen::Vector3d& trunk,
                  const Eigen::Vector3d foot[2], int relax);
  void inequalities(const Eigen::Vector3d& trunk, const Eigen::Vector3d foot[2]);

  const WalkerParams& p_;
  const JerkIntegration& m_;
  Eigen::MatrixXd Ep_;         // mean-rate rows of (16) on C_{i+1}
  Eigen::VectorXd e0_;         // ... and on c_i
  Eigen::MatrixXd Htrunk_;     // the trunk's constant Hessian block
  Eigen::MatrixXd EpUp_, UpTUp_;
  Eigen::VectorXd tp_, vr_, mr_, g_, dev_, jt_, jf_[2];  // workspace
  std::vector<int> free_[2];   // intervals on which each foot turns (is in the air)
  std::vector<int> freeOf_[2]; // interval -> itself when the foot is in the air, else -1
  QpProblem qp_;
  QpSolver solver_;
  QpResult res_;
  std::vector<int> warm_, shifted_;
  int64_t prev_sample_ = -1;
  int cap_ = 0;  // jerk variables per foot (see build)
};

// Rows of the two-step mean-velocity matrix E of eq. (16) over the horizon: row r gives
// (C_{j} - C_{j-2S}) / (2 S T) for j = 2S + r, with C_0 = c_i; returns the matrix on
// C_{i+1..i+N} and the coefficient of c_i per row.
void meanVelocityRows(int N, int two_step_samples, double T, Eigen::MatrixXd& Ep, Eigen::VectorXd& e0);

}  // namespace walker
