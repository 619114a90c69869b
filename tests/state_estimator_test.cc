// The state estimator (walker/control/state_estimator.h) against Bullet's truth, on the simulated
// sensors (sim/sensors.h): standing and walking, with the truth in the loop and with its own
// estimate in the loop, and with noisy, biased sensors; the sensors themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/sensors.h"
#include "sim/simulation.h"
#include "tests/sim_helpers.h"

namespace walksim {
namespace {

using walksim_test::humanoid;
using walksim_test::paramsFor;

struct Worst {
  double com = 0, vel = 0, tilt = 0;
  bool fell = false;
};

// Walks forward and turning for `seconds`, then stops; the worst errors of the estimate.
Worst walk(const RobotDescription& robot, StateSource state, double seconds) {
  SimulationOptions o;
  o.state = state;
  Simulation sim(&robot, paramsFor(&robot), o);
  Worst w;
  const int64_t ticks = std::llround(seconds / sim.params().control_dt);
  for (int64_t n = 0; n <= ticks && !sim.fallen(); ++n) {
    const double t = n * sim.params().control_dt;
    sim.step(t < 0.5 || t > seconds - 1.5 ? walker::VelocityCommand{} : walker::VelocityCommand{0.25, 0.05, 0.2});
    const StateEstimate& e = sim.estimate();
    const Measurement& m = sim.measured();
    w.com = std::max(w.com, (e.com - m.com).norm());
    w.vel = std::max(w.vel, (e.com_vel - m.com_vel).head<2>().norm());
    const Eigen::Vector3d up = e.base.linear().row(2), true_up = sim.robot()->humanoid().basePose().linear().row(2);
    w.tilt = std::max(w.tilt, std::acos(std::clamp(up.dot(true_up), -1.0, 1.0)));
  }
  w.fell = sim.fallen();
  return w;
}

TEST(StateEstimator, WalkingItFollowsTheTruthWithinACentimetreAndFiveCentimetresASecond) {
  const Worst w = walk(humanoid(), StateSource::Truth, 8.0);
  EXPECT_FALSE(w.fell);
  EXPECT_LT(w.com, 0.01);
  // the CoM filter on the soles' forces: without it (the kinematic velocity, low-passed) 2.2 cm/s
  EXPECT_LT(w.vel, 0.01);
  EXPECT_LT(w.tilt, 0.005);
  std::printf("worst error, truth in the loop: CoM %.4f m, velocity %.4f m/s, tilt %.5f rad\n", w.com, w.vel, w.tilt);
}

TEST(StateEstimator, ItsOwnEstimateInTheLoopWalksAndStaysOnTheTruth) {
  const Worst w = walk(humanoid(), StateSource::Estimated, 8.0);
  EXPECT_FALSE(w.fell);
  EXPECT_LT(w.com, 0.01);
  EXPECT_LT(w.vel, 0.01);
  std::printf("worst error, estimate in the loop: CoM %.4f m, velocity %.4f m/s, tilt %.5f rad\n", w.com, w.vel, w.tilt);
}

TEST(StateEstimator, NoisyAndBiasedSensorsMoveItByMillimetresNotCentimetres) {
  RobotDescription robot = humanoid();
  walker::ImuParams& imu = robot.sensors.imu;
  imu.gyro_noise = 0.002;                      // rad/s per sample
  imu.gyro_bias = {0.001, -0.001, 0.0005};     // a calibrated MEMS gyroscope's
  imu.accel_noise = 0.05;
  imu.accel_bias = {0.02, -0.02, 0.0};
  robot.sensors.encoder_noise = 1e-4;          // a 16-bit encoder's
  robot.sensors.force_noise = 2.0;             // a 6-axis F/T sensor's, per axis [N]
  const Worst w = walk(robot, StateSource::Truth, 8.0);
  EXPECT_FALSE(w.fell);
  EXPECT_LT(w.com, 0.02);
  EXPECT_LT(w.vel, 0.05);
  EXPECT_LT(w.tilt, 0.01);
  std::printf("worst error, noisy sensors: CoM %.4f m, velocity %.4f m/s, tilt %.5f rad\n", w.com, w.vel, w.tilt);
}

// 15 N s to the left on the trunk in mid-step, walking 0.2 m/s forward: the estimate's velocity
// error against the truth while pushed and for 0.1 s after, at that moment, and from then on; the
// CoM's velocity change by the push; the push the estimator measured over its second half (the
// first is the low-pass's rise), and the largest in the second before it (the contacts' chatter).
struct PushedWalk {
  bool fell = false;
  double during = 0, settled = 1, after = 0, change = 0, quiet = 0;
  Eigen::Vector3d felt{0, 0, 0};
};
const Eigen::Vector3d kPush(0, 150, 0);

PushedWalk pushedWalk(const RobotDescription& robot, StateSource state) {
  SimulationOptions o;
  o.state = state;
  Simulation sim(&robot, paramsFor(&robot), o);
  const double dt = sim.params().control_dt, push_at = 3.1, push_for = 0.1;
  PushedWalk w;
  Eigen::Vector3d before = Eigen::Vector3d::Zero();
  int felt_ticks = 0;
  for (int64_t n = 0; n <= 6000 && !sim.fallen(); ++n) {
    const double t = n * dt;
    if (n == std::llround(push_at / dt)) {
      sim.push(robot.trunk_index, kPush, push_for);
      before = sim.measured().com_vel;
    }
    sim.step(walker::VelocityCommand{0.2, 0, 0});
    const double e = (sim.estimate().com_vel - sim.measured().com_vel).head<2>().norm();
    if (t >= push_at && t < push_at + push_for + 0.1) w.during = std::max(w.during, e);
    if (std::abs(t - (push_at + push_for + 0.1)) < 0.5 * dt) w.settled = e;
    if (t >= push_at + push_for + 0.1) w.after = std::max(w.after, e);
    if (std::abs(t - (push_at + push_for)) < 0.5 * dt) w.change = (sim.measured().com_vel - before).y();
    if (t >= push_at + 0.5 * push_for && t < push_at + push_for) {
      w.felt += sim.estimate().push;
      ++felt_ticks;
    }
    if (t > push_at - 1 && t < push_at) w.quiet = std::max(w.quiet, sim.estimate().push.head<2>().norm());
  }
  w.felt /= std::max(1, felt_ticks);
  w.fell = sim.fallen();
  std::printf("%s in the loop: velocity change %.3f m/s, push measured %.1f, %.1f N (walking, at most %.0f N), error "
              "while pushed %.3f m/s, 0.1 s after %.4f m/s, then at most %.4f m/s\n",
              state == StateSource::Truth ? "truth" : "estimate", w.change, w.felt.x(), w.felt.y(), w.quiet, w.during,
              w.settled, w.after);
  return w;
}

// With sensors.push_time 0 a push no sensor measures: the estimate's velocity lags the truth's
// while the push lasts (it sees it through the kinematic CoM only), and is back on it soon after.
TEST(StateEstimator, PushedItCatchesTheUnmeasuredPushWithinATenthOfASecond) {
  RobotDescription robot = humanoid();
  robot.sensors.push_time = 0;  // as assets/sweeps/push-map-estimated-unmeasured.yaml
  for (const StateSource state : {StateSource::Truth, StateSource::Estimated}) {
    const PushedWalk w = pushedWalk(robot, state);
    EXPECT_FALSE(w.fell);
    EXPECT_GT(w.change, 0.15);   // the push is real: the CoM's sideways velocity changed
    EXPECT_EQ(w.felt, Eigen::Vector3d::Zero());  // nothing measured it
    EXPECT_LT(w.during, 0.6 * w.change);  // the lag: 0.13 m/s of 0.25 at the push's end
    EXPECT_LT(w.settled, 0.02);           // caught 0.1 s after it
    EXPECT_LT(w.after, 0.05);             // and from then on within the walk's 5 cm/s (a landing's impact: 3 cm/s)
  }
}

// By default (sensors.push_time 0.02) the estimator measures the push (Newton's law on the CoM's
// acceleration as the IMU and the encoders have it, less the soles' forces), so the estimate's
// velocity stays near the truth's while the push lasts, and on it after: 3 cm/s behind at worst,
// where the one above, its CoM predicted by the soles alone, is 13 cm/s behind at the push's end.
TEST(StateEstimator, PushedItMeasuresThePushAndFollowsTheTruthThroughIt) {
  const RobotDescription robot = humanoid();
  EXPECT_EQ(robot.sensors.push_time, 0.02);  // the shipped description's
  for (const StateSource state : {StateSource::Truth, StateSource::Estimated}) {
    const PushedWalk w = pushedWalk(robot, state);
    EXPECT_FALSE(w.fell);
    EXPECT_GT(w.change, 0.15);
    EXPECT_NEAR(w.felt.y(), kPush.y(), 0.2 * kPush.y());
    EXPECT_LT(std::abs(w.felt.x()), 0.2 * kPush.y());
    EXPECT_LT(w.quiet, 0.5 * kPush.y());  // a landing's strike, low-passed
    EXPECT_LT(w.during, 0.25 * w.change);  // the lag: 3 cm/s of 0.24 (13 without the measured push)
    EXPECT_LT(w.settled, 0.02);            // caught 0.1 s after it
    EXPECT_LT(w.after, 0.05);              // and from then on within the walk's 5 cm/s (a landing's impact: 2 cm/s)
  }
}

// Readings made from a prescribed motion of the model (the base's pose and the joints over
// time) by sim/sensors.h's LinkMotion, as the simulated IMU makes them of Bullet's poses; the
// soles' loads as the test says.
class PrescribedSensors {
 public:
  PrescribedSensors(const RobotDescription& r, double g, double dt) : r_(r), g_(g), dt_(dt), d_(r.model) {}
  const SensorReadings& read(const Eigen::Isometry3d& base, const Eigen::VectorXd& q, double fz_left, double fz_right) {
    walker::forwardKinematics(r_.model, base, q, d_);
    const Eigen::Isometry3d T = d_.pose[r_.sensors.imu.link_index];
    if (!started_) {
      imu_ = LinkMotion(T);
      started_ = true;
    }
    imu_.step(T, dt_);
    s_.gyro = imu_.w;
    s_.accel = T.linear().transpose() * (imu_.a + Eigen::Vector3d(0, 0, g_)) + accel_error;
    s_.q = q;
    s_.sole_fz[0] = fz_left;
    s_.sole_fz[1] = fz_right;
    for (int f = 0; f < 2; ++f)  // the load straight up, in the sole's frame
      s_.sole_force[f] = d_.pose[r_.feet[f].link_index].linear().transpose() * Eigen::Vector3d(0, 0, s_.sole_fz[f]);
    return s_;
  }
  // where the sole centres are
  Eigen::Vector3d sole(int f) const { return d_.pose[r_.feet[f].link_index] * r_.feet[f].center; }
  Eigen::Vector3d accel_error{0, 0, 0};  // added to the accelerometer's reading (its frame)

