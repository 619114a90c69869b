#pragma once
// A dense convex QP solver made for the walker's problems:
//
//   minimise   1/2 x'Qx + p'x
//   subject to Aeq x = beq,   lA <= A x <= uA,   lb <= x <= ub
//
// Dual active-set method of Goldfarb and Idnani (1983), the family the paper's reference [4]
// recommends for MPC: it needs no feasible starting point, it detects infeasibility as a
// status, and it is hot-started from a guessed active set (the previous solution's): the
// guess enters as one block (a dependent row found by its pivot is left out), then guessed
// rows with negative multipliers are dropped until none is negative, the start the dual
// method needs. The active set is factorised in range-space form, W = L^-1 A_W' and
// W'W = Rs'Rs (Q = LL'), updated as
// constraints enter and leave, never recomputed: an added constraint costs its
// L^-1 a (a triangular solve; none on the two-axis path) and two k x k triangular solves, a
// dropped one a few k x k rotations; the Cholesky factor of Q is cached,
// since the walker's Hessian cycles with the support phases. A Q that is only positive
// semidefinite is handled by proximal point iterations on Q + mu I. Infeasibility is a status, never an exception or a NaN.
//
// The iterate is kept as y = L'x, where a constraint a'x >= b reads w'y >= b with w = L^-1 a.
// A problem may declare the two-axis structure of the walker's translation QP (QpAxes): then
// every w is a signed pair of columns of G = Lb^-1 C', S = W'W comes from the cached Gram
// matrix G'G, and no n x n triangular solve is made per constraint -- the structure changes
// how the same problem is solved, never its solution.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace walker {

// The two-axis structure of a problem whose variables are an x half and a y half of nb each
// (the walker's u of eq. 18): Q = diag(Qb, Qb), and every row r of A is
// (coef(r,0) C_k, coef(r,1) C_k) with k = row_basis[r] a row of C; the bounds of variable v
// of either half are on the row bound_basis[v] of C, which must be e_v' (-1: v has no finite
// bound in either half). A, Q and the bounds stay filled as usual: the structure only lets the
// solver use it.
struct QpAxes {
  bool used = false;
  Eigen::MatrixXd C;                 // nc x nb
  std::vector<int> row_basis;        // mA entries
  Eigen::MatrixXd coef;              // mA x 2
  std::vector<int> bound_basis;      // nb entries
  // row r of A from the structure: A's first 2 nb columns written here too, so that they agree
  void setRow(Eigen::MatrixXd& A, int r, int k, double cx, double cy);
};

struct QpProblem {
  Eigen::MatrixXd Q;    // n x n, symmetric positive (semi)definite
  Eigen::VectorXd p;    // n
  Eigen::MatrixXd Aeq;  // meq x n (0 rows: none)
  Eigen::VectorXd beq;
  Eigen::MatrixXd A;    // mA x n general inequalities (0 rows: none)
  Eigen::VectorXd lA, uA;  // +-infinity for a one-sided row
  Eigen::VectorXd lb, ub;  // empty: no bounds; else n entries, +-infinity allowed
  QpAxes axes;             // optional structure, see QpAxes

  int n() const { return static_cast<int>(p.size()); }
  int meq() const { return static_cast<int>(Aeq.rows()); }
  int mA() const { return static_cast<int>(A.rows()); }
  bool hasBounds() const { return lb.size() != 0; }
  // Resize everything for n variables, meq equalities and mA inequalities, filled with
  // zeros and infinite bounds, without structure. Allocates only when a size grows.
  void resize(int n, int meq, int mA, bool bounds);
  // Whether the declared structure can be used: no equalities, n even, sizes consistent, the
  // Hessian's off-diagonal blocks zero is the caller's promise (checked by the tests).
  bool structured() const;
};

enum class QpStatus { Optimal, Infeasible, MaxIterations, Unbounded };
const char* toString(QpStatus s);

// Constraints are numbered: equalities [0, meq), then each row r of A as 2r (lower) and
// 2r+1 (upper) after meq, then each bound k as 2k (lower) and 2k+1 (upper) after those.
struct QpConstraintId {
  static int equality(int r) { return r; }
  static int lower(int meq, int r) { return meq + 2 * r; }
  static int upper(int meq, int r) { return meq + 2 * r + 1; }
  static int boundLower(int meq, int mA, int k) { return meq + 2 * mA + 2 * k; }
  static int boundUpper(int meq, int mA, int k) { return meq + 2 * mA + 2 * k + 1; }
};

struct QpResult {
  QpStatus status = QpStatus::Infeasible;
  Eigen::VectorXd x;
  int iterations = 0;             // constraints added or dropped
  std::vector<int> active;        // active constraint ids (QpConstraintId numbering)
  std::vector<double> multipliers;  // >= 0 for inequalities, one per active id
};

