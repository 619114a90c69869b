#include "walker/qp_solver.h"

#include <cmath>
#include <limits>

namespace walker {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

const char* toString(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::Unbounded: return "unbounded";
  }
  return "?";
}

void QpProblem::resize(int n, int meq, int mA, bool bounds) {
  Q.setZero(n, n);
  p.setZero(n);
  Aeq.setZero(meq, n);
  beq.setZero(meq);
  A.setZero(mA, n);
  lA.setConstant(mA, -kInf);
  uA.setConstant(mA, kInf);
  if (bounds) {
    lb.setConstant(n, -kInf);
    ub.setConstant(n, kInf);
  } else {
    lb.resize(0);
    ub.resize(0);
  }
}

// The constraint `id` as a'x >= b (or a'x = b for an equality).
void QpSolver::normalOf(const QpProblem& qp, int id, Eigen::Ref<Eigen::VectorXd> a, double& b) const {
  const int meq = qp.meq(), mA = qp.mA();
  if (id < meq) {
    a = qp.Aeq.row(id).transpose();
    b = qp.beq[id];
  } else if (id < meq + 2 * mA) {
    const int r = (id - meq) / 2;
    if ((id - meq) % 2 == 0) {
      a = qp.A.row(r).transpose();
      b = qp.lA[r];
    } else {
      a = -qp.A.row(r).transpose();
      b = -qp.uA[r];
    }
  } else {
    const int k = (id - meq - 2 * mA) / 2;
    a.setZero();
    if ((id - meq - 2 * mA) % 2 == 0) {
      a[k] = 1.0;
      b = qp.lb[k];
    } else {
      a[k] = -1.0;
      b = -qp.ub[k];
    }
  }
}

// a'x - b for the constraint `id`; +infinity for an infinite bound.
double QpSolver::slack(const QpProblem& qp, int id, const Eigen::VectorXd& x) const {
  const int meq = qp.meq(), mA = qp.mA();
  if (id < meq) return qp.Aeq.row(id).dot(x) - qp.beq[id];
  if (id < meq + 2 * mA) {
    const int r = (id - meq) / 2;
    const double ax = qp.A.row(r).dot(x);
    return (id - meq) % 2 == 0 ? ax - qp.lA[r] : qp.uA[r] - ax;
  }
  const int k = (id - meq - 2 * mA) / 2;
  return (id - meq - 2 * mA) % 2 == 0 ? x[k] - qp.lb[k] : qp.ub[k] - x[k];
}

// Appends the constraint whose d_ = J'a was computed: Givens rotations zero d_[k+1..n)
// (rotating J's columns alike), and d_[0..k] becomes R's new column.
bool QpSolver::addToFactor(int /*unused*/) {
  const int n = n_;
  for (int i = n - 1; i > k_; --i) {
    const double a = d_[i - 1], b = d_[i];
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    d_[i - 1] = h;
    d_[i] = 0.0;
    for (int row = 0; row < n; ++row) {
      const double j0 = J_(row, i - 1), j1 = J_(row, i);
      J_(row, i - 1) = c * j0 + s * j1;
      J_(row, i) = -s * j0 + c * j1;
    }
  }
  if (std::abs(d_[k_]) <= opt_.dependence_tol) return false;
  R_.col(k_).head(k_ + 1) = d_.head(k_ + 1);
  ++k_;
  return true;
}

// Removes the active constraint at factor position pos and restores R's triangle.
void QpSolver::dropFromFactor(int pos) {
  const int n = n_;
  for (int j = pos; j < k_ - 1; ++j) R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  for (int j = pos; j < k_ - 1; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    for (int col = j; col < k_ - 1; ++col) {
      const double r0 = R_(j, col), r1 = R_(j + 1, col);
      R_(j, col) = c * r0 + s * r1;
      R_(j + 1, col) = -s * r0 + c * r1;
    }
    for (int row = 0; row < n; ++row) {
      const double j0 = J_(row, j), j1 = J_(row, j + 1);
      J_(row, j) = c * j0 + s * j1;
      J_(row, j + 1) = -s * j0 + c * j1;
    }
  }
  isActive_[W_[pos]] = 0;
  W_.erase(W_.begin() + pos);
  for (int j = pos; j < k_ - 1; ++j) lam_[j] = lam_[j + 1];
  --k_;
}

// x and multipliers of min 1/2 x'Qx + lin'x s.t. the active rows as equalities:
//   x = J1 R^-T bW - J2 J2' lin,   lambda = R^-1 (R^-T bW + J1' lin).
void QpSolver::solveSubproblem(const QpProblem& qp, const Eigen::VectorXd& lin) {
  const int n = n_, k = k_;
  auto a = a_.head(n);
  for (int j = 0; j < k; ++j) {
    double b;
    normalOf(qp, W_[j], a, b);
    bW_[j] = b;
  }
  w_.head(n).noalias() = J_.transpose() * lin;
  auto Rk = R_.topLeftCorner(k, k).triangularView<Eigen::Upper>();
  Eigen::VectorXd& x = xs_;  // the caller copies it out
  d_.head(k) = Rk.transpose().solve(bW_.head(k));
  x.head(n).noalias() = J_.leftCols(k) * d_.head(k);
  x.head(n).noalias() -= J_.rightCols(n - k) * w_.segment(k, n - k);
  lam_.head(k) = Rk.solve(d_.head(k) + w_.head(k));
}

