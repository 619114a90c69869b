#include "walker/control/state_estimator.h"

#include <algorithm>
#include <cmath>

namespace walksim {
namespace {

// The rotation of the rotation vector w (Rodrigues).
Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// The prediction of the state [p, v] over dt by the acceleration a, with process noise sigma [m/s^2].
void predictKalman(Eigen::Matrix2d& P, double& p, double& v, double a, double dt, double sigma) {
  Eigen::Matrix2d F;
  F << 1, dt, 0, 1;
  const Eigen::Vector2d B(0.5 * dt * dt, dt);
  p += v * dt + B[0] * a;
  v += B[1] * a;
  P = F * P * F.transpose() + B * B.transpose() * (sigma * sigma);
}

// One scalar Kalman measurement z of the state [p, v]: of the position (i = 0) or of the
// velocity (i = 1), with variance R.
void measureKalman(Eigen::Matrix2d& P, double& p, double& v, int i, double z, double R) {
  const Eigen::Vector2d K = P.col(i) / (P(i, i) + R);
  const double innovation = z - (i == 0 ? p : v);
  p += K[0] * innovation;
  v += K[1] * innovation;
  P -= K * P.row(i);
}

}  // namespace

StateEstimator::StateEstimator(const RobotDescription& robot, double gravity, double dt, const StateEstimatorParams& p)
    : r_(robot), cfg_(p), g_(gravity), dt_(dt), d_(robot.model) {
  reset(robot.half_sitting_base, robot.half_sitting);
}

void StateEstimator::reset(const Eigen::Isometry3d& base, const Eigen::VectorXd& q) {
  walker::forwardKinematics(r_.model, Eigen::Isometry3d::Identity(), q, d_);
  R_imu_ = base.linear() * d_.pose[r_.sensors.imu.link_index].linear();
  gyro_.setZero();
  accel_ = R_imu_.transpose() * Eigen::Vector3d(0, 0, g_);  // at rest
  v_.setZero();
  v_prev_.setZero();
  acc_.setZero();
  for (auto& P : P_) P = Eigen::Vector2d(1e-8, 1e-8).asDiagonal();  // known to within 0.1 mm
  kinematics(q);
  imu_rel_prev_ = imu_rel_;
  p_ = base.translation() + imu_rel_;
  for (int f = 0; f < 2; ++f) sole_rel_prev_[f] = sole_rel_[f];
  for (int f = 0; f < 2; ++f) {
    anchor_[f] = p_ + sole_rel_[f];
    e_.contact[f] = true;
    unloaded_[f] = 0.0;
    loaded_[f] = cfg_.settle_time;
  }
  e_.base.linear() = base.linear();
  c_ = p_ + com_rel_;
  cv_.setZero();
  com_rel_prev_ = com_rel_;
  com_updates_ = 0;
  com_rate_prev_.setZero();
  push_.setZero();
  stood_ = 0.0;
  for (auto& P : Pc_) P = Eigen::Vector2d(1e-8, 1e-8).asDiagonal();
  publish();
}

// The estimate of the filter's state and the kinematics: the base, the CoM, the soles.
void StateEstimator::publish() {
  e_.base.translation() = p_ - imu_rel_;
  e_.base_vel = v_ - (imu_rel_ - imu_rel_prev_) / dt_;
  e_.com = c_;
  e_.com_vel = cv_;
  e_.push = push_;
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d c = p_ + sole_rel_[f];
    e_.sole[f] = {c.x(), c.y(), c.z(), yawOf(sole_R_[f])};
  }
}

