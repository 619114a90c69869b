#pragma once
// The robot's proprioceptive sensors as its description gives them (`sensors:`): an IMU on a
// link (the trunk unless said) and the joint encoders, each with optional noise and bias, so
// that the state estimator (walker/control/state_estimator.h) reads what a real robot reads.
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace walker {

struct ImuParams {
  std::string link;                  // the link it is fixed to; empty: the trunk
  int link_index = -1;
  double rate = 1000.0;              // samples per second (a divisor of the control rate)
  double gyro_noise = 0.0;           // white noise of each axis, standard deviation [rad/s]
  double accel_noise = 0.0;          // [m/s^2]
  Eigen::Vector3d gyro_bias{0, 0, 0};   // constant, in the IMU's frame [rad/s]
  Eigen::Vector3d accel_bias{0, 0, 0};  // [m/s^2]
};

// The head camera (`camera: {link, width, height, hfov_deg, rate, noise, latency_frames,
// exposure, exposure_samples}`, or `camera: LINK` for these defaults): a pinhole without
// distortion, its frames rendered from the link's pose in physics (x forward, z up) at `rate` a
// second. Motion blur: a frame is the mean of renders spread over the exposure before it.
struct CameraParams {
  int width = 640, height = 480;     // [px]
  double hfov_deg = 60.0;            // horizontal field of view
  double rate = 30.0;                // frames per second
  double noise = 0.0;                // white noise of each pixel's grey level, standard deviation
  int latency_frames = 0;            // a frame reaches its user this many frames late
  double exposure = 0.0;             // [s] the shutter open before each frame; 0: no motion blur
  int exposure_samples = 4;          // renders averaged over it (evenly, the last at the frame)
};

struct SensorParams {
  ImuParams imu;
  double encoder_noise = 0.0;        // white noise of each joint's position [rad or m]
  double force_noise = 0.0;          // white noise of each sole force sensor's axes [N]
  uint64_t seed = 1;                 // of the noise: a run stays a pure function of its inputs
  // > 0: the state estimator measures the push (the force beyond the soles' and gravity) from
  // these sensors, low-passed over this time constant, and predicts the CoM by it [s]; 0.02
  // (the default) measured best (README). 0: the CoM is predicted by the soles' forces alone.
  double push_time = 0.02;
};

}  // namespace walker
