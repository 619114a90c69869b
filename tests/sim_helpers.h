#pragma once
// What the in-process simulation tests share: our humanoid, loaded once, and the walker's
// parameters for a robot (or none: open loop) as `walksim run` adapts them.
#include "walker/robot/description_reader.h"
#include "walker/mpc/params.h"

namespace walksim_test {

inline const walksim::RobotDescription& humanoid() {
  static const walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  return r;
}

inline walker::WalkerParams paramsFor(const walksim::RobotDescription* robot) {
  walker::WalkerParams p;
  if (robot) walksim::adaptToRobot(*robot, p, {});
  walker::validate(p);
  return p;
}

}  // namespace walksim_test
