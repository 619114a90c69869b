#pragma once
// A robot for walksim: its URDF (through walker::RobotModel) and a small YAML description
// beside it saying which links are the feet (with their soles) and the trunk, and its named
// postures -- so that another humanoid needs no code change.
#include <array>
#include <string>
#include <vector>

#include "physics/humanoid.h"
#include "walker/dcm_stabilizer.h"
#include "walker/robot_model.h"
#include "walker/static_torques.h"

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
  SoleDescription feet[2];  // left, right
  Eigen::VectorXd half_sitting;  // q of the "half_sitting" posture
  Eigen::Isometry3d half_sitting_base = Eigen::Isometry3d::Identity();  // soles flat on z = 0, centred on the origin
  physics::PhysicsParams physics;          // servo and contacts; the physics' defaults where the description is silent
  walker::DcmStabilizerParams stabilizer;  // its gains suit this robot and servo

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

// `path`: the YAML description, or a URDF with its description beside it (same stem, .yaml).
// Throws walker::RobotModelError naming the file, line and field.
RobotDescription loadRobot(const std::string& path);

std::string defaultRobotPath();  // assets/robots/walksim_humanoid.yaml of this source tree

}  // namespace walksim
