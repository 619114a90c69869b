#pragma once
// The robot's state from its own sensors, as a real robot must know it: a kinematic-inertial
// estimator reading the IMU (gyroscope and accelerometer on one link), the joint encoders and
// the soles' normal forces -- never the simulator's state.
//   - Orientation: the gyroscope integrated on SO(3), its drift in roll and pitch pulled by a
//     complementary filter (time constant tilt_time_constant) toward where the accelerometer
//     says gravity is -- once the estimated acceleration of the walk is taken out of it: the
//     sway's +-1 m/s^2 alone tilted the estimate by 3 degrees and the CoM by 2 cm. Yaw is the
//     gyroscope's alone (nothing observes it).
//   - Base position and velocity: a Kalman filter per world axis, [p, v] of the IMU (where the
//     accelerometer measures: no lever arm), predicted by the accelerometer's acceleration in
//     the world frame and corrected by leg odometry: each sole that carries load stays where it
//     was when it touched down (its anchor), so the IMU is at the anchor less the sole's position
//     from it by the encoders' kinematics, and moves at the rate that position changes (measured
//     too: a position alone left the velocity 45 ms late, and the stabiliser fed by it made the
//     robot shake itself over). A sole counts as loaded once it has carried load for a few
//     milliseconds (a strike bounces and slides), and a sole that bounced keeps its anchor. The
//     base is the IMU less its offset by the kinematics.
//   - CoM: a Kalman filter of its own per world axis, [c, c'], predicted by Newton's law on the
//     soles' force sensors (and the measured push, when push_time asks for it), and corrected by
//     the kinematic CoM: the model's on the estimated base pose and the encoders. The kinematic
//     velocity (the base's plus the rate of the CoM's offset from it) carries the stiff soles'
//     contact chatter, several cm/s, which the DCM stabiliser fed by it amplified: pushed, 44 of
//     48 runs fell where 14 fall on the truth, and a low-pass that took the chatter out was 40 ms
//     late (23). This filter has no chatter and no lag but a push's: unmeasured (push_time 0), the
//     kinematic velocity, a loose second measurement, takes a fifth off that lag, and the
//     kinematic CoM catches it within about 0.1 s.
//   - The push (the description's sensors.push_time, 0.02 by default; 0 turns it off): the
//     force on the robot beyond the soles' and gravity, m c'' + m g less the soles' force, c'' the
//     IMU's acceleration plus the encoders' of the CoM from it, low-passed over push_time.
//     Predicted by the soles alone, the CoM slows down while a push speeds it up (the stance sole
//     braces against it): the estimate is 13 cm/s behind a 15 N s push at its end, 3 measured.
//     It is measured once the robot has stood on the ground for bounce_time after the reset.
// Why this one: it is the standard filter of legged robots (leg odometry fused with an IMU, the
// CoM's dynamics from the feet's force sensors), each part is a few lines that can be checked
// against the simulator's truth, and it needs no model of the contacts beyond "a loaded sole does
// not slide". Plain Eigen: no physics here.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/robot/robot_description.h"
#include "walker/robot/robot_model.h"

