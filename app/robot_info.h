#pragma once
#include <string>

namespace walksim {
// `walksim robot-info [ROBOT]`: degrees of freedom, joints and limits, mass, CoM height in
// half-sitting, feet geometry. A URDF with no description beside it is described bare: its
// tree, masses and collision geometry, and a starter description guessed from it; `describe`
// prints only that description (for `> ROBOT.yaml`). Returns the exit code.
int robotInfo(const std::string& path, bool describe = false);
}  // namespace walksim
