#include "walker/mpc/support_fsm.h"

namespace walker {

void SupportFsm::advance(SupportState& st, int64_t s, bool reference) const {
  // a reference arriving while standing ends the double support ds_to_ss_delay later
  if (reference && st.phase == SupportPhase::Double && st.end - s > ds_ss_) st.end = s + ds_ss_;
  // without a reference a double support stands, and the delay counts afresh from the next one
  // (a reference gone before the old end: the plans without it brought the CoM back between the
  // feet, and lifting a foot then would have to throw it onto the other within a sample)
  if (!reference && st.phase == SupportPhase::Double) st.end = std::numeric_limits<int64_t>::max();
  if (reference && st.phase == SupportPhase::Single && st.steps_left == 0 && !st.resumed) {
    if (s < st.touch) {
      st.resumed = true;  // the swing foot is still in the air: the QP re-aims it and the walk goes on
    } else {
      // The last step of a stop has landed beside the stance foot and the CoM is on its way to
      // their middle: walking on at once would have to throw it onto one foot within a sample,
      // which no plan can (the terminal rows of the translation QP are infeasible). The walk
      // restarts as from standing.
      st.phase = SupportPhase::Double;
      st.start = s;
      st.end = s + ds_ss_;
      return;
    }
  }
  if (s < st.end) return;
  if (st.phase == SupportPhase::Single && !reference && st.steps_left == 0) {
    // SS -> DS: the last swing foot has landed beside the stance foot
    st.phase = SupportPhase::Double;
    st.start = s;
    st.end = std::numeric_limits<int64_t>::max();
  } else if (st.phase == SupportPhase::Double) {
    // DS -> SS (with a reference: without one the double support has no end): the foot
    // beside the stance foot lifts
    st.phase = SupportPhase::Single;
    st.start = s;
    st.end = s + step_;
    st.touch = st.end - ds_;
    st.steps_left = sl_;
    st.resumed = false;
  } else {
    // SS -> SS: the swing foot has landed and becomes the stance foot
    st.foot = other(st.foot);
    st.start = s;
    st.end = s + step_;
    st.touch = st.end - ds_;
    st.steps_left = reference ? sl_ : st.steps_left - 1;
    st.resumed = false;
    ++st.step_number;
  }
}

}  // namespace walker