namespace walksim {

// One control tick's sensor readings.
struct SensorReadings {
  bool imu_fresh = true;            // a new IMU sample on this tick (the IMU's rate)
  Eigen::Vector3d gyro{0, 0, 0};    // angular velocity of the IMU link in its own frame [rad/s]
  Eigen::Vector3d accel{0, 0, 0};   // specific force (acceleration less gravity) in its frame [m/s^2]
  Eigen::VectorXd q;                // the joint encoders
  double sole_fz[2] = {0, 0};       // left, right: normal force under each sole [N]
  Eigen::Vector3d sole_force[2] = {{0, 0, 0}, {0, 0, 0}};  // the ground's force on each sole, in
                                                          // the sole's frame (its ankle's F/T sensor) [N]
};

struct StateEstimate {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // the root link's pose
  Eigen::Vector3d base_vel{0, 0, 0};                       // of its origin, world frame
  Eigen::Vector3d com{0, 0, 0}, com_vel{0, 0, 0};
  Eigen::Vector3d push{0, 0, 0};    // the external force measured on the robot, world frame [N]
  Eigen::Vector4d sole[2];          // left, right: sole centre x, y, z and yaw
  bool contact[2] = {true, true};   // the sole has carried load for settle_time (leg odometry uses it)
};

struct StateEstimatorParams {
  double tilt_time_constant = 20.0;  // of the accelerometer's pull on roll and pitch [s]
  double tilt_accel_band = 0.05;    // it pulls only when |accel| is within this fraction of g of
                                    // what the estimated motion makes it
  double com_accel_noise = 2.0;     // the CoM filter's process noise [m/s^2]: the force sensors'
                                    // errors and the push's, late by push_time
  double com_position_noise = 0.002;  // the kinematic CoM's noise as its measurement [m]
  double com_velocity_noise = 0.1;  // the kinematic velocity's, a loose measurement: it has the
                                    // push at once through the IMU, and the contact's chatter [m/s]
  double accel_filter = 0.02;       // time constant of the estimated acceleration the pull expects [s]
  double accel_noise = 1.0;         // the Kalman filter's process noise [m/s^2]: impacts and the IMU's own errors
  double odometry_noise = 0.002;    // the leg odometry's position noise [m]
  double odometry_velocity_noise = 0.001;  // and its velocity's [m/s]
  double contact_fraction = 0.1;    // a sole carries load above this fraction of the robot's weight
  double settle_time = 0.01;        // a sole counts as loaded once it has carried load this long:
                                    // a strike's first milliseconds bounce and slide [s]
  double bounce_time = 0.1;         // a sole loaded again within this time of its last contact
                                    // bounced where it stood: it keeps its anchor [s]
};

class StateEstimator {
 public:
  // dt: the control tick. The description must outlive it.
  StateEstimator(const RobotDescription& robot, double gravity, double dt, const StateEstimatorParams& p = {});
  // The state it starts from: the robot at rest in a known pose (a real robot's world frame is
  // defined where it stands when it starts).
  void reset(const Eigen::Isometry3d& base, const Eigen::VectorXd& q);
  // One tick's readings (the state after the tick's physics step).
  const StateEstimate& update(const SensorReadings& s);
  const StateEstimate& estimate() const { return e_; }

 private:
  void integrateGyro(const SensorReadings& s);
  void predict(const Eigen::Vector3d& acc_world);
  void correct(const SensorReadings& s);
  void filterCom(const SensorReadings& s);
  void measurePush(const Eigen::Vector3d& sole_force, const Eigen::Vector3d& rate);
  void kinematics(const Eigen::VectorXd& q);
  void publish();

  const RobotDescription& r_;
  const StateEstimatorParams cfg_;
  const double g_, dt_;
  walker::RobotData d_;                         // the kinematics with the base at the origin, world-aligned
  Eigen::Matrix3d R_imu_ = Eigen::Matrix3d::Identity();  // the IMU link's orientation, world frame
  Eigen::Vector3d gyro_{0, 0, 0}, accel_{0, 0, 0};       // the last IMU sample
  Eigen::Vector3d p_{0, 0, 0}, v_{0, 0, 0};     // the IMU's position and velocity (the filter's state)
  Eigen::Vector3d imu_rel_{0, 0, 0}, imu_rel_prev_{0, 0, 0};  // the IMU from the base, world frame
  Eigen::Vector3d v_prev_{0, 0, 0}, acc_{0, 0, 0};  // the base's acceleration, low-passed
  Eigen::Matrix2d P_[3];                        // its covariance, per axis
  Eigen::Vector3d anchor_[2];                   // where each loaded sole stands
  double unloaded_[2] = {0, 0};                 // how long since each sole last counted as a contact [s]
  double loaded_[2] = {0, 0};                   // how long it has carried load [s]
  Eigen::Vector3d sole_rel_[2], sole_rel_prev_[2];  // each sole centre from the IMU, world frame
  Eigen::Matrix3d sole_R_[2];
  Eigen::Vector3d com_rel_{0, 0, 0};            // the CoM from the IMU, world frame
  Eigen::Vector3d c_{0, 0, 0}, cv_{0, 0, 0};    // the CoM filter's state: position and velocity
  Eigen::Matrix2d Pc_[3];                       // its covariance, per axis
  Eigen::Vector3d com_rel_prev_{0, 0, 0};        // the last tick's, for the kinematic velocity
  int com_updates_ = 0;                         // CoM updates since the reset, up to 2: from the
                                                // second com_rel_prev_ is a tick old (not the
                                                // reset's), from the third its rate's too
  Eigen::Vector3d com_rate_prev_{0, 0, 0};      // the last tick's rate of com_rel_
  Eigen::Vector3d push_{0, 0, 0};               // the measured push, low-passed [N]
  double stood_ = 0;                            // how long the robot has stood on the ground since
                                                // the reset, counted up to bounce_time [s]
  StateEstimate e_;
};

}  // namespace walksim
