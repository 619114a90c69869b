#pragma once
// Independent check of a QP solution: the KKT conditions, recomputed from the problem.
#include <algorithm>
#include <cmath>

#include "walker/mpc/qp_solver.h"

namespace walker::test {

struct KktResiduals {
  double stationarity = 0;    // |Qx + p - sum lambda_i a_i|_inf
  double primal = 0;          // largest violation of any constraint
  double dual = 0;            // most negative inequality multiplier (as a positive number)
  double complementarity = 0; // largest |lambda_i * slack_i|
  double largest_multiplier = 0;
  double worst() const { return std::max({stationarity, primal, dual, complementarity}); }
  // the same with stationarity and complementarity relative to the multipliers' size: a
  // command far out of reach puts the plan on a vertex of the feasible set where they are
  // in the thousands, and rounding with them
  double worstRelative() const {
    return std::max({primal, dual, stationarity / (1 + largest_multiplier), complementarity / (1 + largest_multiplier)});
  }
};

inline KktResiduals kkt(const QpProblem& qp, const QpResult& r) {
  const int n = qp.n(), meq = qp.meq(), mA = qp.mA();
  Eigen::VectorXd g = qp.Q * r.x + qp.p;
  KktResiduals k;
  for (size_t j = 0; j < r.active.size(); ++j) {
    const int id = r.active[j];
    const double lam = r.multipliers[j];
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
    double s;
    if (id < meq) {
      a = qp.Aeq.row(id).transpose();
      s = a.dot(r.x) - qp.beq[id];
    } else if (id < meq + 2 * mA) {
      const int row = (id - meq) / 2;
      const bool lower = (id - meq) % 2 == 0;
      a = (lower ? 1.0 : -1.0) * qp.A.row(row).transpose();
      s = lower ? qp.A.row(row).dot(r.x) - qp.lA[row] : qp.uA[row] - qp.A.row(row).dot(r.x);
      k.dual = std::max(k.dual, -lam);
    } else {
      const int b = (id - meq - 2 * mA) / 2;
      const bool lower = (id - meq - 2 * mA) % 2 == 0;
      a[b] = lower ? 1.0 : -1.0;
      s = lower ? r.x[b] - qp.lb[b] : qp.ub[b] - r.x[b];
      k.dual = std::max(k.dual, -lam);
    }
    g -= lam * a;
    k.largest_multiplier = std::max(k.largest_multiplier, std::abs(lam));
    k.complementarity = std::max(k.complementarity, std::abs(lam * s));
  }
  k.stationarity = g.lpNorm<Eigen::Infinity>();
  for (int i = 0; i < meq; ++i) k.primal = std::max(k.primal, std::abs(qp.Aeq.row(i).dot(r.x) - qp.beq[i]));
  for (int i = 0; i < mA; ++i) {
    const double ax = qp.A.row(i).dot(r.x);
    k.primal = std::max({k.primal, qp.lA[i] - ax, ax - qp.uA[i]});
  }
  if (qp.hasBounds())
    for (int i = 0; i < n; ++i) k.primal = std::max({k.primal, qp.lb[i] - r.x[i], r.x[i] - qp.ub[i]});
  return k;
}

}  // namespace walker::test
