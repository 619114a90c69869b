#include "walker/mpc/translation_qp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walker {

TranslationQp::TranslationQp(const WalkerParams& p, const JerkIntegration& m, const CopPolygons& cop,
                             const FootPlacement& place)
    : p_(p), m_(m), cop_(cop), place_(place) {
  QpSolver::Options o;
  o.max_iter = p.qp_max_iter;
  solver_.setOptions(o);
  meanVelocityRows(m.N, 2 * p.samplesPerStep(), m.T, Ep_, e0_);
  EpUp_ = Ep_ * m.Up;
  Hjj_ = p.alpha * m.Uv.transpose() * m.Uv + p.beta * EpUp_.transpose() * EpUp_;
  Hjj_.diagonal().array() += p.epsilon;
  gamma_.resize(m.N);
  UzG_.resize(m.N, m.N);
  delta_.resize(m.N);
  UpD_.resize(m.N, m.N);
  // active sets have at most as many rows as there are variables (2 (N + m) + 1, m <= N):
  // reserved once, so that carrying them over never allocates
  const size_t most = static_cast<size_t>(4 * m.N + 1);
  warm_.reserve(most);
  shifted_.reserve(2 * most);  // and the rows guessed for the samples that enter the horizon
  history_.resize(static_cast<size_t>(2 * p.samplesPerStep()));
  for (GaitMemory& g : history_) {
    g.pattern.reserve(static_cast<size_t>(m.N + 1));
    g.active.reserve(most);
  }
  pattern_.reserve(static_cast<size_t>(m.N + 1));
}

// Whether sample j of the preview lies in a held lift-off's double support (TranslationInput::held).
bool TranslationQp::heldSample(const Preview& pv, const TranslationInput& in, int j) {
  return in.held && pv.column[j] == 0 && pv.state[j].phase == SupportPhase::Single && pv.sample + j >= pv.state[j].touch;
}

// Rows row0.. of "point inside the support polygon" (eq. 22-26): the point is
// (u . jerk_x + px0, u . jerk_y + py0), the polygon belongs to the support foot of column
// `col` (f_i when 0, else footstep col of F-bar) rotated by `yaw`. Each row is the edge's
// normal times the row `basis` of the two-axis structure, (u, -e_col).
void TranslationQp::supportRows(int row0, int basis, const ConvexPolygon& poly, double yaw,
                                const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& u,
                                double px0, double py0, int col, const TranslationInput& in) {
  const int N = m_.N;
  QpAxes& ax = qp_.axes;
  ax.C.row(basis).head(N) = u;
  if (col > 0) ax.C(basis, N + col - 1) = -1.0;
  const Eigen::Matrix2d R = rot2(yaw);
  for (int e = 0; e < poly.edges(); ++e) {
    const Eigen::Vector2d nr = R * poly.normals[e];
    const int row = row0 + e;
    ax.setRow(qp_.A, row, basis, nr.x(), nr.y());
    double rhs = poly.offsets[e] - nr.x() * px0 - nr.y() * py0;
    if (col == 0) rhs += nr.x() * in.support.x + nr.y() * in.support.y;
    qp_.uA[row] = rhs;
  }
}

void TranslationQp::build(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in,
                          Terminal terminal) {
  const int N = m_.N, m = pv.steps();
  const bool soft = terminal == Terminal::Soft;
  // u of eq. (18) (blocks: x jerks at 0, x footsteps at N, y jerks at N + m, y footsteps at
  // 2N + m), then the slack of the soft rows
  const int n = 2 * (N + m) + (soft ? 1 : 0);
  const int ncop = 4 * N, nplace = 5 * m, nterm = terminal != Terminal::None ? 4 : 0;
  qp_.resize(n, 0, ncop + nplace + nterm, true);
  // the two-axis structure (QpAxes): Q = diag(Q', Q') and every row is (n_x c', n_y c') for a
  // row c of C: one per sample (CoP rows), per footstep (placement), the terminal rows, and
  // the unit rows of the footsteps' bounds. The soft terminal's slack breaks it.
  const int nb = N + m, kBound = N + m + 1;  // C's rows: N CoP, m placement (kPlace), terminal (kTerm), bounds
  QpAxes& ax = qp_.axes;
  ax.C.setZero(N + 2 * m + 1, nb);
  ax.row_basis.assign(qp_.mA(), 0);
  ax.coef.setZero(qp_.mA(), 2);
  ax.bound_basis.assign(nb, -1);
  for (int k = 0; k < m; ++k) {
    ax.C(kBound + k, N + k) = 1.0;
    ax.bound_basis[N + k] = kBound + k;
  }
  ax.used = !soft;

  references(pv, yaw, in);
  hessian(pv);
  linearTerm(pv, in);
  constraints(pv, yaw, in, terminal);
}

