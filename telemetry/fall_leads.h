#pragma once
// What a run saw in the second before a fall, so that its message gives a user a lead: the
// stance sole off the ground, a leg joint at its limit, the measured CoP at the stance sole's
// edge, the trunk tipping. Watched on every physics tick; each lead is the latest stretch of
// ticks on which it held, reported when that stretch reached into the last second.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"

namespace telemetry {

class FallLeads {
 public:
  static constexpr double kWindow = 1.0;       // the second before the fall [s]
  static constexpr double kSoleUp = 0.005;     // a stance sole's centre this high is off the ground [m]
  static constexpr double kJointMargin = 0.01; // this near a limit is at it [rad]
  static constexpr double kCopEdge = 0.005;    // the CoP this near the sole's edge is at it [m]
  static constexpr double kTrunkTilt = 0.2;    // trunk roll or pitch [rad]

  void watch(const walksim::Simulation& sim);
  // The leads of a fall at `fall` [s], earliest first: {"t": onset, "what": ...}.
  nlohmann::json leads(double fall) const;
  // The same in words, for the run's message ("" when none).
  static std::string words(const nlohmann::json& leads);

 private:
  struct Lead {
    std::string what;              // named the first time it holds
    double since = -1, last = -1;  // the latest stretch on which it held
  };
  // Lead `id` holds at t; `name` makes its words (called once).
  template <class Name>
  void held(size_t id, double t, const Name& name) {
    Lead& l = leads_[id];
    if (l.what.empty()) l.what = name();
    if (!(t - l.last <= 1.5e-3)) l.since = t;  // a new stretch
    l.last = t;
  }
  // ids: the stance soles off the ground (2), the CoP at an edge (2 soles x 3 edges), each
  // joint's lower and upper limit, the trunk's tilt
  std::vector<Lead> leads_;
};

}  // namespace telemetry
