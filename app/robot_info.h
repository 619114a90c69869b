#pragma once
#include <string>

namespace walksim {
// `walksim robot-info [ROBOT]`: degrees of freedom, joints and limits, mass, CoM height in
// half-sitting, feet geometry. Returns the exit code.
int robotInfo(const std::string& path);
}  // namespace walksim