// The IMU link's orientation: the gyroscope's rate held between samples, and at each sample
// roll and pitch pulled toward the accelerometer's gravity when it reads about 1 g.
void StateEstimator::integrateGyro(const SensorReadings& s) {
  if (s.imu_fresh) {
    gyro_ = s.gyro;
    accel_ = s.accel;
  }
  R_imu_ = R_imu_ * expSo3(gyro_ * dt_);
  // the specific force the estimated motion makes, and the one measured, in the world frame
  const Eigen::Vector3d expected = acc_ + Eigen::Vector3d(0, 0, g_);
  const double a = accel_.norm();
  // (not in the air, where it reads no gravity at all: both are about 0 there)
  if (s.imu_fresh && a > 0.5 * g_ && std::abs(a - expected.norm()) < cfg_.tilt_accel_band * g_) {
    const Eigen::Vector3d measured = R_imu_ * accel_ / a;
    // the rotation taking measured onto expected, its horizontal part only: yaw untouched
    Eigen::Vector3d axis = measured.cross(expected.normalized());
    axis.z() = 0;
    const double k = std::min(1.0, dt_ / cfg_.tilt_time_constant), sin = axis.norm();
    if (sin > 1e-12) R_imu_ = expSo3(k * std::asin(std::min(1.0, sin)) / sin * axis) * R_imu_;
  }
  // keep it a rotation
  const Eigen::Quaterniond q(R_imu_);
  R_imu_ = q.normalized().toRotationMatrix();
}

// The encoders' kinematics, the base at the origin, turned to the estimated orientation.
void StateEstimator::kinematics(const Eigen::VectorXd& q) {
  walker::forwardKinematics(r_.model, Eigen::Isometry3d::Identity(), q, d_);
  const Eigen::Matrix3d R_base = R_imu_ * d_.pose[r_.sensors.imu.link_index].linear().transpose();
  e_.base.linear() = R_base;
  imu_rel_ = R_base * d_.pose[r_.sensors.imu.link_index].translation();
  for (int f = 0; f < 2; ++f) {
    const Eigen::Isometry3d& T = d_.pose[r_.feet[f].link_index];
    sole_rel_[f] = R_base * (T * r_.feet[f].center) - imu_rel_;
    sole_R_[f] = R_base * T.linear();
  }
  com_rel_ = R_base * walker::centerOfMass(r_.model, d_) - imu_rel_;
}

// The accelerometer's acceleration is its own point's: the filter's state is that point, so no
// lever arm to the base. Walking, the odometry hides the difference; in the air it does not
// (the trunk rolling 0.27 rad in 0.2 s swings the IMU 1.6 cm about the base).
void StateEstimator::predict(const Eigen::Vector3d& acc) {
  for (int k = 0; k < 3; ++k) predictKalman(P_[k], p_[k], v_[k], acc[k], dt_, cfg_.accel_noise);
}

// Leg odometry: a loaded sole stays at its anchor (set when it became loaded), so the IMU is
// at the anchor less the sole's offset from it; one Kalman update per loaded sole. A sole counts
// once it has carried load for settle_time: a strike's first milliseconds bounce and slide, and
// anchored there the walking CoM was 2.7 mm off at worst, not 1.2. One loaded again within
// bounce_time of its last contact keeps its anchor: it bounced where it stood, while the
// estimate, with no odometry meanwhile, drifted.
void StateEstimator::correct(const SensorReadings& s) {
  const double loaded = cfg_.contact_fraction * r_.model.mass() * g_;
  const double R = cfg_.odometry_noise * cfg_.odometry_noise,
               Rv = cfg_.odometry_velocity_noise * cfg_.odometry_velocity_noise;
  for (int f = 0; f < 2; ++f) {
    const bool loaded_now = s.sole_fz[f] > loaded;
    loaded_[f] = loaded_now ? loaded_[f] + dt_ : 0.0;
    const bool contact = loaded_now && loaded_[f] > cfg_.settle_time - 0.5 * dt_;
    if (contact && !e_.contact[f] && unloaded_[f] > cfg_.bounce_time) anchor_[f] = p_ + sole_rel_[f];
    unloaded_[f] = contact ? 0.0 : unloaded_[f] + dt_;
    e_.contact[f] = contact;
    if (!contact) continue;
    const Eigen::Vector3d z = anchor_[f] - sole_rel_[f], zv = (sole_rel_prev_[f] - sole_rel_[f]) / dt_;
    for (int k = 0; k < 3; ++k) {
      measureKalman(P_[k], p_[k], v_[k], 0, z[k], R);
      measureKalman(P_[k], p_[k], v_[k], 1, zv[k], Rv);
    }
  }
}

