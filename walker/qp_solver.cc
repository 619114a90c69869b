#include "walker/qp_solver.h"

#include <cmath>

#include <Eigen/Jacobi>
#include <cstring>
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
  b = rhsOf(qp, id);
  if (id < meq) {
    a = qp.Aeq.row(id).transpose();
  } else if (id < meq + 2 * mA) {
    const int r = (id - meq) / 2;
    if ((id - meq) % 2 == 0) a = At_.col(r);
    else a = -At_.col(r);
  } else {
    const int k = (id - meq - 2 * mA) / 2;
    a.setZero();
    a[k] = (id - meq - 2 * mA) % 2 == 0 ? 1.0 : -1.0;
  }
}

// b of the constraint `id` as a'x >= b (normalOf's, without the row).
double QpSolver::rhsOf(const QpProblem& qp, int id) const {
  const int meq = qp.meq(), mA = qp.mA();
  if (id < meq) return qp.beq[id];
  if (id < meq + 2 * mA) {
    const int r = (id - meq) / 2;
    return (id - meq) % 2 == 0 ? qp.lA[r] : -qp.uA[r];
  }
  const int k = (id - meq - 2 * mA) / 2;
  return (id - meq - 2 * mA) % 2 == 0 ? qp.lb[k] : -qp.ub[k];
}

// a'x - b for the constraint `id`; +infinity for an infinite bound.
double QpSolver::slack(const QpProblem& qp, int id, const Eigen::VectorXd& x) const {
  const int meq = qp.meq(), mA = qp.mA();
  if (id < meq) return qp.Aeq.row(id).dot(x) - qp.beq[id];
  if (id < meq + 2 * mA) {
    const int r = (id - meq) / 2;
    const double ax = At_.col(r).dot(x);
    return (id - meq) % 2 == 0 ? ax - qp.lA[r] : qp.uA[r] - ax;
  }
  const int k = (id - meq - 2 * mA) / 2;
  return (id - meq - 2 * mA) % 2 == 0 ? x[k] - qp.lb[k] : qp.ub[k] - x[k];
}

// How far (scaled by the row's norm) a dependent constraint may be violated and still be
// taken as satisfied: rounding only.
double QpSolver::acceptable(const QpProblem& qp, int id) const {
  return 1e3 * opt_.feas_tol * (1.0 + std::abs(rhsOf(qp, id)));
}

// Range-space factorisation of the active set: W = L^-1 A_W' (n x k, one column per active
// constraint) and S = A_W Q^-1 A_W' = W'W = Rs'Rs (Rs upper triangular, k x k).

// dir_ = L^-1 a, then u = W' dir_, v_ = Rs^-T u, r_ = Rs^-1 v_ (the dual direction),
// z_ = L^-T (dir_ - W r_) (the primal direction); returns rho^2 = |dir_|^2 - |v_|^2 = a'z.
double QpSolver::direction(const Eigen::Ref<const Eigen::VectorXd>& a) {
  const int n = n_, k = k_;
  dir_.head(n) = a;
  L_->triangularView<Eigen::Lower>().solveInPlace(dir_.head(n));
  v_.head(k).noalias() = Wm_.leftCols(k).transpose() * dir_.head(n);
  Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>().transpose().solveInPlace(v_.head(k));
  r_.head(k) = v_.head(k);
  Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(r_.head(k));
  z_.head(n) = dir_.head(n);
  z_.head(n).noalias() -= Wm_.leftCols(k) * r_.head(k);
  L_->triangularView<Eigen::Lower>().transpose().solveInPlace(z_.head(n));
  return dir_.head(n).squaredNorm() - v_.head(k).squaredNorm();
}

// Appends the constraint whose direction() was just computed; false if it is dependent.
bool QpSolver::addToFactor(double rho2) {
  const double nn = dir_.head(n_).squaredNorm();
  if (!(rho2 > opt_.dependence_tol * nn) || k_ >= n_) return false;
  Wm_.col(k_).head(n_) = dir_.head(n_);
  Rs_.col(k_).head(k_) = v_.head(k_);
  Rs_(k_, k_) = std::sqrt(rho2);
  ++k_;
  return true;
}

