#pragma once
// The DCM stabiliser's gains (walker/control/dcm_stabilizer.h): they suit a robot and its
// servo, so its description holds them.
namespace walker {

struct DcmStabilizerParams {
  bool enabled = true;           // whether a run builds one
  double gain = 0.6;             // CoM target offset per metre of DCM error [-]
  double velocity_filter = 0.01; // time constant of the low-pass on the measured CoM velocity [s]
  double max_offset = 0.05;      // the offset's norm is clamped here [m]
};

}  // namespace walker