 private:
  const RobotDescription& r_;
  const double g_, dt_;
  walker::RobotData d_;
  SensorReadings s_;
  LinkMotion imu_;
  bool started_ = false;
};

// Off the ground the base is where the accelerometer's integration puts it: the IMU sits on the
// trunk 6 cm above the base's origin, and the filter integrates that point's acceleration, not
// the base's. Taking the one for the other (as it once did) put the IMU's own swing into the
// base: 1.6 cm here.
TEST(StateEstimator, OffTheGroundItIntegratesTheImusOwnPointWhileTheTrunkRocks) {
  const RobotDescription& robot = humanoid();
  const walker::WalkerParams p = paramsFor(&robot);
  const double dt = p.control_dt, A = 0.15, W = 2 * M_PI * 2;  // roll A (1 - cos W t), from rest
  StateEstimator est(robot, p.g, dt);
  PrescribedSensors sensors(robot, p.g, dt);
  const Eigen::Isometry3d start = robot.half_sitting_base;
  est.reset(start, robot.half_sitting);
  // the apex of a hop: the sensors' finite differences start from the tick before it
  Eigen::Isometry3d before = start;
  before.translation().z() -= 0.5 * p.g * dt * dt;
  sensors.read(before, robot.half_sitting, 0, 0);
  sensors.read(start, robot.half_sitting, 0, 0);
  double worst = 0, worst_sole = 0, tilt = 0;
  Eigen::Vector3d imu_moved(0, 0, 0);
  for (int n = 1; n <= 200; ++n) {  // 0.2 s in the air
    const double t = n * dt;
    Eigen::Isometry3d base = start;
    base.translation().z() -= 0.5 * p.g * t * t;  // falling
    base.linear() = Eigen::AngleAxisd(A * (1 - std::cos(W * t)), Eigen::Vector3d::UnitX()).toRotationMatrix() *
                    start.linear();
    const StateEstimate& e = est.update(sensors.read(base, robot.half_sitting, 0, 0));
    EXPECT_FALSE(e.contact[0] || e.contact[1]) << t;
    worst = std::max(worst, (e.base.translation() - base.translation()).norm());
    tilt = std::max(tilt, Eigen::AngleAxisd(e.base.linear().transpose() * base.linear()).angle());
    for (int f = 0; f < 2; ++f) worst_sole = std::max(worst_sole, (e.sole[f].head<3>() - sensors.sole(f)).norm());
    imu_moved = base.linear() * (start.linear().transpose() * Eigen::Vector3d(0, 0, 0.06)) - Eigen::Vector3d(0, 0, 0.06);
  }
  EXPECT_GT(imu_moved.norm(), 0.015);  // the lever arm's motion the base must not take
  EXPECT_LT(worst, 2e-4) << "the base, off by " << worst << " m";
  EXPECT_LT(worst_sole, 2e-4);
  // the accelerometer reads no gravity in the air: it pulls no tilt
  EXPECT_LT(tilt, 1e-4);
  std::printf("in the air 0.2 s, the trunk rolled 0.27 rad: the base within %.5f m, the soles %.5f m, the tilt "
              "%.6f rad (the IMU swung %.4f m about the base)\n",
              worst, worst_sole, tilt, imu_moved.norm());
}

// The push is Newton's law on what the sensors say: the robot's mass times the CoM's acceleration
// plus gravity, less the soles' forces. Standing on both soles it is 0; then held in the air and
// accelerated sideways (no sole loaded) it is all that holds and moves the robot, m (a + g). It
// is measured only once the robot has stood on the ground for bounce_time after the reset.
TEST(StateEstimator, ThePushIsTheForceThatAcceleratesTheRobotBeyondItsSoles) {
  const RobotDescription& robot = humanoid();
  const walker::WalkerParams p = paramsFor(&robot);
  const double dt = p.control_dt, m = robot.model.mass(), standing = 0.2;  // [s]
  const double push_time = robot.sensors.push_time;  // the description's, 0.02
  const Eigen::Vector3d a(1.5, -0.8, 0), held = m * (a + Eigen::Vector3d(0, 0, p.g));
  const Eigen::Isometry3d start = robot.half_sitting_base;
  // the base standing, then k ticks after it left the ground accelerated by a from rest (as a
  // step of the simulator integrates it: its velocity a k dt)
  auto at = [&](int k) {
    Eigen::Isometry3d base = start;
    if (k > 0) base.translation() += 0.5 * a * dt * dt * k * (k + 1);
    return base;
  };
  StateEstimator est(robot, p.g, dt);
  PrescribedSensors sensors(robot, p.g, dt);
  const double weight = 0.5 * m * p.g;
  // held in the air at once: no push measured, the robot never stood
  {
    StateEstimator lifted(robot, p.g, dt);
    for (int n = 0; n < 100; ++n) lifted.update(sensors.read(start, robot.half_sitting, 0, 0));
    EXPECT_EQ(lifted.estimate().push, Eigen::Vector3d::Zero());
  }
  sensors.read(start, robot.half_sitting, weight, weight);
  sensors.read(start, robot.half_sitting, weight, weight);
  const int first = std::lround(standing / dt);
  for (int n = 1; n <= first + 200; ++n) {
    const double t = n * dt;
    const bool air = n > first;
    const Eigen::Vector3d push = est.update(sensors.read(at(n - first), robot.half_sitting, air ? 0 : weight, air ? 0 : weight)).push;
    if (!air) {
      EXPECT_LT(push.norm(), 1e-6 * m * p.g) << t;
      continue;
    }
    // the low-pass's rise: 1 - exp(-t / push_time), within 0.5% (the accelerometer's pull on the
    // tilt turns the estimate a little)
    const double rise = 1 - std::pow(1 - dt / push_time, n - first);
    EXPECT_LT((push - rise * held).norm(), 5e-3 * held.norm()) << t;
  }
  std::printf("held in the air, accelerated by (%.1f, %.1f) m/s^2: the push measured %.2f, %.2f, %.2f N (m (a + g) = "
              "%.2f, %.2f, %.2f)\n", a.x(), a.y(), est.estimate().push.x(), est.estimate().push.y(),
              est.estimate().push.z(), held.x(), held.y(), held.z());
}

// Standing still, both soles lose their load for a while, and meanwhile the accelerometer reads
// 2 m/s^2 it should not (an impact's error), so the estimate drifts. A sole loaded again within
// bounce_time bounced where it stood: its anchor brings the estimate back. After a longer spell
// (a swing's) it takes a new anchor where the estimate puts it. A strike shorter than
// settle_time is no contact at all: the estimate is the one that saw no load.
TEST(StateEstimator, ASoleThatBouncedKeepsItsAnchorOneThatSwungTakesANewOneAndAStrikeIsNoContact) {
  const RobotDescription& robot = humanoid();
  const walker::WalkerParams p = paramsFor(&robot);
  const double dt = p.control_dt, half = 0.5 * robot.model.mass() * p.g;
  const Eigen::Isometry3d base = robot.half_sitting_base;
  const StateEstimatorParams cfg;
  struct Spell {
    double air;       // both soles unloaded [s]
    double strike;    // then a load this long [s], then unloaded as long, then loaded for good
  };
  for (const Spell sp : {Spell{0.06, 0.0}, Spell{0.3, 0.0}, Spell{0.06, 0.005}}) {
    StateEstimator est(robot, p.g, dt), unloaded(robot, p.g, dt);
    PrescribedSensors sensors(robot, p.g, dt), sensors2(robot, p.g, dt);
    est.reset(base, robot.half_sitting);
    unloaded.reset(base, robot.half_sitting);
    sensors.read(base, robot.half_sitting, half, half);
    sensors2.read(base, robot.half_sitting, half, half);
    const double off_at = 0.1, strike_at = off_at + sp.air, on_at = strike_at + 2 * sp.strike;
    double drift = 0, end_error = 0;
    bool contact_before_settled = false;
    for (int n = 1; n <= 1000; ++n) {
      const double t = n * dt;
      const bool air = t > off_at && t <= on_at, strike = t > strike_at && t <= strike_at + sp.strike;
      const bool loaded = !air || strike;
      sensors.accel_error = sensors2.accel_error = (t > off_at && t <= strike_at) ? Eigen::Vector3d(0, 2, 0)
                                                                                    : Eigen::Vector3d::Zero();
      const StateEstimate& e = est.update(sensors.read(base, robot.half_sitting, loaded ? half : 0, loaded ? half : 0));
      const StateEstimate& u = unloaded.update(sensors2.read(base, robot.half_sitting, air ? 0 : half, air ? 0 : half));
      if (strike) {
        EXPECT_FALSE(e.contact[0]) << t;
        EXPECT_EQ(e.base.translation(), u.base.translation()) << t;  // the strike moved nothing
      }
      if (t > on_at && t < on_at + cfg.settle_time - 0.5 * dt) contact_before_settled |= e.contact[0] || e.contact[1];
      if (std::abs(t - (on_at + cfg.settle_time)) < 0.5 * dt) {
        EXPECT_TRUE(e.contact[0] && e.contact[1]) << t;
      }
      if (std::abs(t - on_at) < 0.5 * dt) drift = (e.base.translation() - base.translation()).norm();
      end_error = (e.base.translation() - base.translation()).norm();
    }
    EXPECT_FALSE(contact_before_settled);
    EXPECT_GT(drift, 0.003);  // the estimate drifted while nothing was loaded
    if (sp.air < cfg.bounce_time)
      EXPECT_LT(end_error, 3e-4) << "bounced " << sp.air << " s: back on its anchors";
    else
      EXPECT_GT(end_error, 0.5 * drift) << "swung " << sp.air << " s: a new anchor";
    std::printf("unloaded %.2f s (a strike of %.3f s): drifted %.4f m, then %.5f m off\n", sp.air, sp.strike, drift,
                end_error);
  }
}

TEST(SimulatedSensors, StandingTheImuReadsGravityAndItsBiasAtItsRateAndTheNoiseIsSeeded) {
  RobotDescription robot = humanoid();
  robot.sensors.imu.rate = 250;  // every 4th control tick
  robot.sensors.imu.gyro_bias = {0.01, -0.02, 0.03};
  const walker::WalkerParams p = paramsFor(&robot);
  SimulatedRobot a(robot, p.g, p.control_dt);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.model.nq());
  a.setTargets(robot.half_sitting, zero, zero);  // the servo holds half-sitting
  a.setStanding(true);
  int fresh = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), accel = Eigen::Vector3d::Zero();
  for (int n = 1; n <= 2000; ++n) {
    a.step();
    fresh += a.sensors().imu_fresh;
    EXPECT_EQ(a.sensors().imu_fresh, n % 4 == 0) << n;
    if (n > 1000 && a.sensors().imu_fresh) {  // the last second's means
      gyro += a.sensors().gyro / 250.0;
      accel += a.sensors().accel / 250.0;
    }
    EXPECT_EQ(a.sensors().q, a.humanoid().q());
    for (int f = 0; f < 2; ++f) {
      EXPECT_EQ(a.sensors().sole_fz[f], a.humanoid().foot(f).force.z());
      // the force sensor reads the ground's force in the sole's frame
      const Eigen::Matrix3d R = a.humanoid().linkPose(robot.feet[f].link_index).linear();
      EXPECT_LT((R * a.sensors().sole_force[f] - a.humanoid().foot(f).force).norm(), 1e-9);
    }
  }
  EXPECT_EQ(fresh, 500);
  EXPECT_LT((gyro - robot.sensors.imu.gyro_bias).norm(), 1e-4) << gyro.transpose();
  // standing still: the accelerometer reads 1 g, up in the trunk's frame (the servo's jitter
  // rides on each sample: 0.1 m/s^2)
  const Eigen::Vector3d up = a.humanoid().linkPose(robot.sensors.imu.link_index).linear().row(2);
  EXPECT_LT((accel - p.g * up).norm(), 0.05) << accel.transpose();

  // the same seed, the same noise; another seed, another
  robot.sensors.imu.gyro_noise = 0.01;
  robot.sensors.encoder_noise = 1e-3;
  robot.sensors.force_noise = 2.0;
  SimulatedRobot b(robot, p.g, p.control_dt), c(robot, p.g, p.control_dt);
  robot.sensors.seed = 2;
  SimulatedRobot d(robot, p.g, p.control_dt);
  for (int n = 0; n < 8; ++n) {
    b.step();
    c.step();
    d.step();
  }
  EXPECT_EQ(b.sensors().gyro, c.sensors().gyro);
  EXPECT_EQ(b.sensors().q, c.sensors().q);
  EXPECT_EQ(b.sensors().sole_force[0], c.sensors().sole_force[0]);
  EXPECT_NE(b.sensors().sole_force[0], d.sensors().sole_force[0]);
  EXPECT_NE(b.sensors().gyro, d.sensors().gyro);
  EXPECT_NE(b.sensors().q, b.humanoid().q());
  EXPECT_LT((b.sensors().q - b.humanoid().q()).cwiseAbs().maxCoeff(), 6e-3);  // 6 sigma
}

}  // namespace
}  // namespace walksim
