#include "walker/mpc/qp_solver.h"

#include <algorithm>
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
  axes.used = false;
}

bool QpProblem::structured() const {
  const int nn = n(), nb = nn / 2;
  if (!axes.used || meq() != 0 || nn % 2 != 0 || axes.C.cols() != nb || Q.rows() != nn) return false;
  if (static_cast<int>(axes.row_basis.size()) != mA() || axes.coef.rows() != mA() ||
      static_cast<int>(axes.bound_basis.size()) != nb)
    return false;
  if (hasBounds())
    for (int v = 0; v < nn; ++v)
      if (axes.bound_basis[v % nb] < 0 && (std::isfinite(lb[v]) || std::isfinite(ub[v]))) return false;
  return true;
}

void QpAxes::setRow(Eigen::MatrixXd& A, int r, int k, double cx, double cy) {
  const int nb = static_cast<int>(C.cols());
  A.row(r).head(nb) = cx * C.row(k);
  A.row(r).segment(nb, nb) = cy * C.row(k);
  row_basis[r] = k;
  coef(r, 0) = cx;
  coef(r, 1) = cy;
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

// How far (scaled by the row's norm) a dependent constraint may be violated and still be
// taken as satisfied: rounding only.
double QpSolver::acceptable(const QpProblem& qp, int id) const {
  return 1e3 * opt_.feas_tol * (1.0 + std::abs(rhsOf(qp, id)));
}

// Any problem: w = L^-1 a by a triangular solve, the slacks from x = L^-T y.
class QpSolver::Dense {
 public:
  Dense(QpSolver& s, const QpProblem& qp) : s_(s), qp_(qp), L_(*s.L_) {}
  void rowNorms(Eigen::VectorXd& norm) const {
    const int meq = qp_.meq(), mA = qp_.mA();
    for (int id = 0; id < meq; ++id) norm[id] = qp_.Aeq.row(id).norm();
    for (int r = 0; r < mA; ++r) norm[meq + 2 * r] = norm[meq + 2 * r + 1] = s_.At_.col(r).norm();
    for (int id = meq + 2 * mA; id < norm.size(); ++id) norm[id] = 1.0;
  }
  void initial(const Eigen::VectorXd& lin, Eigen::VectorXd& y0) const {
    y0 = -lin;
    L_.triangularView<Eigen::Lower>().solveInPlace(y0);
  }
  void normal(int id, Eigen::Ref<Eigen::VectorXd> w) const {
    double b;
    s_.normalOf(qp_, id, w, b);
    L_.triangularView<Eigen::Lower>().solveInPlace(w);
  }
  // Wn = L^-1 A' of the ids by one triangular solve; X0 = W_active' Wn; S's upper = Wn'Wn
  template <class Wb, class Xb, class Sb>
  void block(const std::vector<int>& ids, Wb Wn, Xb X0, Sb S) const {
    double b;
    for (int j = 0; j < static_cast<int>(ids.size()); ++j) s_.normalOf(qp_, ids[j], Wn.col(j), b);
    L_.triangularView<Eigen::Lower>().solveInPlace(Wn);
    X0.noalias() = s_.Wm_.leftCols(s_.k_).transpose() * Wn;
    S.template triangularView<Eigen::Upper>().setZero();
    S.template selfadjointView<Eigen::Upper>().rankUpdate(Wn.transpose());
  }
  void toX(const Eigen::VectorXd& y, Eigen::VectorXd& x) const {
    x = y;
    L_.triangularView<Eigen::Lower>().transpose().solveInPlace(x);
  }
  // v = W'w for the active set, w being dir_ (set by direction)
  void cross(int, Eigen::VectorXd& v) const {
    v.head(s_.k_).noalias() = s_.Wm_.leftCols(s_.k_).transpose() * s_.dir_.head(s_.n_);
  }
  // a'x - b of every constraint (+infinity for an infinite b); x is left in `x`
  void slacks(const Eigen::VectorXd& y, Eigen::VectorXd& x, Eigen::VectorXd& slack) {
    const int meq = qp_.meq(), mA = qp_.mA(), n = qp_.n();
    toX(y, x);
    for (int id = 0; id < meq; ++id) slack[id] = qp_.Aeq.row(id).dot(x) - qp_.beq[id];
    s_.Ax_.noalias() = qp_.A * x;
    for (int r = 0; r < mA; ++r) {
      slack[meq + 2 * r] = s_.Ax_[r] - qp_.lA[r];
      slack[meq + 2 * r + 1] = qp_.uA[r] - s_.Ax_[r];
    }
    if (qp_.hasBounds())
      for (int k = 0; k < n; ++k) {
        slack[meq + 2 * mA + 2 * k] = x[k] - qp_.lb[k];
        slack[meq + 2 * mA + 2 * k + 1] = qp_.ub[k] - x[k];
      }
  }

 private:
  QpSolver& s_;
  const QpProblem& qp_;
  const Eigen::MatrixXd& L_;
};

// The two-axis structure (QpAxes): the constraint id is (c0 C_k, c1 C_k), so w = (c0 g_k, c1 g_k)
// with g_k a column of G = Lb^-1 C', and w_a'w_b = (c_a . c_b) M(k_a, k_b) with M = G'G.
class QpSolver::TwoAxis {
 public:
  TwoAxis(QpSolver& s, const QpProblem& qp, const AxesFactor& f)
      : s_(s), qp_(qp), f_(f), nb_(qp.n() / 2), mA_(qp.mA()) {}
  void basis(int id, int& k, double& c0, double& c1) const {
    if (id < 2 * mA_) {
      const int r = id / 2;
      const double sg = id % 2 == 0 ? 1.0 : -1.0;
      k = qp_.axes.row_basis[r];
      c0 = sg * qp_.axes.coef(r, 0);
      c1 = sg * qp_.axes.coef(r, 1);
    } else {
      const int v = (id - 2 * mA_) / 2;
      const double sg = (id - 2 * mA_) % 2 == 0 ? 1.0 : -1.0;
      k = qp_.axes.bound_basis[v % nb_];
      c0 = v < nb_ ? sg : 0.0;
      c1 = v < nb_ ? 0.0 : sg;
    }
  }
  void rowNorms(Eigen::VectorXd& norm) const {
    for (int r = 0; r < mA_; ++r)
      norm[2 * r] = norm[2 * r + 1] =
          std::sqrt(qp_.axes.coef(r, 0) * qp_.axes.coef(r, 0) + qp_.axes.coef(r, 1) * qp_.axes.coef(r, 1)) * f_.cnorm[qp_.axes.row_basis[r]];
    for (int id = 2 * mA_; id < norm.size(); ++id) norm[id] = 1.0;
  }
  void initial(const Eigen::VectorXd& lin, Eigen::VectorXd& y0) const {
    y0 = -lin;
    f_.llt.matrixL().solveInPlace(y0.head(nb_));
    f_.llt.matrixL().solveInPlace(y0.tail(nb_));
  }
  template <class V>
  void normal(int id, V&& w) const {
    int k;
    double c0, c1;
    basis(id, k, c0, c1);
    w.head(nb_) = c0 * f_.G.col(k);
    w.tail(nb_) = c1 * f_.G.col(k);
  }
  double gram(int a, int b) const {
    int ka, kb;
    double a0, a1, b0, b1;
    basis(a, ka, a0, a1);
    basis(b, kb, b0, b1);
    return (a0 * b0 + a1 * b1) * f_.M(ka, kb);
  }
  void cross(int id, Eigen::VectorXd& v) const {
    int kp;
    double p0, p1;
    basis(id, kp, p0, p1);
    for (int j = 0; j < s_.k_; ++j) {
      int kj;
      double c0, c1;
      basis(s_.W_[j], kj, c0, c1);
      v[j] = (c0 * p0 + c1 * p1) * f_.M(kj, kp);
    }
  }
  template <class Wb, class Xb, class Sb>
  void block(const std::vector<int>& ids, Wb Wn, Xb X0, Sb S) const {
    const int kw = static_cast<int>(ids.size());
    for (int j = 0; j < kw; ++j) normal(ids[j], Wn.col(j));
    for (int j = 0; j < kw; ++j) {
      for (int i = 0; i < s_.k_; ++i) X0(i, j) = gram(s_.W_[i], ids[j]);
      for (int i = 0; i <= j; ++i) S(i, j) = gram(ids[i], ids[j]);
    }
  }
  void toX(const Eigen::VectorXd& y, Eigen::VectorXd& x) const {
    x = y;
    f_.llt.matrixU().solveInPlace(x.head(nb_));
    f_.llt.matrixU().solveInPlace(x.tail(nb_));
  }
  void slacks(const Eigen::VectorXd& y, Eigen::VectorXd& x, Eigen::VectorXd& slack) {
    (void)x;
    s_.hx_.noalias() = f_.G.transpose() * y.head(nb_);
    s_.hy_.noalias() = f_.G.transpose() * y.tail(nb_);
    for (int r = 0; r < mA_; ++r) {
      const int k = qp_.axes.row_basis[r];
      const double ax = qp_.axes.coef(r, 0) * s_.hx_[k] + qp_.axes.coef(r, 1) * s_.hy_[k];
      slack[2 * r] = ax - qp_.lA[r];
      slack[2 * r + 1] = qp_.uA[r] - ax;
    }
    if (qp_.hasBounds())
      for (int v = 0; v < 2 * nb_; ++v) {
        const int k = qp_.axes.bound_basis[v % nb_];
        const double xv = k < 0 ? 0.0 : (v < nb_ ? s_.hx_[k] : s_.hy_[k]);
        slack[2 * mA_ + 2 * v] = k < 0 ? kInf : xv - qp_.lb[v];
        slack[2 * mA_ + 2 * v + 1] = k < 0 ? kInf : qp_.ub[v] - xv;
      }
  }

 private:
  QpSolver& s_;
  const QpProblem& qp_;
  const AxesFactor& f_;
  const int nb_, mA_;
};

// Range-space factorisation of the active set: W = L^-1 A_W' (n x k, one column per active
// constraint) and S = A_W Q^-1 A_W' = W'W = Rs'Rs (Rs upper triangular, k x k).

// dir_ = w = L^-1 a, then u = W' dir_, v_ = Rs^-T u, r_ = Rs^-1 v_ (the dual direction),
// zt_ = dir_ - W r_ (the primal direction, in y = L'x); returns rho^2 = |dir_|^2 - |v_|^2 = a'z.
template <class Space>
double QpSolver::direction(const Space& sp, int id, const Eigen::Ref<const Eigen::VectorXd>& w) {
  const int n = n_, k = k_;
  dir_.head(n) = w;
  sp.cross(id, v_);  // u = W'w
  Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>().transpose().solveInPlace(v_.head(k));
  r_.head(k) = v_.head(k);
  Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(r_.head(k));
  zt_.head(n) = dir_.head(n);
  zt_.head(n).noalias() -= Wm_.leftCols(k) * r_.head(k);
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
  // shift the later columns left (whole columns: Wm_ and Rs_ are n x n, so contiguous); what
  // lands below Rs's subdiagonal is never read
  const size_t cols = static_cast<size_t>(k_ - 1 - pos), ld = static_cast<size_t>(Wm_.rows());
  std::memmove(Wm_.data() + pos * ld, Wm_.data() + (pos + 1) * ld, sizeof(double) * cols * ld);
  std::memmove(Rs_.data() + pos * ld, Rs_.data() + (pos + 1) * ld, sizeof(double) * cols * ld);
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

// The guessed row whose drop leaves the least negative multiplier mass: `worst` (the most
// negative) unless one of the rows with the largest multipliers -- the likely wrong ones --
// frees strictly more. Dropping row j from the equality-constrained subproblem moves the
// others' multipliers to lambda_i - lambda_j s_i / s_j, s = S^-1 e_j = Rs^-1 Rs^-T e_j.
int QpSolver::freeingDrop(int worst) {
  const int k = k_;
  const auto Rs = Rs_.topLeftCorner(k, k).triangularView<Eigen::Upper>();
  const auto negativeMassWithout = [&](int j) {
    auto s = v_.head(k);
    s.setZero();
    s[j] = 1.0;
    Rs.transpose().solveInPlace(s);
    Rs.solveInPlace(s);
    const double f = lam_[j] / s[j];
    double mass = 0.0;
    for (int i = 0; i < k; ++i)
      if (i != j && !fixed_[W_[i]]) mass += std::min(0.0, lam_[i] - f * s[i]);
    return mass;
  };
  double best = negativeMassWithout(worst);
  // the candidates: the kFreeingCandidates largest positive multipliers, largest first
  std::array<int, kFreeingCandidates> cand;
  for (int c = 0; c < kFreeingCandidates; ++c) {
    cand[c] = -1;
    for (int j = 0; j < k; ++j) {
      if (fixed_[W_[j]] || !(lam_[j] > 0.0) || std::find(cand.begin(), cand.begin() + c, j) != cand.begin() + c) continue;
      if (cand[c] < 0 || lam_[j] > lam_[cand[c]]) cand[c] = j;
    }
    if (cand[c] < 0) break;
    const double mass = negativeMassWithout(cand[c]);
    if (mass > best * (1.0 - 1e-9)) {  // strictly less negative mass than the best so far
      best = mass;
      worst = cand[c];
    }
  }
  return worst;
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

template <class Space>
QpStatus QpSolver::dualActiveSet(Space& sp, const QpProblem& qp, const Eigen::VectorXd& lin,
                                 const std::vector<int>& warm, QpResult& out) {
  // the phases: the workspace and the unconstrained minimum; the equalities (and two-sided rows
  // whose sides coincide), active for good; the hot start from the guessed active set; the dual
  // method adding the most violated constraint until none is
  startSolve(sp, qp, lin, out);
  QpStatus st = QpStatus::Infeasible;
  if (enterEqualities(sp, qp, out)) {
    hotStart(sp, qp, warm);
    st = dualSteps(sp, qp, out);
    if (st == QpStatus::Optimal) st = checkFinal(qp);
  }
  sp.toX(y_, out.x);
  exportActiveSet(out);
  return st;
}

template <class Space>
void QpSolver::startSolve(Space& sp, const QpProblem& qp, const Eigen::VectorXd& lin, QpResult& out) {
  const int n = qp.n(), meq = qp.meq(), mA = qp.mA();
  const int total = meq + 2 * mA + (qp.hasBounds() ? 2 * n : 0);
  n_ = n;
  meq_ = meq;
  k_ = 0;
  W_.clear();
  // sized for the worst case once, so that a larger active set later allocates nothing
  W_.reserve(n);
  warmIds_.reserve(n);
  cand_.reserve(total);
  eqlike_.reserve(meq + mA + n);
  out.active.reserve(n);
  out.multipliers.reserve(n);
  isActive_.assign(total, 0);
  Wm_.resize(n, n);
  Rs_.resize(n, n);
  dir_.resize(n); v_.resize(n); zt_.resize(n); r_.resize(n); a_.resize(n);
  lam_.resize(n); bW_.resize(n); y_.resize(n); y0_.resize(n);
  rownorm_.resize(total);
  slack_.resize(total);
  sp.rowNorms(rownorm_);
  for (int id = 0; id < total; ++id)
    if (rownorm_[id] == 0.0) rownorm_[id] = 1.0;
  // the inequalities that can be violated at all: those with a finite bound
  cand_.clear();
  for (int id = meq; id < total; ++id)
    if (std::isfinite(rhsOf(qp, id))) cand_.push_back(id);
  out.x.resize(n);
  sp.initial(lin, y0_);  // the unconstrained minimum, y0 = -L^-1 lin
  y_ = y0_;
  out.iterations = 0;

}

template <class Space>
bool QpSolver::enterEqualities(Space& sp, const QpProblem& qp, QpResult& out) {
  const int n = qp.n(), meq = qp.meq(), mA = qp.mA();
  const int total = meq + 2 * mA + (qp.hasBounds() ? 2 * n : 0);
  auto w = a_.head(n);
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
    b = rhsOf(qp, id);
    sp.normal(id, w);
    if (w.squaredNorm() == 0.0) {  // an empty row: consistent or infeasible, nothing to factor
      if (std::abs(b) > opt_.feas_tol) return false;
      isActive_[id] = 2;
      continue;
    }
    const double s = w.dot(y_) - b;
    const double rho2 = direction(sp, id, w);
    if (!(rho2 > opt_.dependence_tol * dir_.head(n).squaredNorm())) {
      if (std::abs(s) > opt_.feas_tol * rownorm_[id] * (1.0 + std::abs(b))) return false;
      isActive_[id] = 2;
      continue;  // redundant equality
    }
    const double t = -s / zt_.head(n).dot(dir_.head(n));
    y_ += t * zt_.head(n);
    lam_.head(k_) -= t * r_.head(k_);
    addToFactor(rho2);
    isActive_[id] = 1;
    lam_[k_ - 1] = t;
    W_.push_back(id);
    ++out.iterations;
  }

  return true;
}

template <class Space>
bool QpSolver::enterGuess(Space& sp, const QpProblem& qp, const std::vector<int>& warm) {
  const int n = qp.n(), meq = qp.meq(), mA = qp.mA();
  const int total = meq + 2 * mA + (qp.hasBounds() ? 2 * n : 0);
  auto w = a_.head(n);
  // hot start: enter the guessed inequalities all at once (their block of W, and of Rs by one
  // Cholesky), then drop those with negative multipliers
  bool warmed = false;
  int kw = 0;
  warmIds_.clear();
  for (int id : warm) {
    if (id < meq || id >= total || isActive_[id]) continue;
    if (id < meq + 2 * mA && isActive_[meq + ((id - meq) ^ 1)]) continue;  // never both sides of one row
    if (id >= meq + 2 * mA && isActive_[meq + 2 * mA + (((id - meq - 2 * mA) ^ 1))]) continue;
    if (k_ + kw >= n) break;
    if (!std::isfinite(rhsOf(qp, id))) continue;
    isActive_[id] = 1;  // provisionally, so that a duplicate in `warm` is skipped
    warmIds_.push_back(id);
    ++kw;
  }
  // A guess can be dependent (the walker's can hold more rows on one axis than that axis has
  // variables): the block is then made again without the row whose pivot revealed it -- the
  // first one, dependent on those before it -- a few times before the rows are entered one by one.
  for (int attempt = 0; kw > 0 && !warmed; ++attempt) {
    auto Wn = Wm_.middleCols(k_, kw).topRows(n);
    auto X = Rs_.block(0, k_, k_, kw);
    auto S = Rs_.block(k_, k_, kw, kw);
    sp.block(warmIds_, Wn, X, S);
    // S = Wn'Wn - X'X with X = Rs^-T W'Wn (its upper triangle), then S = U'U in place
    if (k_ > 0) {
      Rs_.topLeftCorner(k_, k_).triangularView<Eigen::Upper>().transpose().solveInPlace(X);
      S.selfadjointView<Eigen::Upper>().rankUpdate(X.transpose(), -1.0);
    }
    int bad = static_cast<int>(Eigen::internal::llt_inplace<double, Eigen::Upper>::blocked(S));  // -1: none
    const int good = bad < 0 ? kw : bad;
    for (int j = 0; j < good; ++j)
      if (!(S(j, j) * S(j, j) > 1e-9 * Wn.col(j).squaredNorm())) {
        bad = j;
        break;
      }
    if (bad < 0) {
      S.triangularView<Eigen::StrictlyLower>().setZero();
      for (int id : warmIds_) W_.push_back(id);
      k_ += kw;
      warmed = true;
    } else if (attempt < 3) {
      isActive_[warmIds_[bad]] = 0;
      warmIds_.erase(warmIds_.begin() + bad);
      --kw;
    } else {
      // (nearly) dependent guesses: enter them one by one, skipping the dependent ones
      for (int id : warmIds_) isActive_[id] = 0;
      for (int id : warmIds_) {
        sp.normal(id, w);
        const double rho2 = direction(sp, id, w);
        if (!(rho2 > 1e-9 * dir_.head(n).squaredNorm())) continue;
        addToFactor(rho2);
        W_.push_back(id);
        isActive_[id] = 1;
        warmed = true;
      }
      break;
    }
  }
  return warmed;
}

void QpSolver::solveGuess(const QpProblem& qp) {
  const int n = qp.n();
  // the subproblem on the guess: lambda = S^-1 (bW - W'y0). A guessed row with a negative
  // multiplier is dropped and lambda recomputed until none is negative: an active set with
  // non-negative multipliers is a start for the dual method. bW - W'y0 only loses the
  // dropped row's entry, so only the two triangular solves are repeated.
  const int k0 = k_;
  for (int j = 0; j < k0; ++j) bW_[j] = rhsOf(qp, W_[j]);
  bW_.head(k0).noalias() -= Wm_.leftCols(k0).transpose() * y0_.head(n);
  for (;;) {
    lam_.head(k_) = bW_.head(k_);
    Rs_.topLeftCorner(k_, k_).triangularView<Eigen::Upper>().transpose().solveInPlace(lam_.head(k_));
    Rs_.topLeftCorner(k_, k_).triangularView<Eigen::Upper>().solveInPlace(lam_.head(k_));
    int worst = -1, negatives = 0;
    double most = 0.0;
    for (int j = 0; j < k_; ++j)
      if (!fixed_[W_[j]] && lam_[j] < 0.0) {
        ++negatives;
        if (lam_[j] < most) { most = lam_[j]; worst = j; }
      }
    if (worst < 0) break;
    // A few negative multipliers are a few wrong rows: the most negative goes. Many (a third
    // of the guess or more) are mostly right rows held off by one wrong row with a large
    // positive multiplier -- at the start of a walk, the first sample's CoP edge carried over
    // from the last plan; dropping the negative ones would drop right rows in a cascade, the
    // dual method adding them back one by one. There the row whose drop frees the most goes.
    if (3 * negatives >= k_) worst = freeingDrop(worst);
    dropFromFactor(worst);
    for (int i = worst; i < k_; ++i) bW_[i] = bW_[i + 1];
  }
  y_ = y0_;
  y_.noalias() += Wm_.leftCols(k_) * lam_.head(k_);
}

template <class Space>
void QpSolver::hotStart(Space& sp, const QpProblem& qp, const std::vector<int>& warm) {
  if (enterGuess(sp, qp, warm)) solveGuess(qp);
}

template <class Space>
QpStatus QpSolver::dualSteps(Space& sp, const QpProblem& qp, QpResult& out) {
  const int n = qp.n();
  Eigen::VectorXd& x = out.x;
  auto w = a_.head(n);
  double b = 0.0;
  // the dual method: add the most violated constraint, dropping blocking ones on the way
  for (;;) {
    int p = -1;
    double worst = -opt_.feas_tol;
    sp.slacks(y_, x, slack_);
    // a constraint once accepted within rounding (isActive_ 2) is looked at again: the
    // steps since may have moved x off it by more than rounding
    for (int id : cand_) {
      if (isActive_[id] == 1) continue;
      const double s = slack_[id] / rownorm_[id];
      if (isActive_[id] == 2 && -s <= acceptable(qp, id)) continue;
      if (s < worst) { worst = s; p = id; }
    }
    if (p < 0) return QpStatus::Optimal;
    isActive_[p] = 0;
    sp.normal(p, w);
    b = rhsOf(qp, p);
    double lam_p = 0.0;
    for (;;) {
      if (++out.iterations > opt_.max_iter) return QpStatus::MaxIterations;
      const double rho2 = direction(sp, p, w);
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
      const double zn = zt_.head(n).dot(dir_.head(n));
      const double sp_now = dir_.head(n).dot(y_) - b;
      const double t2 = independent && zn > 0.0 ? -sp_now / zn : kInf;
      if (t1 == kInf && t2 == kInf) {
        if (-sp_now <= acceptable(qp, p) * rownorm_[p]) {
          isActive_[p] = 2;  // dependent and violated by rounding only: accept as is
          break;
        }
        return QpStatus::Infeasible;
      }
      const double t = std::min(t1, t2);
      if (t2 != kInf) y_ += t * zt_.head(n);
      lam_.head(k_) -= t * r_.head(k_);
      lam_p += t;
      if (t2 <= t1) {
        if (!addToFactor(rho2)) return QpStatus::Infeasible;  // numerically dependent
        lam_[k_ - 1] = lam_p;
        W_.push_back(p);
        isActive_[p] = 1;
        break;
      }
      lam_[l] = 0.0;
      dropFromFactor(l);
    }
  }
}

QpStatus QpSolver::checkFinal(const QpProblem& qp) const {
  const int meq = qp.meq();
  // y is updated step by step: at an ill-conditioned vertex (as many active rows as unknowns)
  // it can drift off the active rows. Such an "optimum" is refused rather than returned; the
  // last look for a violated row has every slack at the final y.
  for (int id = 0; id < meq; ++id)
    if (std::abs(slack_[id]) > opt_.accept_tol) return QpStatus::Infeasible;
  for (int id : cand_)
    if (slack_[id] < -opt_.accept_tol) return QpStatus::Infeasible;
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
      stats_.factor_hit = true;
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

// The two-axis path's factor of Qb (Q's top-left block) with G and M for this C; cached like
// factorOf, keyed by Qb and C bit for bit.
const QpSolver::AxesFactor* QpSolver::axesFactorOf(const QpProblem& qp) {
  ++clock_;
  const int nb = qp.n() / 2;
  const Eigen::MatrixXd& C = qp.axes.C;
  const auto same = [&](const AxesFactor& f) {
    if (f.Qb.rows() != nb || f.C.rows() != C.rows() || f.C.cols() != C.cols()) return false;
    for (int j = 0; j < nb; ++j)
      if (std::memcmp(f.Qb.col(j).data(), qp.Q.col(j).data(), sizeof(double) * nb) != 0) return false;
    return std::memcmp(f.C.data(), C.data(), sizeof(double) * C.size()) == 0;
  };
  for (AxesFactor& f : axes_cache_)
    if (same(f)) {
      f.used = clock_;
      stats_.factor_hit = true;
      return &f;
    }
  AxesFactor* slot = &axes_cache_[0];
  for (AxesFactor& f : axes_cache_)
    if (f.used < slot->used) slot = &f;
  slot->Qb = qp.Q.topLeftCorner(nb, nb);
  slot->C = C;
  slot->used = clock_;
  slot->llt.compute(slot->Qb);
  slot->pd = slot->llt.info() == Eigen::Success && nb > 0;
  if (slot->pd) {
    const double maxdiag = slot->Qb.diagonal().cwiseAbs().maxCoeff();
    const double mindiag = slot->llt.matrixLLT().diagonal().cwiseAbs().minCoeff();
    slot->pd = mindiag * mindiag > 1e-13 * std::max(maxdiag, 1e-300);
  }
  if (!slot->pd) return slot;
  slot->G = C.transpose();
  slot->llt.matrixL().solveInPlace(slot->G);
  slot->M.noalias() = slot->G.transpose() * slot->G;
  slot->cnorm = C.rowwise().norm();
  return slot;
}

// The dual method from the guess, and afresh if that failed: a poor guess can lead it through
// badly scaled iterates.
template <class Space>
QpStatus QpSolver::hotThenCold(Space& sp, const QpProblem& qp, const std::vector<int>& warm, QpResult& out) {
  QpStatus st = dualActiveSet(sp, qp, qp.p, warm, out);
  if (st != QpStatus::Optimal && !warm.empty()) {
    const int it = out.iterations;
    st = dualActiveSet(sp, qp, qp.p, {}, out);
    out.iterations += it;
  }
  return st;
}

void QpSolver::prepare(const QpProblem& qp) {
  const Stats last = stats_;  // the last solve's, unchanged
  if (qp.structured()) axesFactorOf(qp);
  stats_ = last;
}

void QpSolver::solve(const QpProblem& qp, const std::vector<int>& warm, QpResult& out) {
  stats_ = Stats{};
  if (qp.structured()) {
    const AxesFactor* f = axesFactorOf(qp);
    if (f->pd) {
      stats_.structured = true;
      TwoAxis sp(*this, qp, *f);
      out.status = hotThenCold(sp, qp, warm, out);
      return;
    }
  }
  const int n = qp.n();
  const double maxdiag = n > 0 ? qp.Q.diagonal().cwiseAbs().maxCoeff() : 1.0;
  At_ = qp.A.transpose();
  Ax_.resize(qp.mA());
  const Factor& fac = factorOf(qp.Q);
  const bool pd = fac.pd;
  L_ = &fac.llt.matrixLLT();
  Dense dense(*this, qp);
  if (pd) {
    out.status = hotThenCold(dense, qp, warm, out);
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
  Dense prox(*this, qp);
  Eigen::VectorXd xk = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd lin(n);
  std::vector<int> act = warm;
  int iters = 0;
  double first_norm = 0.0;
  for (int outer = 0; outer < opt_.psd_max_outer; ++outer) {
    lin = qp.p - mu * xk;
    out.status = dualActiveSet(prox, qp, lin, act, out);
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
