#include "sim/sensors.h"

#include <algorithm>
#include <cmath>

namespace walksim {

SimulatedSensors::SimulatedSensors(const RobotDescription& robot, double gravity, double dt, const physics::Humanoid& h)
    : r_(robot),
      g_(gravity),
      dt_(dt),
      every_(std::max(1, static_cast<int>(std::lround(1.0 / (robot.sensors.imu.rate * dt))))),
      rng_(robot.sensors.seed) {
  const Eigen::Isometry3d first = h.linkPose(r_.sensors.imu.link_index);
  imu_motion_ = LinkMotion(first);
  out_.q = h.q();
  out_.gyro.setZero();
  out_.accel = first.linear().transpose() * Eigen::Vector3d(0, 0, g_);
  for (int f = 0; f < 2; ++f) readSole(h, f);
}

// A sole's force sensor (its ankle's F/T): the ground's force in the sole's frame, with its
// noise; the load the contact detection reads is its normal force.
void SimulatedSensors::readSole(const physics::Humanoid& h, int f) {
  Eigen::Vector3d noise(0, 0, 0);
  if (r_.sensors.force_noise > 0)
    for (int k = 0; k < 3; ++k) noise[k] = r_.sensors.force_noise * unit_(rng_);
  out_.sole_force[f] = h.linkPose(r_.feet[f].link_index).linear().transpose() * h.foot(f).force + noise;
  out_.sole_fz[f] = h.foot(f).force.z() + noise.z();
}

const SensorReadings& SimulatedSensors::read(const physics::Humanoid& h) {
  const walker::ImuParams& imu = r_.sensors.imu;
  const Eigen::Isometry3d T = h.linkPose(imu.link_index);
  imu_motion_.step(T, dt_);  // every step, sampled or not
  out_.imu_fresh = ++tick_ % every_ == 0;
  if (out_.imu_fresh) {
    const Eigen::Matrix3d Rt = T.linear().transpose();
    out_.gyro = imu_motion_.w + imu.gyro_bias;
    out_.accel = Rt * (imu_motion_.a + Eigen::Vector3d(0, 0, g_)) + imu.accel_bias;
    for (int k = 0; k < 3; ++k) {
      if (imu.gyro_noise > 0) out_.gyro[k] += imu.gyro_noise * unit_(rng_);
      if (imu.accel_noise > 0) out_.accel[k] += imu.accel_noise * unit_(rng_);
    }
  }
  out_.q = h.q();
  if (r_.sensors.encoder_noise > 0)
    for (int k = 0; k < out_.q.size(); ++k) out_.q[k] += r_.sensors.encoder_noise * unit_(rng_);
  for (int f = 0; f < 2; ++f) readSole(h, f);
  return out_;
}

}  // namespace walksim
