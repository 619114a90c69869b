#pragma once
// The DCM stabiliser's gains (walker/control/dcm_stabilizer.h): they suit a robot and its
// servo, so its description holds them.
namespace walker {

struct DcmStabilizerParams {
  bool enabled = true;           // whether a run builds one
  double gain = 0.6;             // CoM target offset per metre of DCM error [-]
  double velocity_filter = 0.01; // time constant of the low-pass on the measured CoM velocity [s]
  double max_offset = 0.05;      // the offset's norm is clamped here [m]
  // the vertical strategy (dcm_stabilizer.h): the CoM target rises by lift_gain per metre of DCM
  // error beyond lift_deadband, up to max_lift (0: never), through a low-pass of lift_time
  double lift_gain = 0.2;        // [-]
  double lift_deadband = 0.03;   // [m]
  double max_lift = 0.0;         // [m]
  double lift_time = 0.05;       // [s]
};

}  // namespace walker
