// The QP solver against the KKT conditions on random, degenerate and infeasible problems.
#include "walker/mpc/qp_solver.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/kkt.h"

namespace walker {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpProblem randomProblem(std::mt19937& rng, int n, int meq, int mA, bool bounds, double psd_rank = -1) {
  std::normal_distribution<double> N01;
  QpProblem qp;
  qp.resize(n, meq, mA, bounds);
  const int rank = psd_rank < 0 ? n + 2 : static_cast<int>(psd_rank);
  Eigen::MatrixXd M(rank, n);
  for (int i = 0; i < rank; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = N01(rng);
  qp.Q = M.transpose() * M;
  if (psd_rank < 0) qp.Q.diagonal().array() += 0.1;
  for (int j = 0; j < n; ++j) qp.p[j] = 3.0 * N01(rng);
  // a known feasible point keeps every random problem feasible
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) x0[j] = 0.5 * N01(rng);
  for (int i = 0; i < meq; ++i) {
    for (int j = 0; j < n; ++j) qp.Aeq(i, j) = N01(rng);
    qp.beq[i] = qp.Aeq.row(i).dot(x0);
  }
  for (int i = 0; i < mA; ++i) {
    for (int j = 0; j < n; ++j) qp.A(i, j) = N01(rng);
    const double ax = qp.A.row(i).dot(x0);
    const double u = std::abs(N01(rng)) * 0.3, l = std::abs(N01(rng)) * 0.3;
    const int kind = i % 3;  // two-sided, upper only, lower only
    if (kind != 2) qp.uA[i] = ax + u;
    if (kind != 1) qp.lA[i] = ax - l;
  }
  if (bounds)
    for (int j = 0; j < n; ++j) {
      qp.lb[j] = x0[j] - 1.0;
      qp.ub[j] = x0[j] + 1.0;
    }
  return qp;
}

TEST(QpSolver, RandomConvexProblemsSatisfyKkt) {
  std::mt19937 rng(7);
  QpSolver solver;
  QpResult r;
  int constrained = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 30, meq = trial % 4 == 0 ? std::min(n / 3, 3) : 0;
    const int mA = (trial * 7) % 60;
    QpProblem qp = randomProblem(rng, n, meq, mA, trial % 2 == 0);
    solver.solve(qp, {}, r);
    ASSERT_EQ(r.status, QpStatus::Optimal) << "trial " << trial;
    const auto k = test::kkt(qp, r);
    EXPECT_LT(k.worst(), 1e-8) << "trial " << trial << " stat " << k.stationarity << " primal " << k.primal
                               << " dual " << k.dual << " compl " << k.complementarity;
    constrained += r.active.size() > static_cast<size_t>(meq);
  }
  EXPECT_GT(constrained, 150);  // the test exercises active inequalities, not just free minima
}

TEST(QpSolver, HotStartGivesTheSameSolutionInFewerIterations) {
  std::mt19937 rng(11);
  QpSolver solver;
  QpResult cold, hot;
  int cold_iters = 0, hot_iters = 0;
  for (int trial = 0; trial < 50; ++trial) {
    QpProblem qp = randomProblem(rng, 20, 2, 50, true);
    solver.solve(qp, {}, cold);
    ASSERT_EQ(cold.status, QpStatus::Optimal);
    // perturb the linear term slightly, as the next MPC sample would
    for (int j = 0; j < qp.n(); ++j) qp.p[j] += 1e-3 * std::sin(j + trial);
    QpResult cold2;
    solver.solve(qp, {}, cold2);
    solver.solve(qp, cold.active, hot);
    ASSERT_EQ(hot.status, QpStatus::Optimal);
    EXPECT_LT(test::kkt(qp, hot).worst(), 1e-8);
    EXPECT_LT((hot.x - cold2.x).lpNorm<Eigen::Infinity>(), 1e-8);
    cold_iters += cold2.iterations;
    hot_iters += hot.iterations;
  }
  EXPECT_LT(hot_iters, cold_iters / 2);
}

TEST(QpSolver, HotStartFromAWrongGuessStillOptimal) {
  std::mt19937 rng(5);
  QpSolver solver;
  QpResult r;
  for (int trial = 0; trial < 50; ++trial) {
    QpProblem qp = randomProblem(rng, 12, 1, 30, false);
    std::vector<int> guess;
    for (int id = 1; id < 1 + 60; id += 3) guess.push_back(id);  // arbitrary, mostly wrong
    solver.solve(qp, guess, r);
    ASSERT_EQ(r.status, QpStatus::Optimal);
    EXPECT_LT(test::kkt(qp, r).worst(), 1e-8);
  }
}

TEST(QpSolver, RedundantAndParallelConstraints) {
  // min (x-2)^2 + (y-2)^2 with x + y <= 1 repeated, a parallel 2x + 2y <= 2, and x <= 0.5 twice.
  QpProblem qp;
  qp.resize(2, 0, 5, true);
  qp.Q = 2.0 * Eigen::Matrix2d::Identity();
  qp.p << -4, -4;
  qp.A << 1, 1, 1, 1, 2, 2, 1, 0, 1, 0;
  qp.uA << 1, 1, 2, 0.5, 0.5;
  QpSolver solver;
  QpResult r;
  solver.solve(qp, {}, r);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 0.5, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
  EXPECT_LT(test::kkt(qp, r).worst(), 1e-10);
  // the same with the duplicates offered as a hot start
  std::vector<int> all = {1, 3, 5, 7, 9};
  solver.solve(qp, all, r);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_LT(test::kkt(qp, r).worst(), 1e-10);
}

