// Paper §VI, Fig. 2: the sequences of support phases.
#include "walker/support_fsm.h"

#include <gtest/gtest.h>

#include "walker/preview.h"

namespace walker {
namespace {

struct FsmRun {
  WalkerParams p;
  SupportFsm fsm{p};
  SupportState s;
  int64_t i = 0;
  FsmRun() { s.foot = other(p.first_swing); }
  void to(int64_t until, bool ref) {
    for (; i < until; ++i) fsm.advance(s, i, ref);
  }
};

TEST(SupportFsm, StandsUntilAReferenceThenStartsWithTheRightFoot) {
  FsmRun r;
  r.to(50, false);
  EXPECT_EQ(r.s.phase, SupportPhase::Double);
  // a reference at sample 50: double support ends ds_to_ss_delay (4 samples) later
  r.to(54, true);
  EXPECT_EQ(r.s.phase, SupportPhase::Double);
  r.to(55, true);
  EXPECT_EQ(r.s.phase, SupportPhase::Single);
  EXPECT_EQ(r.s.foot, Foot::Left);  // left stance: the right foot swings first
  EXPECT_EQ(r.s.start, 54);
}

TEST(SupportFsm, WalkingAlternatesEveryStep) {
  FsmRun r;
  r.to(5, true);
  ASSERT_EQ(r.s.phase, SupportPhase::Single);
  Foot last = r.s.foot;
  for (int step = 0; step < 10; ++step) {
    const int64_t start = r.s.start;
    r.to(r.i + r.p.samplesPerStep(), true);
    EXPECT_EQ(r.s.phase, SupportPhase::Single);
    EXPECT_EQ(r.s.start, start + r.p.samplesPerStep());
    EXPECT_NE(r.s.foot, last);
    last = r.s.foot;
  }
}

TEST(SupportFsm, StopsInDoubleSupportAfterSlStepsAndRestarts) {
  for (int sl : {0, 1, 2, 3}) {
    FsmRun r;
    r.p.sl = sl;
    r.fsm = SupportFsm(r.p);
    r.to(4, true);
    r.to(20, true);  // walking, mid-step
    const int64_t steps_before = r.s.step_number;
    const int64_t step_end = r.s.end;
    r.to(step_end, false);  // reference removed within the step
    r.to(step_end + 1, false);
    // sl more steps, then double support
    int64_t i = r.i;
    r.to(i + sl * r.p.samplesPerStep(), false);
    EXPECT_EQ(r.s.phase, SupportPhase::Double) << "sl " << sl;
    EXPECT_EQ(r.s.step_number - steps_before, sl) << "sl " << sl;
    r.to(r.i + 30, false);
    EXPECT_EQ(r.s.phase, SupportPhase::Double);
    // restart: the stance foot of the stop stays down, the other one swings
    const Foot stance = r.s.foot;
    const int64_t t0 = r.i;
    r.to(t0 + r.p.dsToSsSamples() + 1, true);
    EXPECT_EQ(r.s.phase, SupportPhase::Single);
    EXPECT_EQ(r.s.foot, stance);
  }
}

TEST(SupportFsm, AReferenceThatComesAndGoesDoesNotStartWalking) {
  FsmRun r;
  r.to(10, false);
  r.to(12, true);   // a short reference, shorter than the delay
  r.to(30, false);  // gone again
  EXPECT_EQ(r.s.phase, SupportPhase::Double);
  r.to(31, true);  // and back: the delay counts again from now
  r.to(31 + r.p.dsToSsSamples() - 1, true);
  EXPECT_EQ(r.s.phase, SupportPhase::Double);
}

TEST(Preview, ColumnsAndStepsFollowTheFsm) {
  WalkerParams p;
  SupportFsm fsm(p);
  SupportState s;
  s.foot = Foot::Left;
  for (int64_t i = 0; i < 4; ++i) fsm.advance(s, i, true);
  Preview pv;
  for (int64_t i = 4; i < 40; ++i) {
    fsm.advance(s, i, true);
    pv.build(fsm, s, i, p.N, true);
    EXPECT_EQ(pv.steps(), 2);  // N = 16 samples with 8-sample steps always preview two footsteps
    for (int j = 1; j <= p.N; ++j) {
      EXPECT_GE(pv.column[j], pv.column[j - 1]);
      if (pv.column[j] > 0) {
        EXPECT_EQ(pv.state[j].foot, pv.step_foot[pv.column[j] - 1]);
      }
    }
  }
}

}  // namespace
}  // namespace walker
