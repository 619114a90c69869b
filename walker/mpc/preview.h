#pragma once
// The support phase previewed for the present sample (j = 0) and the N samples ahead
// (paper §VI): which foot supports at t_{i+j}, which footstep that is (the column of V / V-bar
// in eq. 13-14), and when each previewed footstep begins.
#include <vector>

#include "walker/mpc/support_fsm.h"

namespace walker {

struct Preview {
  int64_t sample = 0;               // i, the present sample
  std::vector<SupportState> state;  // N+1 entries, state[j] at t_{i+j}
  std::vector<int> column;          // 0: the present support foot f_i; k >= 1: footstep k of F-bar
  std::vector<Foot> step_foot;      // the foot of footstep k (index k-1)
  std::vector<int> step_begin;      // j at which footstep k becomes the support (index k-1)
  int steps() const { return static_cast<int>(step_foot.size()); }

  void build(const SupportFsm& fsm, const SupportState& now, int64_t i, int N, bool reference) {
    sample = i;
    state.resize(N + 1);
    column.resize(N + 1);
    step_foot.clear();
    step_begin.clear();
    state[0] = now;
    column[0] = 0;
    for (int j = 1; j <= N; ++j) {
      state[j] = state[j - 1];
      fsm.advance(state[j], i + j, reference);
      column[j] = static_cast<int>(state[j].step_number - now.step_number);
      if (column[j] != column[j - 1]) {
        step_foot.push_back(state[j].foot);
        step_begin.push_back(j);
      }
    }
  }
};

}  // namespace walker
