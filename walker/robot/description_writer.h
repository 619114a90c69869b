#pragma once
// A bare URDF, described for a new user (`walksim robot-info ROBOT.urdf` with no description
// beside it): its tree with masses and what each link collides as, and a starter robot
// description guessed from it (`--describe`) that the user only corrects:
//   trunk = the root link; feet = the lowest leaf link of each leg (left: y > 0);
//   each sole = that link's lowest box (collision, else visual), its bottom face, else the
//   bottom face of its mesh's bounding box;
//   half-sitting = the three pitch joints above each sole (ankle, knee, hip) bent so that the
//   knee comes forward and the sole and trunk stay level;
//   servo gains = our humanoid's scaled by the robot's mass.
#include <string>

#include "walker/robot/robot_model.h"

namespace walksim {

// The starter description's YAML; throws walker::RobotModelError when no feet can be guessed.
std::string guessDescription(const walker::RobotModel& m, const std::string& urdf_path);
// The tree, the masses and the collision geometry, as robot-info prints them.
std::string describeTree(const walker::RobotModel& m);

}  // namespace walksim
