#include "walker/mpc/orientation_preview.h"

#include <algorithm>
#include <cmath>

namespace walker {

void meanVelocityRows(int N, int S2, double T, Eigen::MatrixXd& Ep, Eigen::VectorXd& e0) {
  const int rows = std::max(0, N - S2 + 1);
  Ep.setZero(rows, N);
  e0.setZero(rows);
  const double w = 1.0 / (S2 * T);
  for (int r = 0; r < rows; ++r) {
    const int j = S2 + r;  // 1-based sample index
    Ep(r, j - 1) = w;
    if (j - S2 >= 1) Ep(r, j - S2 - 1) = -w;
    else e0[r] = -w;
  }
}

OrientationPreview::OrientationPreview(const WalkerParams& p, const JerkIntegration& m) : p_(p), m_(m) {
  QpSolver::Options o;
  o.max_iter = p.qp_max_iter;
  solver_.setOptions(o);
  meanVelocityRows(m.N, 2 * p.samplesPerStep(), m.T, Ep_, e0_);
  EpUp_ = Ep_ * m.Up;
  UpTUp_ = m.Up.transpose() * m.Up;
  Htrunk_ = p.alpha_yaw * m.Uv.transpose() * m.Uv + p.beta_yaw * EpUp_.transpose() * EpUp_ +
            2.0 * p.gamma_yaw * UpTUp_;
  Htrunk_.diagonal().array() += p.epsilon_yaw;
  for (int f = 0; f < 2; ++f) {
    free_[f].reserve(m.N);
    freeOf_[f].resize(m.N);
  }
}

void OrientationPreview::build(const SupportFsm& fsm, const Preview& pv, const Eigen::Vector3d& trunk,
                               const Eigen::Vector3d foot[2], double wz, int relax) {
  const int n = layout(fsm, pv);
  const int meq = 10;
  const int mA = relax < 2 ? 7 * m_.N : 0;
  qp_.resize(n, meq, mA, false);
  objective(trunk, foot, wz, n);
  equalities(fsm, pv, trunk, foot, relax);
  if (mA > 0) inequalities(trunk, foot);
}

int OrientationPreview::layout(const SupportFsm& fsm, const Preview& pv) {
  const int N = m_.N;
  // Variables: the N trunk jerks, then for each foot `cap_` jerks: those of the intervals it
  // spends in the air, then unused ones. On the ground a foot's jerk is zero by (29), so it is
  // no variable at all; an unused variable appears in no constraint and costs epsilon/2 x^2,
  // so it is 0. cap_ only grows (to the most intervals a foot has spent in the air in one
  // preview, 7 of 16 when walking), so the size stays put and nothing is allocated.
  for (int f = 0; f < 2; ++f) {
    free_[f].clear();
    for (int c = 0; c < N; ++c)
      if (fsm.swinging(pv.state[c], pv.sample + c, static_cast<Foot>(f))) free_[f].push_back(c);
    cap_ = std::max(cap_, static_cast<int>(free_[f].size()));
  }
  const int n = N + 2 * cap_;
  for (int f = 0; f < 2; ++f) {
    std::fill(freeOf_[f].begin(), freeOf_[f].end(), -1);
    for (int i = 0; i < static_cast<int>(free_[f].size()); ++i) freeOf_[f][free_[f][i]] = N + f * cap_ + i;
  }
  return n;
}

// (27)-(28)
void OrientationPreview::objective(const Eigen::Vector3d& trunk, const Eigen::Vector3d foot[2], double wz, int n) {
  const int N = m_.N;
  tp_.noalias() = m_.Sp * trunk;  // trunk yaw with zero jerk
  qp_.Q.topLeftCorner(N, N) = Htrunk_;
  for (int v = N; v < n; ++v) qp_.Q(v, v) = p_.epsilon_yaw;
  vr_.noalias() = m_.Sv * trunk;
  vr_.array() -= wz;
  g_.noalias() = p_.alpha_yaw * (m_.Uv.transpose() * vr_);
  if (Ep_.rows() > 0) {
    mr_.noalias() = Ep_ * tp_;
    mr_ += e0_ * trunk[0];
    mr_.array() -= wz;
    g_.noalias() += p_.beta_yaw * (EpUp_.transpose() * mr_);
  }
  for (int f = 0; f < 2; ++f) {
    dev_.noalias() = m_.Sp * foot[f];
    dev_ -= tp_;  // foot minus trunk, zero jerks
    g_.noalias() -= p_.gamma_yaw * (m_.Up.transpose() * dev_);
    for (int ca : free_[f]) {
      const int va = freeOf_[f][ca];
      for (int cb : free_[f]) qp_.Q(va, freeOf_[f][cb]) += p_.gamma_yaw * UpTUp_(ca, cb);
      qp_.Q.col(va).head(N) = -p_.gamma_yaw * UpTUp_.col(ca);
      qp_.Q.row(va).head(N) = -p_.gamma_yaw * UpTUp_.col(ca).transpose();
      qp_.p[va] = p_.gamma_yaw * m_.Up.col(ca).dot(dev_);
    }
  }
  qp_.p.head(N) = g_;
}

// (29), and the feet's yaws equal the trunk's at a stop
void OrientationPreview::equalities(const SupportFsm& fsm, const Preview& pv, const Eigen::Vector3d& trunk,
                                    const Eigen::Vector3d foot[2], int relax) {
  const int N = m_.N;
  // equalities: touch-down with zero yaw rate and acceleration; equal yaws at a stop. Unused
  // rows stay zero (redundant, consistent), again to keep the size fixed.
  int touch[2][2], ntouch[2] = {0, 0};  // samples j at which foot f touches down
  for (int f = 0; f < 2; ++f)
    for (int c = 0; c < N; ++c) {
      if (freeOf_[f][c] < 0) continue;
      const bool next_air = c + 1 < N ? freeOf_[f][c + 1] >= 0
                                      : fsm.swinging(pv.state[N], pv.sample + N, static_cast<Foot>(f));
      if (!next_air && ntouch[f] < 2) touch[f][ntouch[f]++] = c + 1;
    }
  int stop_j = -1;
  const bool any_free = !free_[0].empty() || !free_[1].empty();
  if (relax < 1 && any_free)
    for (int j = 1; j <= N; ++j)
      if (pv.state[j].phase == SupportPhase::Double && pv.state[j - 1].phase == SupportPhase::Single) {
        stop_j = j;
        break;
      }

  int e = 0;
  for (int f = 0; f < 2; ++f)
    for (int t = 0; t < ntouch[f]; ++t) {
      const int j = touch[f][t];
      for (int c : free_[f]) {
        qp_.Aeq(e, freeOf_[f][c]) = m_.Uv(j - 1, c);
        qp_.Aeq(e + 1, freeOf_[f][c]) = m_.Ua(j - 1, c);
      }
      qp_.beq[e] = -m_.Sv.row(j - 1).dot(foot[f]);
      qp_.beq[e + 1] = -m_.Sa.row(j - 1).dot(foot[f]);
      e += 2;
    }
  e = 8;
  if (stop_j > 0) {  // at the stop, yaw_L(j) = yaw_R(j) = trunk yaw(j): feet side by side under the trunk
    for (int f = 0; f < 2; ++f) {
      qp_.Aeq.row(e + f).head(N) = -m_.Up.row(stop_j - 1);
      for (int c : free_[f]) qp_.Aeq(e + f, freeOf_[f][c]) = m_.Up(stop_j - 1, c);
      qp_.beq[e + f] = -(m_.Sp.row(stop_j - 1).dot(foot[f]) - m_.Sp.row(stop_j - 1).dot(trunk));
    }
  }
}

// (30)-(33), seven rows per sample
void OrientationPreview::inequalities(const Eigen::Vector3d& trunk, const Eigen::Vector3d foot[2]) {
  const int N = m_.N;
  const double lo[2] = {-p_.foot_trunk_angle_in, -p_.foot_trunk_angle_out};
  const double hi[2] = {p_.foot_trunk_angle_out, p_.foot_trunk_angle_in};
  const Eigen::MatrixXd* U[3] = {&m_.Up, &m_.Uv, &m_.Ua};
  const Eigen::MatrixXd* S[3] = {&m_.Sp, &m_.Sv, &m_.Sa};
  for (int j = 1; j <= N; ++j) {
    const int r0 = 7 * (j - 1);
    for (int d = 0; d < 3; ++d) {       // angle, rate, acceleration
      for (int f = 0; f < 2; ++f) {     // foot minus trunk
        const int r = r0 + 2 * d + f;
        qp_.A.row(r).head(N) = -U[d]->row(j - 1);
        for (int c : free_[f]) qp_.A(r, freeOf_[f][c]) = (*U[d])(j - 1, c);
        const double shift = S[d]->row(j - 1).dot(foot[f]) - S[d]->row(j - 1).dot(trunk);
        const double l = d == 0 ? lo[f] : d == 1 ? -p_.foot_trunk_rate_max : -p_.foot_trunk_acc_max;
        const double h = d == 0 ? hi[f] : d == 1 ? p_.foot_trunk_rate_max : p_.foot_trunk_acc_max;
        qp_.lA[r] = l - shift;
        qp_.uA[r] = h - shift;
      }
    }
    const int r = r0 + 6;  // (30): yaw_R - yaw_L
    for (int f = 0; f < 2; ++f)
      for (int c : free_[f]) qp_.A(r, freeOf_[f][c]) = (f == 1 ? 1.0 : -1.0) * m_.Up(j - 1, c);
    const double shift = m_.Sp.row(j - 1).dot(foot[1]) - m_.Sp.row(j - 1).dot(foot[0]);
    qp_.lA[r] = -p_.feet_angle_max - shift;
    qp_.uA[r] = p_.feet_angle_max - shift;
  }
}

void OrientationPreview::solve(const SupportFsm& fsm, const Preview& pv, const Eigen::Vector3d& trunk,
                               const Eigen::Vector3d foot[2], double wz, OrientationPlan& out) {
  const int N = m_.N;
  out.iterations = 0;
  out.status = QpStatus::Optimal;
  out.relaxed = 0;
  jt_.setZero(N);
  jf_[0].setZero(N);
  jf_[1].setZero(N);
  // Nothing to turn: no yaw-rate reference, trunk and feet aligned and at rest. Zero jerks
  // then cost nothing and break no constraint, so they are the exact optimum: skip the QP.
  const bool still = wz == 0.0 && trunk[1] == 0.0 && trunk[2] == 0.0 &&
                     foot[0] == Eigen::Vector3d(trunk[0], 0, 0) && foot[1] == Eigen::Vector3d(trunk[0], 0, 0);
  if (still) {
    warm_.clear();
  } else {
    for (int relax = 0; relax < 3; ++relax) {
      build(fsm, pv, trunk, foot, wz, relax);
      // hot start: last solve's active rows, moved one sample earlier (the equalities come
      // first and are always as many)
      shifted_.clear();
      const int meq = qp_.meq(), shift = static_cast<int>(pv.sample - prev_sample_);
      if (relax < 2)
        for (int id : warm_) {
          const int row = (id - meq) / 2 - 7 * shift;
          if (id >= meq && row >= 0 && row < qp_.mA()) shifted_.push_back(meq + 2 * row + (id - meq) % 2);
        }
      solver_.solve(qp_, shifted_, res_);
      out.iterations += res_.iterations;
      out.status = res_.status;
      out.relaxed = relax;
      if (res_.status == QpStatus::Optimal) break;
    }
    warm_ = res_.active;
    if (res_.status == QpStatus::Optimal) {  // else zero jerks: the yaws coast
      jt_ = res_.x.head(N);
      for (int f = 0; f < 2; ++f)
        for (int c : free_[f]) jf_[f][c] = res_.x[freeOf_[f][c]];
    }
  }
  prev_sample_ = pv.sample;

  // the previewed yaws, (2)-(4)
  out.trunk.resize(N + 1);
  out.trunk_rate.resize(N + 1);
  out.trunk[0] = trunk[0];
  out.trunk_rate[0] = trunk[1];
  out.trunk.tail(N).noalias() = m_.Up * jt_;
  out.trunk.tail(N).noalias() += m_.Sp * trunk;
  out.trunk_rate.tail(N).noalias() = m_.Uv * jt_;
  out.trunk_rate.tail(N).noalias() += m_.Sv * trunk;
  out.jerk_trunk = jt_[0];
  for (int f = 0; f < 2; ++f) {
    out.foot[f].resize(N + 1);
    out.foot[f][0] = foot[f][0];
    out.foot[f].tail(N).noalias() = m_.Up * jf_[f];
    out.foot[f].tail(N).noalias() += m_.Sp * foot[f];
    out.jerk_foot[f] = jf_[f][0];
  }
}

}  // namespace walker