// The per-sample references and centring weights the cost is built from.
void TranslationQp::references(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in) {
  const int N = m_.N;
  // per-sample references: velocity rotated by the previewed trunk yaw, and the known part
  // of the CoP target F = V f_i + V-bar F-bar + centre offset (eq. 13, §VI)
  refx_.resize(N); refy_.resize(N); fx_.resize(N); fy_.resize(N);
  for (int j = 1; j <= N; ++j) {
    const Eigen::Vector2d v = rot2(yaw.trunk[j]) * in.vref;
    refx_[j - 1] = v.x();
    refy_[j - 1] = v.y();
    const SupportState& s = pv.state[j];
    const double th = yaw.foot[static_cast<int>(s.foot)][j];
    const Eigen::Vector2d c = rot2(th) * (heldSample(pv, in, j) ? in.held_centre : cop_.centre(s.phase, s.foot));
    fx_[j - 1] = c.x() + (pv.column[j] == 0 ? in.support.x : 0.0);
    fy_[j - 1] = c.y() + (pv.column[j] == 0 ? in.support.y : 0.0);
  }
  // CoP-centring weight per sample: stronger in double support, so that a robot at rest
  // brings its CoM back between its feet rather than stopping wherever it is
  for (int j = 1; j <= N; ++j)
    gamma_[j - 1] = pv.state[j].phase == SupportPhase::Double ? p_.gamma_double : p_.gamma;
  UzG_ = gamma_.asDiagonal() * m_.Uz;
  // CoM-centring weight per sample (ours): in the double support of a stop the CoM itself is
  // drawn to the feet's middle -- the CoP term alone lets it stand wherever the CoP balances it
  centring_ = false;
  for (int j = 1; j <= N; ++j) {
    delta_[j - 1] = in.stopping && pv.state[j].phase == SupportPhase::Double ? p_.com_centring : 0.0;
    centring_ = centring_ || delta_[j - 1] > 0;
  }
  if (centring_) UpD_ = delta_.asDiagonal() * m_.Up;
  // mean reference over each two-step window of (16)
  const int S2 = 2 * p_.samplesPerStep();
  mx_.resize(Ep_.rows()); my_.resize(Ep_.rows());
  for (int r = 0; r < Ep_.rows(); ++r) {
    const int j = S2 + r;
    mx_[r] = refx_.segment(j - S2, S2).mean();
    my_[r] = refy_.segment(j - S2, S2).mean();
  }
}

