#include <cmath>
#include <stdexcept>
#include <string>

#include "walker/mpc/params.h"

namespace walker {
namespace {

void require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw ParamError(field, expected);
}
bool multiple(double a, double b) { return std::abs(a / b - std::round(a / b)) < 1e-9; }

}  // namespace

void validate(const WalkerParams& p) {
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(p.control_dt) && p.control_dt > 0, "control_dt", "a positive number of seconds");
  require(finite(p.T) && p.T > 0 && multiple(p.T, p.control_dt), "T", "a positive multiple of control_dt");
  require(p.N >= 1 && p.N <= 400, "N", "an integer in [1, 400]");
  require(finite(p.step_period) && p.step_period > 0 && multiple(p.step_period, p.T), "step_period",
          "a positive multiple of T");
  require(finite(p.double_support) && p.double_support >= 0 && multiple(p.double_support, p.T) &&
              p.double_support < p.step_period,
          "double_support", "a multiple of T in [0, step_period)");
  require(p.N >= p.samplesPerStep(), "N", "at least one step of samples (step_period / T)");
  require(finite(p.ds_to_ss_delay) && p.ds_to_ss_delay >= 0 && multiple(p.ds_to_ss_delay, p.T),
          "ds_to_ss_delay", "a non-negative multiple of T");
  require(p.sl >= 0 && p.sl <= 100, "sl", "an integer in [0, 100]");
  require(finite(p.com_height) && p.com_height > 0, "com_height", "a positive height in metres");
  require(finite(p.g) && p.g > 0, "g", "a positive acceleration");
  for (auto [v, n] : {std::pair{p.alpha, "alpha"}, {p.beta, "beta"}, {p.gamma, "gamma"}, {p.gamma_double, "gamma_double"}, {p.com_centring, "com_centring"}, {p.alpha_yaw, "alpha_yaw"},
                      {p.beta_yaw, "beta_yaw"}, {p.gamma_yaw, "gamma_yaw"}})
    require(finite(v) && v >= 0, n, "a non-negative weight");
  require(finite(p.epsilon) && p.epsilon > 0, "epsilon", "a positive weight (it keeps the QP strictly convex)");
  require(finite(p.epsilon_yaw) && p.epsilon_yaw > 0, "epsilon_yaw", "a positive weight");
  for (auto [v, n] : {std::pair{p.feet_angle_max, "feet_angle_max"}, {p.foot_trunk_angle_out, "foot_trunk_angle_out"},
                      {p.foot_trunk_angle_in, "foot_trunk_angle_in"}, {p.foot_trunk_rate_max, "foot_trunk_rate_max"},
                      {p.foot_trunk_acc_max, "foot_trunk_acc_max"}, {p.swing_vmax_x, "swing_vmax_x"},
                      {p.swing_vmax_y, "swing_vmax_y"}, {p.foot_length, "foot_length"}, {p.foot_width, "foot_width"},
                      {p.feet_distance, "feet_distance"}})
    require(finite(v) && v > 0, n, "a positive number");
  require(finite(p.cop_margin) && p.cop_margin >= 0 && 2 * p.cop_margin < std::min(p.foot_length, p.foot_width),
          "cop_margin", "a margin in [0, half the sole's smaller side)");
  require(finite(p.swing_height) && p.swing_height >= 0, "swing_height", "a non-negative height");
  require(finite(p.swing_freeze) && p.swing_freeze >= 0, "swing_freeze", "a non-negative duration");
  require(p.placement_x.allFinite() && p.placement_y.allFinite(), "placement_x/placement_y", "finite vertices");
  require(finite(p.ref_accel) && p.ref_accel >= 0, "ref_accel", "a non-negative acceleration [m/s^2] (0: none)");
  require(finite(p.ref_yaw_accel) && p.ref_yaw_accel >= 0, "ref_yaw_accel", "a non-negative acceleration [rad/s^2] (0: none)");
  for (const auto& [v, n] : {std::pair{p.mean_velocity_gain, "mean_velocity_gain"}, {p.mean_velocity_gain_y, "mean_velocity_gain_y"}})
    require(finite(v) && v >= 0 && v * p.T <= 0.5, n, "a non-negative gain [1/s] (0: off), at most 0.5 / T (the loop is stable well below)");
  require(finite(p.mean_velocity_correction_max) && p.mean_velocity_correction_max >= 0, "mean_velocity_correction_max",
          "a non-negative speed [m/s]");
  require(finite(p.com_feedback_band) && p.com_feedback_band >= 0, "com_feedback_band", "a non-negative distance [m]");
  for (const auto& [v, n] : {std::pair{p.early_touchdown_margin, "early_touchdown_margin"},
                             {p.early_touchdown_dcm_error, "early_touchdown_dcm_error"},
                             {p.early_touchdown_after, "early_touchdown_after"},
                             {p.late_liftoff_margin, "late_liftoff_margin"}})
    require(finite(v) && v >= 0, n, "a non-negative number");
  require(finite(p.early_touchdown_lead) && p.early_touchdown_lead > 0 && multiple(p.early_touchdown_lead, p.T),
          "early_touchdown_lead", "a positive multiple of T [s]");
  require(finite(p.late_liftoff_hold) && p.late_liftoff_hold > 0 && multiple(p.late_liftoff_hold, p.T),
          "late_liftoff_hold", "a positive multiple of T [s]");
  require(p.qp_max_iter >= 1, "qp_max_iter", "a positive integer");
}

}  // namespace walker
