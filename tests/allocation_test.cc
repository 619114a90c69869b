// No allocation per tick in the control loop, once it has warmed up: the walker, and the
// robot's side of the tick (IK, feed-forward torques, Bullet step and sensors).
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"
#include "physics/humanoid.h"
#include "sim/simulation.h"
#include "walker/robot/ik.h"
#include "walker/mpc/pattern_generator.h"
#include "walker/robot/static_torques.h"

// Every heap allocation goes through malloc (operator new and Eigen's aligned_malloc alike);
// count them with glibc's own entry points underneath.
namespace {
std::atomic<long> g_allocations{0};
}
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  ++g_allocations;
  return __libc_calloc(a, b);
}

namespace walker {
namespace {

TEST(Allocation, InterpolationTicksNeverAllocate) {
  PatternGenerator pg{WalkerParams{}};
  pg.setCommand({0.25, 0.0, -0.1});
  for (int n = 0; n < 3000; ++n) pg.tick();
  long between = 0;
  for (int n = 3000; n < 6000; ++n) {
    const long before = g_allocations;
    pg.tick();
    if (n % 100 != 0) between += g_allocations - before;
  }
  EXPECT_EQ(between, 0);
}

TEST(Allocation, MpcSamplesInSteadyWalking) {
  PatternGenerator pg{WalkerParams{}};
  pg.setCommand({0.25, 0.0, -0.1});
  // warm-up: the QP solver caches the factorisation of each Hessian it meets (the last new one
  // of this walk comes at 3.5 s)
  for (int n = 0; n < 4000; ++n) pg.tick();
  const long before = g_allocations;
  for (int n = 4000; n < 7000; ++n) pg.tick();
  const long total = g_allocations - before;  // over 30 samples
  RecordProperty("allocations_in_30_mpc_samples", static_cast<int>(total));
  EXPECT_EQ(total, 0);
}

TEST(Allocation, TheRobotsSideOfATickNeverAllocates) {
  // The tick of walksim run after the walker's: IK on a moving CoM target, the static torques
  // of the ground reaction, the servo targets, one Bullet step with its sensors. Bullet grows
  // its contact pools during the first second (twice, here); after that, nothing.
  const walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  const auto feet = r.footLinks();
  const auto soles = r.soleCenters();
  WholeBodyIk ik(r.model, r.trunk_index, feet.data(), soles.data());
  StaticTorques statics(r.model, walker::kStandardGravity);
  RobotData d(r.model);
  physics::Humanoid h(r.model, feet.data(), r.physics, r.half_sitting_base, r.half_sitting);
  forwardKinematics(r.model, r.half_sitting_base, r.half_sitting, d);
  IkTargets t;
  t.com = centerOfMass(r.model, d);
  t.trunk = d.pose[r.trunk_index].linear();
  for (int f = 0; f < 2; ++f) t.sole[f] = r.sole(f, d).pose;
  const Eigen::Vector3d com0 = t.com;
  Eigen::Isometry3d base = r.half_sitting_base;
  Eigen::VectorXd q = r.half_sitting, q_prev = q, dq(r.model.nq());
  const bool both[2] = {true, true};
  long during = 0;
  for (int n = 0; n < 4000; ++n) {
    const long before = g_allocations;
    t.com = com0 + Eigen::Vector3d(0.0, 0.03 * std::sin(n * 0.004), 0.0);  // swaying over the feet
    ik.solve(t, base, q);
    dq = (q - q_prev) / 0.001;
    q_prev = q;
    forwardKinematics(r.model, base, q, d);
    SoleOnGround s[2] = {r.sole(0, d), r.sole(1, d)};
    ContactForce c[2];
    const int nc = groundReaction(r.model.mass(), walker::kStandardGravity, Eigen::Vector3d::Zero(), t.com.head<2>(), s, both, c);
    h.setTargets(q, dq, statics.compute(d, c, nc));
    h.step();
    if (n >= 1000) during += g_allocations - before;
  }
  EXPECT_EQ(during, 0);
}

TEST(Allocation, TheWholeLoopNeverAllocates) {
  // walksim run's tick as a front end steps it: the walker, the controller (stabiliser, IK,
  // feed-forward torques, foot feedback) and the robot (Bullet step, measurement), walking.
  // Warm-up: Bullet's contact pools grow in the first second, and the QP solver caches the
  // factorisation of each Hessian it meets until, at 2 s, it has met them all.
  const walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  WalkerParams p;
  walksim::adaptToRobot(r, p, {});
  walksim::Simulation sim(&r, p);
  long during = 0;
  for (int n = 0; n < 5000; ++n) {
    const VelocityCommand cmd{n < 300 ? 0.0 : 0.2, 0.0, n < 3000 ? 0.0 : 0.1};  // then turning
    const long before = g_allocations;
    sim.step(cmd);
    if (n >= 2000) during += g_allocations - before;
  }
  ASSERT_FALSE(sim.fallen());
  EXPECT_EQ(during, 0);
}

}  // namespace
}  // namespace walker