void TranslationQp::hessian(const Preview& pv) {
  const int N = m_.N, m = pv.steps(), ox = 0, fxo = N;
  // Hessian (19)-(20): Q' built once in the x block, then copied to the y block
  auto Qx = qp_.Q.topLeftCorner(N + m, N + m);
  Qx.topLeftCorner(N, N) = Hjj_;
  // w_j |U_j u + S_j c - V f - V-bar F-bar - centre|^2 per sample, UW = diag(w) U: the Hessian
  // of the CoP centring of (15) (U = Uz) and of our CoM centring (U = Up) -- U'UW on the
  // jerks, -UW' V-bar between jerks and footsteps, w V-bar'V-bar on the footsteps
  const auto centringHessian = [&](const Eigen::MatrixXd& U, const Eigen::MatrixXd& UW, const Eigen::VectorXd& w) {
    Qx.topLeftCorner(N, N).noalias() += U.transpose() * UW;
    for (int j = 1; j <= N; ++j) {
      const int col = pv.column[j];
      if (col == 0) continue;
      Qx.col(fxo + col - 1).head(N) -= UW.row(j - 1).transpose();
      Qx(fxo + col - 1, fxo + col - 1) += w[j - 1];
    }
  };
  centringHessian(m_.Uz, UzG_, gamma_);
  if (centring_) centringHessian(m_.Up, UpD_, delta_);
  // with gamma = 0 nothing weighs a footstep in single support (only the constraints place it):
  // a least weight keeps Q positive definite, so the problem stays strictly convex (its
  // solution unique) and the fast factorisation applies; the defaults weigh more already
  for (int k = 0; k < m; ++k) Qx(fxo + k, fxo + k) = std::max(Qx(fxo + k, fxo + k), kLeastFootstepWeight);
  Qx.block(fxo, ox, m, N) = Qx.block(ox, fxo, N, m).transpose();
  qp_.Q.block(N + m, N + m, N + m, N + m) = Qx;
}

void TranslationQp::linearTerm(const Preview& pv, const TranslationInput& in) {
  const int N = m_.N, m = pv.steps(), ox = 0, fxo = N, oy = N + m, fyo = 2 * N + m;
  // linear term (21)
  for (int b = 0; b < 2; ++b) {
    const Eigen::Vector3d& c = b == 0 ? in.cx : in.cy;
    const Eigen::VectorXd& ref = b == 0 ? refx_ : refy_;
    const Eigen::VectorXd& mref = b == 0 ? mx_ : my_;
    const Eigen::VectorXd& f = b == 0 ? fx_ : fy_;
    const int oj = b == 0 ? ox : oy, of = b == 0 ? fxo : fyo;
    Eigen::VectorXd& z = b == 0 ? zx_ : zy_;
    z.noalias() = m_.Sz * c;
    z -= f;  // CoP minus its target with zero jerk and zero footsteps
    Eigen::VectorXd& g = b == 0 ? gx_ : gy_;
    t1_.noalias() = m_.Sv * c;
    t1_ -= ref;
    g.noalias() = p_.alpha * (m_.Uv.transpose() * t1_);
    g.noalias() += UzG_.transpose() * z;
    if (Ep_.rows() > 0) {
      t2_.noalias() = m_.Sp * c;
      t3_.noalias() = Ep_ * t2_;
      t3_ += e0_ * c[0];
      t3_ -= mref;
      g.noalias() += p_.beta * (EpUp_.transpose() * t3_);
    }
    if (centring_) {
      t2_.noalias() = m_.Sp * c;
      t2_ -= f;  // CoM minus its target with zero jerk and zero footsteps
      g.noalias() += UpD_.transpose() * t2_;
      for (int j = 1; j <= N; ++j)
        if (pv.column[j] > 0) qp_.p[of + pv.column[j] - 1] -= delta_[j - 1] * t2_[j - 1];
    }
    qp_.p.segment(oj, N) = g;
    for (int j = 1; j <= N; ++j)
      if (pv.column[j] > 0) qp_.p[of + pv.column[j] - 1] -= gamma_[j - 1] * z[j - 1];
  }
}

