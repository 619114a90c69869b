// Paper §VI, Fig. 2: the sequences of support phases.
#include "walker/mpc/support_fsm.h"

#include <gtest/gtest.h>

#include "walker/mpc/preview.h"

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

// The last step of a stop: the reference removed, sl steps made; returns the sample at which
// its swing foot lands (the last sample before it is single support in the air).
int64_t toTheLastStepOfAStop(FsmRun& r) {
  r.to(20, true);
  r.to(r.s.end + 1, false);
  while (r.s.steps_left > 0) r.to(r.s.end + 1, false);
  EXPECT_EQ(r.s.phase, SupportPhase::Single);
  return r.s.start + r.fsm.swingSamples();
}

TEST(SupportFsm, AReferenceBackAfterTheLastStepOfAStopLandedRestartsAsFromStanding) {
  // from the landing to the end of the step the CoM is on its way to the feet's middle: the
  // walk restarts with ds_to_ss_delay of double support, the stance foot of the stop staying down
  for (int after = 0; after <= 1; ++after) {
    FsmRun r;
    const int64_t landing = toTheLastStepOfAStop(r);
    const Foot stance = r.s.foot;
    r.to(landing + after, false);
    const int64_t back = r.i;
    r.to(back + 1, true);
    EXPECT_EQ(r.s.phase, SupportPhase::Double) << after;
    EXPECT_EQ(r.s.end, back + r.p.dsToSsSamples()) << after;
    r.to(back + r.p.dsToSsSamples(), true);
    EXPECT_EQ(r.s.phase, SupportPhase::Double) << after;
    r.to(back + r.p.dsToSsSamples() + 1, true);
    EXPECT_EQ(r.s.phase, SupportPhase::Single) << after;
    EXPECT_EQ(r.s.foot, stance) << after;
    EXPECT_EQ(r.s.steps_left, r.p.sl) << after;
  }
}

TEST(SupportFsm, AReferenceBackWhileTheLastStepOfAStopIsInTheAirWalksOn) {
  FsmRun r;
  const int64_t landing = toTheLastStepOfAStop(r);
  const Foot stance = r.s.foot;
  const int64_t end = r.s.end;
  r.to(landing - 1, false);
  r.to(end + 1, true);  // back one sample before the landing, and held: the next step follows at once
  EXPECT_EQ(r.s.phase, SupportPhase::Single);
  EXPECT_EQ(r.s.start, end);
  EXPECT_NE(r.s.foot, stance);
  EXPECT_EQ(r.s.steps_left, r.p.sl);
}

TEST(SupportFsm, AReferenceGoneWithinTheStartsDoubleSupportStandsAndItsDelayCountsAfresh) {
  FsmRun r;
  r.to(10, false);
  r.to(12, true);   // the start's double support would end at 14
  r.to(13, false);  // gone at 12: standing again
  EXPECT_TRUE(r.s.standing());
  r.to(20, true);  // back at 13: the whole delay from there, not the old end
  EXPECT_EQ(r.s.phase, SupportPhase::Single);
  EXPECT_EQ(r.s.start, 13 + r.p.dsToSsSamples());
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
