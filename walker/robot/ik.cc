#include "walker/robot/ik.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace walker {

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

WholeBodyIk::WholeBodyIk(const RobotModel& m, int trunk, const int feet[2], const Eigen::Vector3d sole_center[2],
                         const IkOptions& o)
    : m_(m), trunk_(trunk), opt_(o), d_(m) {
  for (int f = 0; f < 2; ++f) {
    feet_[f] = feet[f];
    sole_[f] = sole_center[f];
    // the joints on the chain from the base to this foot
    for (int l = feet[f]; m.parentLink(l) >= 0; l = m.parentLink(l))
      if (const int q = m.joints()[m.links()[l].parent_joint].q; q >= 0) free_.push_back(q);
  }
  const int n = 6 + static_cast<int>(free_.size());
  J_.resize(18, n);
  JtJ_.resize(n, n);
  e_.resize(18);
  g_.resize(n);
  dx_.resize(n);
}

// Stacks the task errors (CoM, trunk, left sole, right sole) into e_ and the Jacobian into
// J_, at (base, q); returns |e|.
double WholeBodyIk::error(const IkTargets& t, const Eigen::Isometry3d& base, const Eigen::VectorXd& q) {
  forwardKinematics(m_, base, q, d_);
  centerOfMass(m_, d_);
  comJacobian(m_, d_);
  // rows r0.. of J_: the given rows of a full (6 + nq)-column Jacobian, base and free joints
  const int nf = static_cast<int>(free_.size());
  auto take = [&](const auto& Jrows, int r0) {
    J_.block(r0, 0, Jrows.rows(), 6) = Jrows.leftCols(6);
    for (int k = 0; k < nf; ++k) J_.block(r0, 6 + k, Jrows.rows(), 1) = Jrows.col(6 + free_[k]);
  };
  e_.segment<3>(0) = t.com - d_.com;
  take(d_.Jcom, 0);
  e_.segment<3>(3) = rotationVector(t.trunk * d_.pose[trunk_].linear().transpose());
  frameJacobian(m_, d_, trunk_, Eigen::Vector3d::Zero());
  take(d_.J.bottomRows<3>(), 3);
  for (int f = 0; f < 2; ++f) {
    const int r0 = 6 + 6 * f;
    const Eigen::Isometry3d& T = d_.pose[feet_[f]];
    e_.segment<3>(r0) = t.sole[f].translation() - T * sole_[f];
    e_.segment<3>(r0 + 3) = rotationVector(t.sole[f].linear() * T.linear().transpose());
    frameJacobian(m_, d_, feet_[f], sole_[f]);
    take(d_.J, r0);
  }
  return e_.norm();
}

// Every exit leaves d_ evaluated at the returned (base, q): a refused step re-evaluates the
// kept point before the loop goes on or ends.
IkResult WholeBodyIk::solve(const IkTargets& t, Eigen::Isometry3d& base, Eigen::VectorXd& q) {
  IkResult r;
  const int nf = static_cast<int>(free_.size());
  double err = error(t, base, q);
  double lambda = opt_.damping;
  while (r.iterations < opt_.max_iterations && err > opt_.tolerance) {
    ++r.iterations;
    // Levenberg-Marquardt step: (J'J + lambda I) dx = J'e
    JtJ_.noalias() = J_.transpose() * J_;
    JtJ_.diagonal().array() += lambda;
    g_.noalias() = J_.transpose() * e_;
    llt_.compute(JtJ_);
    dx_ = llt_.solve(g_);
    if (!dx_.allFinite()) break;
    Eigen::Isometry3d b = base;
    b.translation() += dx_.head<3>();
    const double ang = dx_.segment<3>(3).norm();
    if (ang > 0) b.linear() = Eigen::AngleAxisd(ang, dx_.segment<3>(3) / ang).toRotationMatrix() * base.linear();
    qtry_ = q;
    for (int k = 0; k < nf; ++k) {
      const RobotJoint& j = m_.qJoint(free_[k]);
      qtry_[free_[k]] = std::clamp(q[free_[k]] + dx_[6 + k], j.lower, j.upper);
    }
    const double e2 = error(t, b, qtry_);
    if (e2 < err) {
      base = b;
      q = qtry_;
      err = e2;
      lambda = std::max(opt_.damping, lambda * 0.1);
    } else {
      lambda *= 10.0;  // refused: restore the Jacobian at the kept point, damp harder
      err = error(t, base, q);
      if (lambda > 1e6) break;
    }
  }
  r.residual = err;
  r.converged = err <= opt_.tolerance;
  for (int k = 0; k < nf; ++k) {
    const RobotJoint& j = m_.qJoint(free_[k]);
    if (q[free_[k]] <= j.lower + 1e-9 || q[free_[k]] >= j.upper - 1e-9) r.limited = true;
  }
  return r;
}

}  // namespace walker