void TranslationQp::constraints(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in,
                                Terminal terminal) {
  const int N = m_.N, m = pv.steps();
  const bool soft = terminal == Terminal::Soft;
  const int n = 2 * (N + m) + (soft ? 1 : 0), fxo = N, fyo = 2 * N + m;
  const int ncop = 4 * N, nplace = 5 * m, nterm = terminal != Terminal::None ? 4 : 0;
  const int kPlace = N, kTerm = N + m;  // C's rows (build)
  QpAxes& ax = qp_.axes;
  // CoP constraints (26): rows 4(j-1)+e
  for (int j = 1; j <= N; ++j) {
    const SupportState& s = pv.state[j];
    const double zx0 = m_.Sz.row(j - 1).dot(in.cx), zy0 = m_.Sz.row(j - 1).dot(in.cy);
    supportRows(4 * (j - 1), j - 1, heldSample(pv, in, j) ? *in.held : cop_.of(s.phase, s.foot),
                yaw.foot[static_cast<int>(s.foot)][j], m_.Uz.row(j - 1), zx0, zy0, pv.column[j], in);
  }

  // foot placement (34)-(35): footstep k inside the polygon of the previous support
  const bool frozen = in.swing_lands_as_step1 && m >= 1 && landingFrozen(p_, in.time_to_touchdown);
  for (int k = 1; k <= m; ++k) {
    if (k == 1 && frozen) continue;  // its landing point is fixed (below), chosen inside the polygon
    const Foot landing = pv.step_foot[k - 1];
    const int jb = pv.step_begin[k - 1];
    const ConvexPolygon& poly = place_.of(landing);
    const Eigen::Matrix2d R = rot2(yaw.foot[static_cast<int>(other(landing))][jb]);
    const int basis = kPlace + k - 1;  // (footstep k) - (footstep k-1, or the fixed f_i)
    ax.C(basis, N + k - 1) = 1.0;
    if (k > 1) ax.C(basis, N + k - 2) = -1.0;
    for (int e = 0; e < poly.edges(); ++e) {
      const Eigen::Vector2d nr = R * poly.normals[e];
      const int row = ncop + 5 * (k - 1) + e;
      ax.setRow(qp_.A, row, basis, nr.x(), nr.y());
      double rhs = poly.offsets[e];
      if (k == 1) rhs += nr.x() * in.support.x + nr.y() * in.support.y;
      qp_.uA[row] = rhs;
    }
  }

  // capturability at the end of the horizon (our addition to the paper): the divergent
  // component of motion xi = c + dc / omega at t_{i+N} inside the last support polygon, so
  // that the robot could still stop there. Without it an unreachable speed reference makes
  // the CoM run ahead of the feet just beyond the horizon; with it the speed saturates
  // (paper Fig. 4, right).
  if (nterm > 0) {
    const SupportState& s = pv.state[N];
    const double iw = std::sqrt(p_.com_height / p_.g);
    xiRow_ = m_.Up.row(N - 1) + iw * m_.Uv.row(N - 1);
    const double xx0 = m_.Sp.row(N - 1).dot(in.cx) + iw * m_.Sv.row(N - 1).dot(in.cx);
    const double xy0 = m_.Sp.row(N - 1).dot(in.cy) + iw * m_.Sv.row(N - 1).dot(in.cy);
    supportRows(ncop + nplace, kTerm, cop_.of(s.phase, s.foot), yaw.foot[static_cast<int>(s.foot)][N], xiRow_, xx0,
                xy0, pv.column[N], in);
    if (soft) {
      // a' u - sigma <= b, sigma >= 0, at the price kSoftLinear sigma + kSoftQuadratic sigma^2 / 2:
      // an exact penalty, so the DCM leaves the polygon only when nothing else is feasible,
      // and by the least it can
      const int sg = n - 1;
      qp_.A.block(ncop + nplace, sg, nterm, 1).setConstant(-1.0);
      qp_.lb[sg] = 0.0;
      qp_.Q(sg, sg) = kSoftQuadratic;
      qp_.p[sg] = kSoftLinear;
    }
  }

  // swing-foot reach (36), and the frozen landing point just before touch-down
  if (in.swing_lands_as_step1 && m >= 1) {
    if (frozen) {
      qp_.lb[fxo] = qp_.ub[fxo] = in.swing_target.x();
      qp_.lb[fyo] = qp_.ub[fyo] = in.swing_target.y();
    } else {
      const Eigen::Vector2d reach = swingReach(p_, in.time_to_touchdown);
      qp_.lb[fxo] = in.swing_pos.x() - reach.x();
      qp_.ub[fxo] = in.swing_pos.x() + reach.x();
      qp_.lb[fyo] = in.swing_pos.y() - reach.y();
      qp_.ub[fyo] = in.swing_pos.y() + reach.y();
    }
  }
}