// Removes the active constraint at position pos; Givens rotations restore Rs's triangle.
void QpSolver::dropFromFactor(int pos) {
  for (int j = pos; j < k_ - 1; ++j) {
    Wm_.col(j).head(n_) = Wm_.col(j + 1).head(n_);
    Rs_.col(j).head(j + 2) = Rs_.col(j + 1).head(j + 2);
  }
  for (int j = pos; j < k_ - 1; ++j) {
    const double a = Rs_(j, j), b = Rs_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h, s = b / h;
    for (int col = j; col < k_ - 1; ++col) {
      const double r0 = Rs_(j, col), r1 = Rs_(j + 1, col);
      Rs_(j, col) = c * r0 + s * r1;
      Rs_(j + 1, col) = -s * r0 + c * r1;
    }
  }
  isActive_[W_[pos]] = 0;
  W_.erase(W_.begin() + pos);
  for (int j = pos; j < k_ - 1; ++j) lam_[j] = lam_[j + 1];
  --k_;
}

// x and multipliers of min 1/2 x'Qx + lin'x s.t. the active rows as equalities:
//   lambda = S^-1 (bW + W' L^-1 lin),   x = L^-T (W lambda - L^-1 lin).
void QpSolver::solveSubproblem(const QpProblem& qp, const Eigen::VectorXd& lin) {
  const int n = n_, k = k_;
  for (int j = 0; j < k; ++j) bW_[j] = rhsOf(qp, W_[j]);
  w_.head(n) = lin;
  L_->triangularView<Eigen::Lower>().solveInPlace(w_.head(n));
  lam_.head(k) = bW_.head(k);
  lam_.head(k).noalias() += Wm_.leftCols(k).transpose() * w_.head(n);
  Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>().transpose().solveInPlace(lam_.head(k));
  Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(lam_.head(k));
  Eigen::VectorXd& x = xs_;  // the caller copies it out
  x.head(n) = -w_.head(n);
  x.head(n).noalias() += Wm_.leftCols(k) * lam_.head(k);
  L_->triangularView<Eigen::Lower>().transpose().solveInPlace(x.head(n));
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
  Wm_.resize(n, n);
  Rs_.resize(n, n);
  dir_.resize(n); v_.resize(n); z_.resize(n); r_.resize(n); a_.resize(n);
  lam_.resize(n); bW_.resize(n); w_.resize(n); xs_.resize(n);
  rownorm_.resize(total);
  for (int id = 0; id < meq; ++id) rownorm_[id] = qp.Aeq.row(id).norm();
  for (int r = 0; r < mA; ++r) rownorm_[meq + 2 * r] = rownorm_[meq + 2 * r + 1] = At_.col(r).norm();
  for (int id = meq + 2 * mA; id < total; ++id) rownorm_[id] = 1.0;
  for (int id = 0; id < total; ++id)
    if (rownorm_[id] == 0.0) rownorm_[id] = 1.0;
  Eigen::VectorXd& x = out.x;
  x.resize(n);
  x = -lin;  // unconstrained minimum -Q^-1 lin
  L_->triangularView<Eigen::Lower>().solveInPlace(x);
  L_->triangularView<Eigen::Lower>().transpose().solveInPlace(x);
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
    const double s = a.dot(x) - b;
    if (a.squaredNorm() == 0.0) {  // an empty row: consistent or infeasible, nothing to factor
      if (std::abs(b) > opt_.feas_tol) return QpStatus::Infeasible;
      isActive_[id] = 2;
      continue;
    }
    const double rho2 = direction(a);
    if (!(rho2 > opt_.dependence_tol * dir_.head(n).squaredNorm())) {
      if (std::abs(s) > opt_.feas_tol * rownorm_[id] * (1.0 + std::abs(b))) return QpStatus::Infeasible;
      isActive_[id] = 2;
      continue;  // redundant equality
    }
    const double t = -s / z_.dot(a);
    x += t * z_;
    lam_.head(k_) -= t * r_.head(k_);
    addToFactor(rho2);
    isActive_[id] = 1;
    lam_[k_ - 1] = t;
    W_.push_back(id);
    ++out.iterations;
  }

  // hot start: enter the guessed inequalities all at once (W = L^-1 A_W' by one triangular
  // solve, their block of Rs by one Cholesky), then drop those with negative multipliers
  bool warmed = false;
  int kw = 0;
  warmIds_.clear();
  for (int id : warm) {
    if (id < meq || id >= total || isActive_[id]) continue;
    if (id < meq + 2 * mA && isActive_[meq + ((id - meq) ^ 1)]) continue;  // never both sides of one row
    if (id >= meq + 2 * mA && isActive_[meq + 2 * mA + (((id - meq - 2 * mA) ^ 1))]) continue;
    if (k_ + kw >= n) break;
    normalOf(qp, id, Wm_.col(k_ + kw).head(n), b);
    if (!std::isfinite(b)) continue;
    isActive_[id] = 1;  // provisionally, so that a duplicate in `warm` is skipped
    warmIds_.push_back(id);
    ++kw;
  }
  if (kw > 0) {
    auto Wn = Wm_.middleCols(k_, kw).topRows(n);
    L_->triangularView<Eigen::Lower>().solveInPlace(Wn);
    auto X = Rs_.block(0, k_, k_, kw);
    X.noalias() = Wm_.leftCols(k_).topRows(n).transpose() * Wn;
    Rs_.topLeftCorner(k_, k_).triangularView<Eigen::Upper>().transpose().solveInPlace(X);
    // S = Wn'Wn - X'X (its upper triangle, by rank updates), then S = U'U in place; a pivot
    // that reveals a dependent guess refuses the block
    auto S = Rs_.block(k_, k_, kw, kw);
    S.triangularView<Eigen::Upper>().setZero();
    S.selfadjointView<Eigen::Upper>().rankUpdate(Wn.transpose());
    if (k_ > 0) S.selfadjointView<Eigen::Upper>().rankUpdate(X.transpose(), -1.0);
    bool ok = Eigen::internal::llt_inplace<double, Eigen::Upper>::blocked(S) < 0;
    for (int j = 0; j < kw && ok; ++j) ok = S(j, j) * S(j, j) > 1e-9 * Wn.col(j).squaredNorm();
    if (ok) {
      S.triangularView<Eigen::StrictlyLower>().setZero();
      for (int id : warmIds_) W_.push_back(id);
      k_ += kw;
      warmed = true;
    } else {
      // (nearly) dependent guesses: enter them one by one, skipping the dependent ones
      for (int id : warmIds_) isActive_[id] = 0;
      for (int id : warmIds_) {
        normalOf(qp, id, a, b);
        const double rho2 = direction(a);
        if (!(rho2 > 1e-9 * dir_.head(n).squaredNorm())) continue;
        addToFactor(rho2);
        W_.push_back(id);
        isActive_[id] = 1;
        warmed = true;
      }
    }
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
    Ax_.noalias() = qp.A * x;
    // a constraint once accepted within rounding (isActive_ 2) is looked at again: the
    // steps since may have moved x off it by more than rounding
    const auto candidate = [&](int id, double s) {
      if (isActive_[id] == 1) return;
      if (isActive_[id] == 2 && -s <= acceptable(qp, id)) return;
      if (s < worst) { worst = s; p = id; }
    };
    for (int r = 0; r < mA; ++r) {
      const int lo = meq + 2 * r;
      candidate(lo, (Ax_[r] - qp.lA[r]) / rownorm_[lo]);
      candidate(lo + 1, (qp.uA[r] - Ax_[r]) / rownorm_[lo]);
    }
    for (int id = meq + 2 * mA; id < total; ++id) candidate(id, slack(qp, id, x));
    if (p < 0) break;  // optimal
    isActive_[p] = 0;
    normalOf(qp, p, a, b);
    double lam_p = 0.0;
    for (;;) {
      if (++out.iterations > opt_.max_iter) {
        exportActiveSet(out);
        return QpStatus::MaxIterations;
      }
      const double rho2 = direction(a);
      // dual step: largest t keeping the active inequalities' multipliers >= 0
      double t1 = kInf;
      int l = -1;
      for (int j = 0; j < k_; ++j) {
        if (fixed_[W_[j]] || r_[j] <= 0.0) continue;
        const double tj = lam_[j] / r_[j];
        if (tj < t1) { t1 = tj; l = j; }
      }
      // primal step: the t that makes constraint p active
      // (n active rows span everything: a new one depends on them whatever rounding says)
      const bool independent = k_ < n && rho2 > opt_.dependence_tol * dir_.head(n).squaredNorm();
      const double zn = z_.head(n).dot(a);
      const double t2 = independent && zn > 0.0 ? -slack(qp, p, x) / zn : kInf;
      if (t1 == kInf && t2 == kInf) {
        if (-slack(qp, p, x) <= acceptable(qp, p) * rownorm_[p]) {
          isActive_[p] = 2;  // dependent and violated by rounding only: accept as is
          break;
        }
        exportActiveSet(out);
        return QpStatus::Infeasible;
      }
      const double t = std::min(t1, t2);
      if (t2 != kInf) x += t * z_.head(n);
      lam_.head(k_) -= t * r_.head(k_);
      lam_p += t;
      if (t2 <= t1) {
        if (!addToFactor(rho2)) {  // numerically dependent: treat as infeasible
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
  // x is updated step by step: at an ill-conditioned vertex (as many active rows as unknowns)
  // it can drift off the active rows. Such an "optimum" is refused rather than returned.
  for (int id = 0; id < meq; ++id)
    if (std::abs(slack(qp, id, x)) > opt_.accept_tol) return QpStatus::Infeasible;
  Ax_.noalias() = qp.A * x;
  for (int r = 0; r < mA; ++r)
    if (Ax_[r] - qp.lA[r] < -opt_.accept_tol || qp.uA[r] - Ax_[r] < -opt_.accept_tol) return QpStatus::Infeasible;
  for (int id = meq + 2 * mA; id < total; ++id)
    if (slack(qp, id, x) < -opt_.accept_tol) return QpStatus::Infeasible;
  return QpStatus::Optimal;
}

// The Cholesky factor of Q, reused when the same Q comes again (the walker's Hessian
// cycles with the support phases). Compared bit for bit, so a hit is exact.
const QpSolver::Factor& QpSolver::factorOf(const Eigen::MatrixXd& Q) {
  ++clock_;
  for (Factor& f : cache_)
    if (f.Q.rows() == Q.rows() && f.Q.cols() == Q.cols() &&
        std::memcmp(f.Q.data(), Q.data(), sizeof(double) * Q.size()) == 0) {
      f.used = clock_;
      return f;
    }
  Factor* slot = &cache_[0];
  for (Factor& f : cache_)
    if (f.used < slot->used) slot = &f;
  slot->Q = Q;
  slot->used = clock_;
  slot->llt.compute(Q);
  const int n = static_cast<int>(Q.rows());
  const double maxdiag = n > 0 ? Q.diagonal().cwiseAbs().maxCoeff() : 1.0;
  slot->pd = slot->llt.info() == Eigen::Success;
  if (slot->pd && n > 0) {
    const double mindiag = slot->llt.matrixLLT().diagonal().cwiseAbs().minCoeff();
    slot->pd = mindiag * mindiag > 1e-13 * std::max(maxdiag, 1e-300);
  }
  return *slot;
}

void QpSolver::solve(const QpProblem& qp, const std::vector<int>& warm, QpResult& out) {
  const int n = qp.n();
  const double maxdiag = n > 0 ? qp.Q.diagonal().cwiseAbs().maxCoeff() : 1.0;
  At_ = qp.A.transpose();
  Ax_.resize(qp.mA());
  const Factor& fac = factorOf(qp.Q);
  const bool pd = fac.pd;
  L_ = &fac.llt.matrixLLT();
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
  L_ = &llt_.matrixLLT();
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