class QpSolver {
 public:
  struct Stats {  // of the last solve, for benchmarks and tests
    bool structured = false;  // the two-axis path was taken
    bool factor_hit = false;  // the Hessian's factor came from the cache
  };
  struct Options {
    int max_iter = 200;              // add/drop steps before MaxIterations
    double feas_tol = 1e-10;         // accepted violation, scaled by the row's norm
    double accept_tol = 1e-6;        // the most any row or bound of the returned x may be violated
                                     // (in the row's own units): past it the solve failed
    double dependence_tol = 1e-12;   // a new row this close to the active span is dependent
    double psd_mu = 1e-2;            // proximal weight (relative to max diag Q) when Q is singular
    int psd_max_outer = 200;         // proximal iterations
  };
  QpSolver() = default;
  explicit QpSolver(const Options& o) : opt_(o) {}

  // Solves qp; `warm` is a guessed active set (e.g. the previous result's `active`).
  // The result is written into `out` (reused storage, no allocation once sizes settle).
  void solve(const QpProblem& qp, const std::vector<int>& warm, QpResult& out);
  // Makes and caches the factor a solve of qp would need (the two-axis path's), so that the
  // first solve of a problem with this Hessian and structure finds it; solves nothing.
  void prepare(const QpProblem& qp);

  const Options& options() const { return opt_; }
  const Stats& stats() const { return stats_; }
  void setOptions(const Options& o) { opt_ = o; }

 private:
  class Dense;       // any problem: w = L^-1 a by a triangular solve
  class TwoAxis;     // QpAxes: w a signed pair of columns of G
  template <class Space>
  QpStatus dualActiveSet(Space& sp, const QpProblem& qp, const Eigen::VectorXd& lin,
                         const std::vector<int>& warm, QpResult& out);
  // dualActiveSet's phases
  template <class Space>
  void startSolve(Space& sp, const QpProblem& qp, const Eigen::VectorXd& lin, QpResult& out);
  template <class Space>
  bool enterEqualities(Space& sp, const QpProblem& qp, QpResult& out);  // false: infeasible
  template <class Space>
  void hotStart(Space& sp, const QpProblem& qp, const std::vector<int>& warm);
  template <class Space>
  bool enterGuess(Space& sp, const QpProblem& qp, const std::vector<int>& warm);  // false: none entered
  void solveGuess(const QpProblem& qp);  // the guess's multipliers, negative ones dropped
  template <class Space>
  QpStatus dualSteps(Space& sp, const QpProblem& qp, QpResult& out);
  QpStatus checkFinal(const QpProblem& qp) const;  // the returned y on its rows
  template <class Space>
  QpStatus hotThenCold(Space& sp, const QpProblem& qp, const std::vector<int>& warm, QpResult& out);
  void normalOf(const QpProblem& qp, int id, Eigen::Ref<Eigen::VectorXd> a, double& b) const;
  double rhsOf(const QpProblem& qp, int id) const;
  double acceptable(const QpProblem& qp, int id) const;
  template <class Space>
  double direction(const Space& sp, int id, const Eigen::Ref<const Eigen::VectorXd>& w);
  bool addToFactor(double rho2);
  void dropFromFactor(int pos);
  static constexpr int kFreeingCandidates = 4;
  int freeingDrop(int worst);

  void exportActiveSet(QpResult& out) const;

  struct Factor {
    Eigen::MatrixXd Q;
    Eigen::LLT<Eigen::MatrixXd> llt;
    bool pd = false;
    uint64_t used = 0;
  };
  const Factor& factorOf(const Eigen::MatrixXd& Q);
  // the two-axis path's Lb, G = Lb^-1 C', G'G and |C_k|, cached per (Qb, C)
  struct AxesFactor {
    Eigen::MatrixXd Qb, C;
    Eigen::LLT<Eigen::MatrixXd> llt;
    Eigen::MatrixXd G, M;
    Eigen::VectorXd cnorm;
    bool pd = false;
    uint64_t used = 0;
  };
  const AxesFactor* axesFactorOf(const QpProblem& qp);

  Options opt_;
  Stats stats_;
  std::array<Factor, 12> cache_;
  std::array<AxesFactor, 16> axes_cache_;
  uint64_t clock_ = 0;
  const Eigen::MatrixXd* L_ = nullptr;  // lower Cholesky factor of the Q being solved (Dense)
  Eigen::MatrixXd At_;                  // A' (its rows as contiguous columns)
  Eigen::VectorXd Ax_, hx_, hy_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd Qreg_;
  Eigen::MatrixXd Wm_;   // n x n, first k columns: w = L^-1 a_j of the active constraints
  Eigen::MatrixXd Rs_;   // n x n, upper triangle of the first k columns: chol(W'W)
  Eigen::VectorXd y_, y0_, dir_, v_, zt_, r_, a_, lam_, bW_;
  Eigen::VectorXd rownorm_, slack_;
  std::vector<int> W_;   // active ids, in factor order
  std::vector<char> isActive_;  // 1: active (or its twin is), 2: accepted within rounding
  std::vector<char> fixed_;     // equality-like: never dropped, multiplier of either sign
  std::vector<int> eqlike_, warmIds_, cand_;

  int k_ = 0;            // size of the active set
  int n_ = 0;
  int meq_ = 0;
};

}  // namespace walker