void TranslationQp::prepare(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in) {
  build(pv, yaw, in, p_.terminal_dcm ? Terminal::Hard : Terminal::None);
  solver_.prepare(qp_);
}

void TranslationQp::solve(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in,
                          TranslationSolution& out) {
  build(pv, yaw, in, p_.terminal_dcm ? Terminal::Hard : Terminal::None);
  const int N = m_.N, m = pv.steps();
  const int nterm = qp_.mA() - 4 * N - 5 * m;  // 4 with the terminal rows, else 0
  shiftActiveSet(pv, nterm);
  // the gait is periodic: the QP one period (two steps) ago had the same preview pattern, and
  // its final active set is the better guess where the shifted one is worst -- right after a
  // step, when a new footstep enters the horizon and the binding CoP edges move. It is taken
  // when that pattern is the same as now (and see below), else the shifted set
  const int period = 2 * p_.samplesPerStep();
  GaitMemory& ago = history_[static_cast<size_t>(pv.sample % period)];
  // Mid-step, a period-old set made for another reference (a command that changed since)
  // is a worse guess than the last QP's own set: that one already follows the new command.
  // At a step the last set names the old support's rows, and the periodic one is kept.
  const Eigen::Vector3d reference(in.vref.x(), in.vref.y(), yaw.trunk[N] - yaw.trunk[0]);
  const bool same_reference = (ago.reference - reference).cwiseAbs().maxCoeff() < kSameReference;
  const bool new_support = pv.state[0].step_number != prev_step_ || m != prev_m_;
  const bool periodic = ago.sample == pv.sample - period && ago.mA == qp_.mA() && ago.pattern == pattern_ &&
                        (same_reference || new_support);
  if (periodic) shifted_ = ago.active;
  solver_.solve(qp_, shifted_, res_);
  out.iterations = res_.iterations;
  out.relaxed = out.soft_terminal = out.no_terminal = out.unplaced_swing = false;
  out.loosened = out.terminal_excess = 0.0;
  if (res_.status != QpStatus::Optimal) relax(pv, yaw, in, nterm, out);
  out.status = res_.status;
  out.active = static_cast<int>(res_.active.size());
  warm_ = res_.active;
  if (res_.status == QpStatus::Optimal && !out.relaxed) {
    ago.sample = pv.sample;
    ago.mA = qp_.mA();
    ago.pattern = pattern_;
    ago.active = res_.active;
    ago.reference = reference;
  } else {
    ago.sample = -1;
  }
  prev_m_ = m;
  prev_mA_ = qp_.mA();
  prev_sample_ = pv.sample;
  prev_step_ = pv.state[0].step_number;
  if (res_.status != QpStatus::Optimal) return;
  out.jerk_x = res_.x[0];
  out.jerk_y = res_.x[N + m];
  out.steps.resize(m);
  for (int k = 0; k < m; ++k) {
    out.steps[k].x = res_.x[N + k];
    out.steps[k].y = res_.x[2 * N + m + k];
    out.steps[k].yaw = yaw.foot[static_cast<int>(pv.step_foot[k])][pv.step_begin[k]];
  }
}

