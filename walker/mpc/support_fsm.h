#pragma once
// Paper §VI, Fig. 2: the finite-state machine that decides the succession of support phases.
// It is evaluated at MPC sample instants only: for the present sample, and again for each of
// the N previewed samples under the assumption that the present reference stays constant.
//
// A step lasts `step_period` (single support on the stance foot, then `double_support` with
// both feet down after the swing foot lands). Standing is a double support of unlimited
// length; when a reference arrives it ends `ds_to_ss_delay` later. Once the references
// vanish, `sl` more steps are made and the last swing foot lands beside the stance foot:
// the robot stops in double support with its feet side by side. A reference that comes back
// only once that last step has landed restarts the walk as from standing (ds_to_ss_delay of
// double support first).
#include <cstdint>
#include <limits>

#include "walker/mpc/params.h"
#include "walker/mpc/types.h"

namespace walker {

enum class SupportPhase : int { Double = 0, Single = 1 };

struct SupportState {
  SupportPhase phase = SupportPhase::Double;
  // Single support: the stance foot. Double support: the foot that stays down when walking
  // starts (the other foot stands beside it).
  Foot foot = Foot::Left;
  int64_t start = 0;                                        // sample at which this phase began
  int64_t end = std::numeric_limits<int64_t>::max();        // sample at which it may change
  // single support: the sample at which the swing foot lands (the double support from there to
  // end; a step that adapts its timing moves one or both)
  int64_t touch = std::numeric_limits<int64_t>::max();
  int steps_left = 0;                                       // steps still to make before stopping
  int64_t step_number = 0;                                  // foot switches so far (footsteps made)
  // a reference came back while the last step of a stop was in the air: it walks on
  bool resumed = false;
  // standing: a double support of unlimited length (no reference has come, or the robot stopped)
  bool standing() const { return phase == SupportPhase::Double && end == std::numeric_limits<int64_t>::max(); }
};

class SupportFsm {
 public:
  explicit SupportFsm(const WalkerParams& p)
      : step_(p.samplesPerStep()), ds_(p.dsSamples()), ds_ss_(p.dsToSsSamples()), sl_(p.sl) {}

  // The state at sample s, given the state before s and whether a reference is given.
  void advance(SupportState& st, int64_t s, bool reference) const;

  // Whether `f` is in the air during the interval [s, s+1) that starts in state st.
  bool swinging(const SupportState& st, int64_t s, Foot f) const {
    return st.phase == SupportPhase::Single && st.foot != f && s < st.touch;
  }
  // Whether st's double support was made longer than a step's (a lift-off held down).
  bool heldDown(const SupportState& st) const {
    return st.phase == SupportPhase::Single && st.end - st.touch > ds_;
  }
  int samplesPerStep() const { return step_; }
  int swingSamples() const { return step_ - ds_; }

 private:
  int step_, ds_, ds_ss_, sl_;
};

}  // namespace walker
