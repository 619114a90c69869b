#pragma once
// A robot for walksim: its URDF (through walker::RobotModel) and a small YAML description
// beside it saying which links are the feet (with their soles) and the trunk, and its named
// postures -- so that another humanoid needs no code change.
#include <string>

#include "walker/robot/robot_description.h"

namespace walksim {

// `path`: the YAML description, or a URDF with its description beside it (same stem, .yaml).
// Throws walker::RobotModelError naming the file, line and field.
RobotDescription loadRobot(const std::string& path);

std::string defaultRobotPath();  // assets/robots/walksim_humanoid.yaml of this source tree

}  // namespace walksim