// The CoM: accelerated by the soles' measured forces (turned to the world by the soles'
// estimated orientations), the measured push (if any) and gravity; measured where the kinematics put it,
// and loosely at the kinematic velocity: the IMU's plus the rate of the CoM's offset from it.
void StateEstimator::filterCom(const SensorReadings& s) {
  Eigen::Vector3d force(0, 0, 0);
  for (int f = 0; f < 2; ++f) force += sole_R_[f] * s.sole_force[f];
  const Eigen::Vector3d rate = (com_rel_ - com_rel_prev_) / dt_;  // of the CoM's offset from the IMU
  measurePush(force, rate);
  const Eigen::Vector3d acc = (force + push_) / r_.model.mass() - Eigen::Vector3d(0, 0, g_), kinematic = p_ + com_rel_;
  const double R = cfg_.com_position_noise * cfg_.com_position_noise,
               Rv = cfg_.com_velocity_noise * cfg_.com_velocity_noise;
  for (int k = 0; k < 3; ++k) {
    predictKalman(Pc_[k], c_[k], cv_[k], acc[k], dt_, cfg_.com_accel_noise);
    measureKalman(Pc_[k], c_[k], cv_[k], 0, kinematic[k], R);
    if (com_updates_ >= 1) measureKalman(Pc_[k], c_[k], cv_[k], 1, v_[k] + rate[k], Rv);
  }
  com_rel_prev_ = com_rel_;
  com_rate_prev_ = rate;
  com_updates_ = std::min(com_updates_ + 1, 2);
}

// The push: the force that accelerates the CoM beyond the soles' and gravity, by Newton's law on
// the CoM's acceleration as the IMU and the encoders measure it, low-passed over push_time. A
// low-pass keeps the push's impulse whole, so the velocity does not overshoot once it ends (a
// random-walk force in the filter did, by 2-4 cm/s); and it takes out the contacts' chatter:
// tick to tick, walking, the measured force is 30-40 N rms and 1.5 kN at a strike, whose
// rebound follows. 10 ms let that chatter into the stabiliser through the estimate (a 15 N s
// push then felled the robot at its next landing); 20 ms lags a 15 N s push by 3 cm/s, where
// the filter without it lagged 13. It is measured once the robot has stood on the ground for
// bounce_time after the reset: Bullet drops a robot spawned onto its soles in its first
// milliseconds, which reads as a push of 60-80 N (and on the mesh robot made its first lift-off's
// sole tap the ground for 60 ms).
void StateEstimator::measurePush(const Eigen::Vector3d& sole_force, const Eigen::Vector3d& rate) {
  // from the first bounce_time the robot has stood on the ground (counted until then)
  const double stood = cfg_.bounce_time - 0.5 * dt_;
  if (stood_ <= stood) stood_ = e_.contact[0] || e_.contact[1] ? stood_ + dt_ : 0.0;
  const double push_time = r_.sensors.push_time;  // the description's
  if (com_updates_ >= 2 && push_time > 0 && stood_ > stood) {
    // m (c'' + g) less the soles' force; the accelerometer reads its point's specific force (its
    // acceleration less gravity), and the CoM's acceleration adds that of its offset from it
    const Eigen::Vector3d measured = r_.model.mass() * (R_imu_ * accel_ + (rate - com_rate_prev_) / dt_) - sole_force;
    push_ += std::min(1.0, dt_ / push_time) * (measured - push_);
  }
}

const StateEstimate& StateEstimator::update(const SensorReadings& s) {
  integrateGyro(s);
  for (int f = 0; f < 2; ++f) sole_rel_prev_[f] = sole_rel_[f];
  imu_rel_prev_ = imu_rel_;
  kinematics(s.q);
  predict(R_imu_ * accel_ - Eigen::Vector3d(0, 0, g_));
  correct(s);
  const double k = std::min(1.0, dt_ / cfg_.accel_filter);
  acc_ += k * ((v_ - v_prev_) / dt_ - acc_);
  v_prev_ = v_;
  filterCom(s);
  publish();
  return e_;
}

}  // namespace walksim
