#pragma once
// A robot for walksim: its URDF (through walker::RobotModel) and what its short YAML
// description says -- which links are the feet (with their soles) and the trunk, its named
// postures, its servo and stabiliser -- so that another humanoid needs no code change. Read by
// walker/robot/description_reader.cc; used by the controller, the simulated robot and the summary.
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "walker/robot/physics_params.h"
#include "walker/robot/sensor_params.h"
#include "walker/robot/stabilizer_params.h"
#include "walker/mpc/params.h"
#include "walker/mpc/pattern_generator.h"
#include "walker/robot/robot_model.h"
#include "walker/robot/static_torques.h"

namespace walksim {

struct SoleDescription {
  std::string link;
  int link_index = -1;
  double length = 0, width = 0;
  Eigen::Vector3d center{0, 0, 0};  // sole centre in the foot link frame (its z axis points up)
};

struct RobotDescription {
  std::string path;       // the YAML description
  std::string urdf_path;
  walker::RobotModel model;
  std::string trunk;
  int trunk_index = -1;
  std::string camera;     // may be empty
  walker::CameraParams camera_params;  // its intrinsics and rate
  SoleDescription feet[2];  // left, right
  Eigen::VectorXd half_sitting;  // q of the "half_sitting" posture
  Eigen::Isometry3d half_sitting_base = Eigen::Isometry3d::Identity();  // soles flat on z = 0, centred on the origin
  physics::PhysicsParams physics;          // servo and contacts; the physics' defaults where the description is silent
  walker::DcmStabilizerParams stabilizer;  // its gains suit this robot and servo
  walker::SensorParams sensors;            // the IMU (on the trunk unless said) and the encoders
  // the walker's parameters with the description's `walker:` section applied onto the
  // defaults, and the keys it gave (a config file's values go on top)
  walker::WalkerParams walker;
  std::set<std::string> walker_keys;

  std::array<int, 2> footLinks() const { return {feet[0].link_index, feet[1].link_index}; }
  std::array<Eigen::Vector3d, 2> soleCenters() const { return {feet[0].center, feet[1].center}; }
  // Sole f (0 left, 1 right) where the kinematics in d put it.
  walker::SoleOnGround sole(int f, const walker::RobotData& d) const {
    walker::SoleOnGround s;
    s.link = feet[f].link_index;
    s.pose = d.pose[s.link];
    s.pose.translation() = d.pose[s.link] * feet[f].center;
    s.half_length = feet[f].length / 2;
    s.half_width = feet[f].width / 2;
    return s;
  }
};

// The servo and contact a description gets where it says nothing: our humanoid's (58.65 kg),
// the gains and the contact stiffness and damping scaled by the robot's mass, with implicit
// damping on the legs (the gains off the legs are capped further, joint by joint, by the
// physics to what each joint's load can take).
physics::PhysicsParams physicsFor(double mass);

// The height above its sole of the first joint of leg f below the base (the hip), in the
// kinematics `d` (half-sitting): how far the leg reaches. 0 when the leg has no joint.
double hipHeight(const RobotDescription& robot, const walker::RobotData& d, int f);

// How far leg f reaches horizontally from under its hip, the hip kept at its half-sitting
// height: sqrt(l^2 - h^2), l the leg's length (hip to sole, every joint at zero) and h its
// hipHeight. 0 when the leg has no joint.
double legReach(const RobotDescription& robot, const walker::RobotData& d, int f);

// The height of our humanoid's hip joints above its soles in half-sitting [m], and how far its
// legs reach from there: the legs the default foot-placement polygon
// (walker::WalkerParams::placement_x/_y) was drawn for.
inline constexpr double kOurHipHeight = 0.77605964528167581;
inline constexpr double kOurLegReach = 0.33429990572131402;

// Where the robot stands in half-sitting, as the walker starts from it: its CoM and its soles.
walker::StartPose startPose(const RobotDescription& robot);

// The walker's parameters that describe the robot -- CoM height, feet distance, sole size, the
// foot-placement polygon scaled to its legs, and eq. (31)'s foot-trunk angles from the hip yaw
// joints' limits -- taken from it unless the config set them (their names in `set_by_config`).
// Returns a warning for each default it had to use instead of the robot's own value.
std::vector<std::string> adaptToRobot(const RobotDescription& robot, walker::WalkerParams& p,
                                      const std::set<std::string>& set_by_config);

// The robot in run.json: name, files, mass, joints with their limits.
nlohmann::json describe(const RobotDescription& robot, double com_height);

// Yaw of a rotation (Z-Y-X convention).
inline double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
// Roll, pitch and yaw (Z-Y-X: yaw first, then pitch, then roll) of a rotation.
inline Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), yawOf(R)};
}

}  // namespace walksim