// The active set in the caller's numbering; an equality-like row or bound is reported on the
// side whose multiplier is non-negative.
void QpSolver::exportActiveSet(QpResult& out) const {
  out.active.resize(k_);
  out.multipliers.resize(k_);
  for (int j = 0; j < k_; ++j) {
    const int id = W_[j];
    const bool twin = fixed_[id] && id >= meq_ && lam_[j] < 0.0;
    out.active[j] = twin ? id + 1 : id;
    out.multipliers[j] = twin ? -lam_[j] : lam_[j];
  }
}

QpStatus QpSolver::dualActiveSet(const QpProblem& qp, const Eigen::VectorXd& lin,
                                 const std::vector<int>& warm, QpResult& out) {
  const int n = qp.n(), meq = qp.meq(), mA = qp.mA();
  const int total = meq + 2 * mA + (qp.hasBounds() ? 2 * n : 0);
  n_ = n;
  meq_ = meq;
  k_ = 0;
  W_.clear();
  isActive_.assign(total, 0);
  J_.setIdentity(n, n);
  llt_.matrixU().solveInPlace(J_);  // J = L^-T
  R_.resize(n, n);
  d_.resize(n); z_.resize(n); r_.resize(n); a_.resize(n);
  lam_.resize(n); bW_.resize(n); w_.resize(n); xs_.resize(n);
  rownorm_.resize(total);
  for (int id = 0; id < total; ++id) {
    if (id < meq) rownorm_[id] = qp.Aeq.row(id).norm();
    else if (id < meq + 2 * mA) rownorm_[id] = qp.A.row((id - meq) / 2).norm();
    else rownorm_[id] = 1.0;
    if (rownorm_[id] == 0.0) rownorm_[id] = 1.0;
  }
  Eigen::VectorXd& x = out.x;
  x.resize(n);
  w_.noalias() = J_.transpose() * lin;
  x.noalias() = -J_ * w_;  // unconstrained minimum
  out.iterations = 0;
  auto a = a_.head(n);
  double b = 0.0;

  // equalities first, and rows or bounds whose two sides coincide; they stay active for good
  fixed_.assign(total, 0);
  eqlike_.clear();
  for (int id = 0; id < meq; ++id) eqlike_.push_back(id);
  for (int r = 0; r < mA; ++r)
    if (qp.lA[r] == qp.uA[r]) eqlike_.push_back(QpConstraintId::lower(meq, r));
  if (qp.hasBounds())
    for (int k = 0; k < n; ++k)
      if (qp.lb[k] == qp.ub[k]) eqlike_.push_back(QpConstraintId::boundLower(meq, mA, k));
  for (int id : eqlike_) {
    fixed_[id] = 1;
    if (id >= meq) isActive_[id + 1] = 1;  // the upper side is the same hyperplane
    normalOf(qp, id, a, b);
    d_.noalias() = J_.transpose() * a;
    const double s = a.dot(x) - b;
    const double dep = d_.tail(n - k_).norm();
    if (dep <= opt_.dependence_tol * rownorm_[id]) {
      if (std::abs(s) > opt_.feas_tol * rownorm_[id] * (1.0 + std::abs(b))) return QpStatus::Infeasible;
      isActive_[id] = 2;
      continue;  // redundant equality
    }
    z_.noalias() = J_.rightCols(n - k_) * d_.tail(n - k_);
    r_.head(k_) = R_.topLeftCorner(k_, k_).triangularView<Eigen::Upper>().solve(d_.head(k_));
    const double t = -s / z_.dot(a);
    x += t * z_;
    lam_.head(k_) -= t * r_.head(k_);
    addToFactor(id);
    isActive_[id] = 1;
    lam_[k_ - 1] = t;
    W_.push_back(id);
    ++out.iterations;
  }

  // hot start: enter the guessed inequalities, then drop those with negative multipliers
  bool warmed = false;
  for (int id : warm) {
    if (id < meq || id >= total || isActive_[id]) continue;
    if (id < meq + 2 * mA && isActive_[meq + ((id - meq) ^ 1)]) continue;  // never both sides of one row
    if (id >= meq + 2 * mA && isActive_[meq + 2 * mA + (((id - meq - 2 * mA) ^ 1))]) continue;
    if (k_ >= n) break;
    normalOf(qp, id, a, b);
    if (!std::isfinite(b)) continue;
    d_.noalias() = J_.transpose() * a;
    if (d_.tail(n - k_).norm() <= 1e-9 * rownorm_[id]) continue;  // dependent on the set
    addToFactor(id);
    W_.push_back(id);
    isActive_[id] = 1;
    warmed = true;
  }
  if (warmed) {
    for (;;) {
      solveSubproblem(qp, lin);
      int worst = -1;
      double most = 0.0;
      for (int j = 0; j < k_; ++j)
        if (!fixed_[W_[j]] && lam_[j] < most) { most = lam_[j]; worst = j; }
      if (worst < 0) break;
      dropFromFactor(worst);
    }
    x = xs_.head(n);
  }

  // the dual method: add the most violated constraint, dropping blocking ones on the way
  for (;;) {
    int p = -1;
    double worst = -opt_.feas_tol;
    for (int id = meq; id < total; ++id) {
      if (isActive_[id]) continue;
      const double s = slack(qp, id, x) / rownorm_[id];
      if (s < worst) { worst = s; p = id; }
    }
    if (p < 0) break;  // optimal
    normalOf(qp, p, a, b);
    double lam_p = 0.0;
    for (;;) {
      if (++out.iterations > opt_.max_iter) {
        exportActiveSet(out);
        return QpStatus::MaxIterations;
      }
      d_.noalias() = J_.transpose() * a;
      z_.noalias() = J_.rightCols(n - k_) * d_.tail(n - k_);
      r_.head(k_) = R_.topLeftCorner(k_, k_).triangularView<Eigen::Upper>().solve(d_.head(k_));
      // dual step: largest t keeping the active inequalities' multipliers >= 0
      double t1 = kInf;
      int l = -1;
      for (int j = 0; j < k_; ++j) {
        if (fixed_[W_[j]] || r_[j] <= 0.0) continue;
        const double tj = lam_[j] / r_[j];
        if (tj < t1) { t1 = tj; l = j; }
      }
      // primal step: the t that makes constraint p active
      const double zn = z_.dot(a);
      const double t2 = zn > opt_.dependence_tol * rownorm_[p] * rownorm_[p] ? -slack(qp, p, x) / zn : kInf;
      if (t1 == kInf && t2 == kInf) {
        if (-slack(qp, p, x) <= 1e3 * opt_.feas_tol * rownorm_[p] * (1.0 + std::abs(b))) {
          isActive_[p] = 2;  // dependent and violated by rounding only: accept as is
          break;
        }
        exportActiveSet(out);
        return QpStatus::Infeasible;
      }
      const double t = std::min(t1, t2);
      if (t2 != kInf) x += t * z_;
      lam_.head(k_) -= t * r_.head(k_);
      lam_p += t;
      if (t2 <= t1) {
        if (!addToFactor(p)) {  // numerically dependent: treat as infeasible
          exportActiveSet(out);
          return QpStatus::Infeasible;
        }
        lam_[k_ - 1] = lam_p;
        W_.push_back(p);
        isActive_[p] = 1;
        break;
      }
      lam_[l] = 0.0;
      dropFromFactor(l);
    }
  }
  exportActiveSet(out);
  return QpStatus::Optimal;
}

