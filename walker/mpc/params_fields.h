#pragma once
// The parameters by name, once: the config loader and run.json both walk this list.
#include "walker/mpc/params.h"

namespace walker {

// f(name, double&) for real fields, f(name, int&) for integers; the foot and the polygon
// vertices are handled by the callers.
template <class P, class F>
void forEachParam(P& p, F&& f) {
  f("control_dt", p.control_dt);
  f("T", p.T);
  f("N", p.N);
  f("step_period", p.step_period);
  f("double_support", p.double_support);
  f("ds_to_ss_delay", p.ds_to_ss_delay);
  f("sl", p.sl);
  f("com_height", p.com_height);
  f("g", p.g);
  f("alpha", p.alpha);
  f("beta", p.beta);
  f("gamma", p.gamma);
  f("gamma_double", p.gamma_double);
  f("epsilon", p.epsilon);
  f("com_centring", p.com_centring);
  f("alpha_yaw", p.alpha_yaw);
  f("beta_yaw", p.beta_yaw);
  f("gamma_yaw", p.gamma_yaw);
  f("epsilon_yaw", p.epsilon_yaw);
  f("feet_angle_max", p.feet_angle_max);
  f("foot_trunk_angle_out", p.foot_trunk_angle_out);
  f("foot_trunk_angle_in", p.foot_trunk_angle_in);
  f("foot_trunk_rate_max", p.foot_trunk_rate_max);
  f("foot_trunk_acc_max", p.foot_trunk_acc_max);
  f("foot_length", p.foot_length);
  f("foot_width", p.foot_width);
  f("cop_margin", p.cop_margin);
  f("feet_distance", p.feet_distance);
  f("swing_height", p.swing_height);
  f("swing_freeze", p.swing_freeze);
  f("swing_vmax_x", p.swing_vmax_x);
  f("swing_vmax_y", p.swing_vmax_y);
  f("qp_max_iter", p.qp_max_iter);
  f("terminal_dcm", p.terminal_dcm);
  f("ref_accel", p.ref_accel);
  f("ref_yaw_accel", p.ref_yaw_accel);
  f("mean_velocity_gain", p.mean_velocity_gain);
  f("mean_velocity_gain_y", p.mean_velocity_gain_y);
  f("mean_velocity_correction_max", p.mean_velocity_correction_max);
  f("com_feedback_band", p.com_feedback_band);
  f("early_touchdown", p.early_touchdown);
  f("early_touchdown_margin", p.early_touchdown_margin);
  f("early_touchdown_dcm_error", p.early_touchdown_dcm_error);
  f("early_touchdown_after", p.early_touchdown_after);
  f("early_touchdown_lead", p.early_touchdown_lead);
  f("late_liftoff", p.late_liftoff);
  f("late_liftoff_margin", p.late_liftoff_margin);
  f("late_liftoff_hold", p.late_liftoff_hold);
}

}  // namespace walker