void TranslationQp::shiftActiveSet(const Preview& pv, int nterm) {
  const int N = m_.N, m = pv.steps();
  // hot start: the last active set, CoP rows moved one sample earlier, placement rows one
  // footstep earlier when a step was taken in between
  pattern_.resize(N + 1);
  for (int j = 0; j <= N; ++j)
    pattern_[j] = 4 * pv.column[j] + 2 * static_cast<int>(pv.state[j].foot) + static_cast<int>(pv.state[j].phase);
  shifted_.clear();
  const int ds = static_cast<int>(pv.sample - prev_sample_);
  const int dk = static_cast<int>(pv.state[0].step_number - prev_step_);
  const int last = N - ds;  // where the last sample of the previous horizon is now
  const int prev_ncop = 4 * N;
  const int prev_rows = prev_ncop + 5 * prev_m_;
  for (int id : warm_) {
    int row = id / 2;
    const int side = id % 2;
    if (row < prev_ncop) {  // CoP rows: one sample earlier
      row -= 4 * ds;
      if (row < 0) continue;
    } else if (row < prev_rows) {  // placement rows: one footstep earlier after a step
      row -= prev_ncop + 5 * dk;
      if (row < 0 || row >= 5 * m) continue;
      row += 4 * N;
    } else if (row < prev_mA_) {  // terminal rows: the same edge of the new last polygon
      if (nterm == 0) continue;
      row += 4 * N + 5 * m - prev_rows;
    } else {
      continue;  // bounds are rebuilt every sample
    }
    shifted_.push_back(2 * row + side);
    // the samples that entered the horizon's end (last + 1 .. N) get the edges of the old end,
    // now sample `last`, while their support is the same (the CoP stays on its edge as the step
    // goes on)
    if (row >= 4 * (last - 1) && row < 4 * last)
      for (int j = last + 1; j <= N; ++j)
        if (pattern_[j] == pattern_[last]) shifted_.push_back(2 * (row + 4 * (j - last)) + side);
  }
}

// Infeasible: the plan sat on the edge of what is feasible and the measured feet moved it
// past (a fraction of a millimetre can do it when a speed saturates). The constraints give
// way by the least that restores feasibility, so the new plan stays next to the last one:
// every row a little, up to 8 mm (only the bounds change: every row is one-sided, lA =
// -inf). When that is not enough the state has left what the capturability rows (ours,
// not the paper's) can hold -- a command changed faster than the feet can follow: they
// become soft, at an exact penalty, so the DCM ends outside the last polygon by the least
// amount any plan can achieve while the CoP rows hold. Without the penalty the CoM would
// run ahead of the feet just beyond the horizon and never come back.
void TranslationQp::relax(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in, int nterm,
                         TranslationSolution& out) {
  const auto retry = [&](double loosen) {
    qp_.uA = uA0_;
    qp_.uA.array() += loosen;
    solver_.solve(qp_, shifted_, res_);
    out.iterations += res_.iterations;
    out.relaxed = true;
    out.loosened = loosen;
    return res_.status == QpStatus::Optimal;
  };
  uA0_ = qp_.uA;
  bool ok = false;
  for (int k = 0; k < 5 && !ok; ++k) ok = retry(0.0005 * (1 << k));  // 0.5 to 8 mm
  if (!ok && nterm > 0) {
    build(pv, yaw, in, Terminal::Soft);
    out.soft_terminal = true;
    uA0_ = qp_.uA;
    ok = retry(0.0);
    if (!ok) ok = retry(0.008);
    if (ok) out.terminal_excess = res_.x[qp_.n() - 1];
  }
  if (!ok && nterm > 0) {
    // the soft rows' slack grows with the DCM's divergence over the horizon (metres after a
    // push) until the solver cannot tell it from rounding: the CoP rows alone are always
    // feasible (any CoP path has its jerks, eq. 8), and the placement rows are unless the swing
    // foot's reach misses its polygon (below), so the plan is made without them
    const int keep = 2 * (4 * m_.N + 5 * pv.steps());
    shifted_.erase(std::remove_if(shifted_.begin(), shifted_.end(), [&](int id) { return id >= keep; }),
                   shifted_.end());
    build(pv, yaw, in, Terminal::None);
    out.soft_terminal = false;
    out.no_terminal = true;
    out.terminal_excess = 0.0;
    uA0_ = qp_.uA;
    ok = retry(0.0);
    if (!ok) ok = retry(0.008);
  }
  if (!ok && in.swing_lands_as_step1 && pv.steps() >= 1) {
    // the swing foot can reach no point of its placement polygon in the time left (the stance
    // sole was measured elsewhere, or the robot is falling): it lands within its reach, and
    // the polygon gives way for that footstep alone
    for (int r = 4 * m_.N; r < 4 * m_.N + 5; ++r) uA0_[r] = std::numeric_limits<double>::infinity();
    out.unplaced_swing = true;
    ok = retry(0.0);
    if (!ok) ok = retry(0.008);
  }
}

}  // namespace walker
