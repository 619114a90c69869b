#pragma once
// Paper §III-A, eq. (15)-(21): the translation QP over u = (jerk_x, F-bar_x, jerk_y, F-bar_y)
// (18), with the CoP constraints (26) of §III-B, the foot-placement polygon (34)-(35) and
// the swing-foot reach (36) of §V. Foot and trunk yaws come from the orientation preview.
#include <vector>

#include <Eigen/Core>

#include "walker/mpc/cop_constraints.h"
#include "walker/mpc/foot_placement.h"
#include "walker/mpc/jerk_integration.h"
#include "walker/mpc/orientation_preview.h"
#include "walker/mpc/params.h"
#include "walker/mpc/preview.h"
#include "walker/mpc/qp_solver.h"

namespace walker {

struct TranslationInput {
  Eigen::Vector3d cx, cy;          // CoM (position, velocity, acceleration) at t_i, eq. (6)
  FootPose support;                // f_i: the present support foot (column 0 of V)
  bool swing_lands_as_step1 = false;  // the foot now in the air lands as footstep 1
  Eigen::Vector2d swing_pos{0, 0};    // its position now, eq. (36)
  Eigen::Vector2d swing_target{0, 0}; // where it is aimed now
  double time_to_touchdown = 0.0;
  Eigen::Vector2d vref{0, 0};      // (vx, vy) in the trunk frame
  bool stopping = false;           // every reference is zero: the walk ends, or the robot stands
  // a lift-off held down (PatternGenerator::liftLateIfPushed): from the swing's landing to the
  // end of the present support the CoP may lie between both soles, in this polygon (the stance
  // foot's frame), centred on `held_centre`; null otherwise
  const ConvexPolygon* held = nullptr;
  Eigen::Vector2d held_centre{0, 0};
};

struct TranslationSolution {
  double jerk_x = 0.0, jerk_y = 0.0;  // on [t_i, t_{i+1})
  std::vector<FootPose> steps;        // previewed footsteps F-bar, with their yaws
  QpStatus status = QpStatus::Optimal;
  int iterations = 0;
  int active = 0;
  // The constraints gave way, the least that made the QP feasible: every row loosened by
  // `loosened` (m), and when that was not enough the terminal capturability rows made soft:
  // the DCM at the horizon's end lies `terminal_excess` (m) outside its polygon; and when even
  // that failed (a push far beyond capture) the terminal rows dropped (no_terminal); last, the
  // swing foot's placement rows dropped, its landing kept within its reach (unplaced_swing).
  bool relaxed = false, soft_terminal = false, no_terminal = false, unplaced_swing = false;
  double loosened = 0.0, terminal_excess = 0.0;
};

class TranslationQp {
 public:
  TranslationQp(const WalkerParams& p, const JerkIntegration& m, const CopPolygons& cop,
                const FootPlacement& place);

  void solve(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in,
             TranslationSolution& out);
  // Builds the QP of this preview and caches its factor (QpSolver::prepare), solving nothing
  // and leaving the hot start's memory as it is. The factor depends on the support pattern,
  // whether the landing is frozen and whether the walk stops -- not on the state, the yaws or
  // the command.
  void prepare(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in);

  const QpProblem& problem() const { return qp_; }
  const QpResult& result() const { return res_; }
  // the active set the last solve was hot-started from (the one before it, carried over)
  const std::vector<int>& guess() const { return shifted_; }
  const QpSolver::Stats& solverStats() const { return solver_.stats(); }
  int nJerk() const { return m_.N; }

 private:
  // The capturability rows at the horizon's end: as constraints, at an exact penalty, or none.
  enum class Terminal { Hard, Soft, None };
  static constexpr double kSoftLinear = 1e4, kSoftQuadratic = 1e6;  // per metre outside
  static constexpr double kLeastFootstepWeight = 1e-6;
  // references (m/s, and rad of trunk turn over the horizon) this close are the same command
  static constexpr double kSameReference = 0.01;
  void build(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in, Terminal terminal);
  // the hot start: the last active set moved to this sample's rows, into shifted_
  void shiftActiveSet(const Preview& pv, int nterm);
  // an infeasible QP solved again with its rows loosened, then its terminal rows soft
  void relax(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in, int nterm,
             TranslationSolution& out);
  // build()'s parts: the references, the Hessian (19)-(20), the linear term (21), the rows
  void references(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in);
  void hessian(const Preview& pv);
  void linearTerm(const Preview& pv, const TranslationInput& in);
  void constraints(const Preview& pv, const OrientationPlan& yaw, const TranslationInput& in, Terminal terminal);
  static bool heldSample(const Preview& pv, const TranslationInput& in, int j);
  void supportRows(int row0, int basis, const ConvexPolygon& poly, double yaw,
                   const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& u, double px0, double py0,
                   int col, const TranslationInput& in);

  const WalkerParams& p_;
  const JerkIntegration& m_;
  const CopPolygons& cop_;
  const FootPlacement& place_;
  Eigen::MatrixXd Ep_;   // eq. (16) rows
  Eigen::VectorXd e0_;
  Eigen::MatrixXd Hjj_;  // alpha Uv'Uv + beta Up'E'EUp + gamma Uz'Uz + eps I, eq. (20)
  Eigen::MatrixXd EpUp_;
  Eigen::VectorXd gamma_;  // CoP-centring weight per sample
  Eigen::MatrixXd UzG_;    // diag(gamma) Uz
  Eigen::VectorXd delta_;  // CoM-centring weight per sample
  Eigen::MatrixXd UpD_;    // diag(delta) Up
  bool centring_ = false;  // some delta > 0 (a stop's double support in the horizon)
  Eigen::VectorXd t1_, t2_, t3_;  // workspace
  Eigen::RowVectorXd xiRow_;
  Eigen::VectorXd uA0_;  // the bounds as built, while the constraints give way
  Eigen::VectorXd refx_, refy_, fx_, fy_, gx_, gy_, zx_, zy_, rx_, ry_, mx_, my_;
  QpProblem qp_;
  QpSolver solver_;
  QpResult res_;
  std::vector<int> warm_, shifted_;
  struct GaitMemory {  // the final active set of a QP, with the preview pattern it had
    int64_t sample = -1;
    int mA = 0;
    std::vector<int> pattern, active;
    Eigen::Vector3d reference{0, 0, 0};  // vref, and the trunk's turn over the horizon
  };
  std::vector<GaitMemory> history_;  // one per sample of a gait period, by sample mod period
  std::vector<int> pattern_;
  int prev_m_ = 0, prev_mA_ = 0;
  int64_t prev_sample_ = -1, prev_step_ = 0;
};

}  // namespace walker