void QpSolver::solve(const QpProblem& qp, const std::vector<int>& warm, QpResult& out) {
  const int n = qp.n();
  const double maxdiag = n > 0 ? qp.Q.diagonal().cwiseAbs().maxCoeff() : 1.0;
  llt_.compute(qp.Q);
  bool pd = llt_.info() == Eigen::Success;
  if (pd) {
    const double mindiag = llt_.matrixLLT().diagonal().cwiseAbs().minCoeff();
    pd = mindiag * mindiag > 1e-13 * std::max(maxdiag, 1e-300);
  }
  if (pd) {
    out.status = dualActiveSet(qp, qp.p, warm, out);
    if (out.status != QpStatus::Optimal && !warm.empty()) {
      // a poor guess can lead the dual method through badly scaled iterates: start afresh
      const int it = out.iterations;
      out.status = dualActiveSet(qp, qp.p, {}, out);
      out.iterations += it;
    }
    return;
  }
  // proximal point on the semidefinite problem: x+ = argmin f(x) + mu/2 |x - x_k|^2
  const double mu = opt_.psd_mu * std::max(1.0, maxdiag);
  Qreg_ = qp.Q;
  Qreg_.diagonal().array() += mu;
  llt_.compute(Qreg_);
  if (llt_.info() != Eigen::Success) {
    out.status = QpStatus::Unbounded;  // Q is not even semidefinite
    return;
  }
  Eigen::VectorXd xk = Eigen::VectorXd::Zero(n);
  std::vector<int> act = warm;
  int iters = 0;
  double first_norm = 0.0;
  for (int outer = 0; outer < opt_.psd_max_outer; ++outer) {
    lin_ = qp.p - mu * xk;
    out.status = dualActiveSet(qp, lin_, act, out);
    iters += out.iterations;
    out.iterations = iters;
    if (out.status != QpStatus::Optimal) return;
    const double step = (out.x - xk).norm();
    if (outer == 0) first_norm = out.x.norm();
    // along a direction of zero curvature and descent the iterates march off linearly
    if (!std::isfinite(step) || out.x.norm() > 100.0 * (1.0 + first_norm)) {
      out.status = QpStatus::Unbounded;
      return;
    }
    xk = out.x;
    act = out.active;
    if (step <= 1e-12 * (1.0 + xk.norm())) return;
  }
  out.status = QpStatus::MaxIterations;  // feasible, but not yet stationary
}

}  // namespace walker
