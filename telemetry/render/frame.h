#pragma once
// What one video frame shows, whether it comes from the running simulation or from a finished
// run's files (trace.csv, footsteps.csv, timings.csv): the same values either way, so that a
// re-rendered run gives the live run's frames.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/tick_record.h"
#include "walker/mpc/types.h"

namespace telemetry {

using walksim::FrameFoot;
using walksim::FrameState;
using walksim::FrameStep;

// The past of the run that a frame draws: one entry per trace row so far.
struct FrameHistory {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> com, meas_com, cop, meas_cop;  // meas_*: empty, or parallel to t
  // Bounded whatever the run's length: past kMax points the older ones are thinned to every
  // second (the top view's path keeps its shape), the last kRecent (the CoP trail) kept whole.
  static constexpr size_t kMax = 20000, kRecent = 2000;
  void add(const FrameState& f) {
    t.push_back(f.t);
    com.push_back(f.com.head<2>());
    cop.push_back(f.cop);
    if (f.measured) {
      meas_com.push_back(f.meas_com.head<2>());
      meas_cop.push_back(f.meas_cop);
    }
    if (t.size() > kMax) thin();
  }

 private:
  template <class V>
  void thin(V& v, size_t older) {
    if (v.size() != t.size()) return;
    size_t w = 0;
    for (size_t r = 0; r < older; r += 2) v[w++] = v[r];
    for (size_t r = older; r < v.size(); ++r) v[w++] = v[r];
    v.resize(w);
  }
  void thin() {
    const size_t older = t.size() - kRecent;
    thin(com, older);
    thin(cop, older);
    thin(meas_com, older);
    thin(meas_cop, older);
    thin(t, older);  // last: the others compare their size with it
  }
};

}  // namespace telemetry