TEST(QpSolver, RedundantEqualities) {
  QpProblem qp;
  qp.resize(3, 3, 0, false);
  qp.Q = Eigen::Matrix3d::Identity();
  qp.p << 1, 2, 3;
  qp.Aeq << 1, 1, 0, 2, 2, 0, 0, 1, 1;  // the second row repeats the first
  qp.beq << 1, 2, 0;
  QpSolver solver;
  QpResult r;
  solver.solve(qp, {}, r);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_LT(test::kkt(qp, r).worst(), 1e-10);
}

TEST(QpSolver, ZeroCurvatureDirections) {
  std::mt19937 rng(3);
  QpSolver solver;
  QpResult r;
  for (int trial = 0; trial < 40; ++trial) {
    // rank-deficient Q, bounded by box constraints so that a minimum exists
    QpProblem qp = randomProblem(rng, 8, 0, 10, true, /*psd_rank=*/3);
    solver.solve(qp, {}, r);
    ASSERT_EQ(r.status, QpStatus::Optimal) << trial;
    EXPECT_LT(test::kkt(qp, r).worst(), 1e-7) << trial;
  }
  // Q = 0: a linear program on a box
  QpProblem lp;
  lp.resize(2, 0, 0, true);
  lp.p << 1, -1;
  lp.lb << -1, -1;
  lp.ub << 2, 3;
  solver.solve(lp, {}, r);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], -1, 1e-9);
  EXPECT_NEAR(r.x[1], 3, 1e-9);
}

TEST(QpSolver, UnboundedIsAStatus) {
  QpProblem qp;
  qp.resize(2, 0, 0, false);
  qp.Q << 1, 0, 0, 0;
  qp.p << 0, -1;  // decreases forever along y
  QpSolver solver;
  QpResult r;
  solver.solve(qp, {}, r);
  EXPECT_EQ(r.status, QpStatus::Unbounded);
}

TEST(QpSolver, InfeasibleIsAStatusNeverNaN) {
  QpProblem qp;
  qp.resize(2, 0, 2, false);
  qp.Q = Eigen::Matrix2d::Identity();
  qp.p << 0, 0;
  qp.A << 1, 1, 1, 1;
  qp.lA << 2, -kInf;
  qp.uA << kInf, 1;  // x + y >= 2 and x + y <= 1
  QpSolver solver;
  QpResult r;
  solver.solve(qp, {}, r);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_TRUE(r.x.allFinite());
  // inconsistent equalities
  QpProblem eq;
  eq.resize(2, 2, 0, false);
  eq.Q = Eigen::Matrix2d::Identity();
  eq.Aeq << 1, 0, 1, 0;
  eq.beq << 0, 1;
  solver.solve(eq, {}, r);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  // random boxes made empty
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    QpProblem q = randomProblem(rng, 6, 0, 8, true);
    q.lb[trial % 6] = q.ub[trial % 6] + 0.1;
    solver.solve(q, {}, r);
    EXPECT_EQ(r.status, QpStatus::Infeasible) << trial;
    EXPECT_TRUE(r.x.allFinite());
  }
}


// A problem with the two-axis structure (QpAxes) of the walker's translation QP: two halves of
// nb variables with the same Hessian block, rows (c0 C_k, c1 C_k), bounds on the last `bounded`
// variables of each half (unit rows of C), some of them equal (lb = ub), from a feasible point.
QpProblem randomTwoAxisProblem(std::mt19937& rng, int nb, int mA, int bounded) {
  std::normal_distribution<double> N01;
  const int n = 2 * nb, nbasis = mA / 3 + 1;
  QpProblem qp;
  qp.resize(n, 0, mA, true);
  Eigen::MatrixXd M(nb + 2, nb);
  for (int i = 0; i < M.rows(); ++i)
    for (int j = 0; j < nb; ++j) M(i, j) = N01(rng);
  Eigen::MatrixXd Qb = M.transpose() * M;
  Qb.diagonal().array() += 0.1;
  qp.Q.topLeftCorner(nb, nb) = Qb;
  qp.Q.bottomRightCorner(nb, nb) = Qb;
  for (int j = 0; j < n; ++j) qp.p[j] = 3.0 * N01(rng);
  QpAxes& ax = qp.axes;
  ax.C.setZero(nbasis + bounded, nb);
  for (int k = 0; k < nbasis; ++k)
    for (int j = 0; j < nb; ++j) ax.C(k, j) = N01(rng);
  ax.row_basis.assign(mA, 0);
  ax.coef.setZero(mA, 2);
  ax.bound_basis.assign(nb, -1);
  for (int b = 0; b < bounded; ++b) {
    ax.C(nbasis + b, nb - bounded + b) = 1.0;
    ax.bound_basis[nb - bounded + b] = nbasis + b;
  }
  ax.used = true;
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) x0[j] = 0.5 * N01(rng);
  for (int r = 0; r < mA; ++r) {
    const double th = 6.283 * (r % 7) / 7.0 + 0.1 * N01(rng);  // edge normals, as a polygon's
    ax.setRow(qp.A, r, r % nbasis, std::cos(th), std::sin(th));
    const double a = qp.A.row(r).dot(x0);
    qp.uA[r] = a + 0.3 * std::abs(N01(rng));
    if (r % 4 == 0) qp.lA[r] = a - 0.3 * std::abs(N01(rng));
  }
  for (int b = 0; b < bounded; ++b)
    for (int h = 0; h < 2; ++h) {
      const int v = h * nb + nb - bounded + b;
      if (b == 0 && h == 0 && mA % 2 == 0) {
        qp.lb[v] = qp.ub[v] = x0[v];  // a frozen landing point
      } else {
        qp.lb[v] = x0[v] - 0.2;
        qp.ub[v] = x0[v] + 0.2;
      }
    }
  return qp;
}

TEST(QpSolver, TheTwoAxisPathSolvesAsTheDenseOne) {
  std::mt19937 rng(23);
  QpSolver two, dense;
  QpResult rt, rd, hot;
  int constrained = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int nb = 4 + trial % 16, mA = 4 + (trial * 5) % 60;
    QpProblem qp = randomTwoAxisProblem(rng, nb, mA, 1 + trial % 3);
    ASSERT_TRUE(qp.structured());
    QpProblem plain = qp;
    plain.axes.used = false;
    two.solve(qp, {}, rt);
    EXPECT_TRUE(two.stats().structured);
    dense.solve(plain, {}, rd);
    EXPECT_FALSE(dense.stats().structured);
    ASSERT_EQ(rt.status, QpStatus::Optimal) << trial;
    ASSERT_EQ(rd.status, QpStatus::Optimal) << trial;
    EXPECT_LT(test::kkt(qp, rt).worst(), 1e-8) << trial;
    EXPECT_LT((rt.x - rd.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1 + rd.x.lpNorm<Eigen::Infinity>())) << trial;
    std::vector<int> a = rt.active, b = rd.active;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << trial;
    constrained += rt.active.size() > 2;
    // hot-started from its own solution: no step but entering the frozen bound (an equality);
    // from half of it and a wrong guess: the same solution
    two.solve(qp, rt.active, hot);
    EXPECT_EQ(hot.iterations, mA % 2 == 0 ? 1 : 0) << trial;
    std::vector<int> half(a.begin(), a.begin() + a.size() / 2);
    half.push_back(1);  // and a wrong one
    two.solve(qp, half, hot);
    ASSERT_EQ(hot.status, QpStatus::Optimal) << trial;
    EXPECT_LT((hot.x - rd.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1 + rd.x.lpNorm<Eigen::Infinity>())) << trial;
  }
  EXPECT_GT(constrained, 150);
}

TEST(QpSolver, AStructureThatDoesNotHoldIsNotUsed) {
  std::mt19937 rng(29);
  QpProblem qp = randomTwoAxisProblem(rng, 6, 12, 2);
  ASSERT_TRUE(qp.structured());
  QpProblem bound = qp;  // a finite bound on a variable the structure has no unit row for
  bound.lb[0] = -1.0;
  EXPECT_FALSE(bound.structured());
  QpProblem sizes = qp;
  sizes.axes.row_basis.pop_back();
  EXPECT_FALSE(sizes.structured());
  QpProblem eq = qp;  // equalities are not part of the structure
  eq.Aeq.setOnes(1, qp.n());
  eq.beq.setZero(1);
  EXPECT_FALSE(eq.structured());
  QpProblem reset = qp;
  reset.resize(qp.n(), 0, qp.mA(), true);
  EXPECT_FALSE(reset.structured());
  // the dense path still solves what the structure would have
  QpSolver s;
  QpResult r;
  s.solve(bound, {}, r);
  EXPECT_FALSE(s.stats().structured);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_LT(test::kkt(bound, r).worst(), 1e-8);
}

TEST(QpSolver, TheTwoAxisPathDetectsInfeasibility) {
  std::mt19937 rng(31);
  QpSolver s;
  QpResult r;
  for (int trial = 0; trial < 20; ++trial) {
    QpProblem qp = randomTwoAxisProblem(rng, 8, 20, 2);
    // a row and its mirror image a unit apart: a'x <= b and -a'x <= -b - 1
    const int k = qp.axes.row_basis[0];
    qp.axes.setRow(qp.A, 1, k, -qp.axes.coef(0, 0), -qp.axes.coef(0, 1));
    qp.uA[1] = -qp.uA[0] - 1.0;
    qp.lA[1] = -kInf;
    s.solve(qp, {}, r);
    EXPECT_TRUE(s.stats().structured);
    EXPECT_EQ(r.status, QpStatus::Infeasible) << trial;
    EXPECT_TRUE(r.x.allFinite());
  }
}

}  // namespace
}  // namespace walker
