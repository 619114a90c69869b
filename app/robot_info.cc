#include "app/robot_info.h"

#include <cstdio>
#include <filesystem>

#include "walker/robot/description_reader.h"
#include "walker/robot/description_writer.h"

namespace walksim {
namespace {

int bareUrdf(const std::string& path, bool describe) {
  const walker::RobotModel m = walker::RobotModel::fromUrdfFile(path);
  const std::string guess = guessDescription(m, path);
  if (describe) {
    std::fputs(guess.c_str(), stdout);
    return 0;
  }
  std::printf("robot %s (%s): no robot description beside it\n", m.name().c_str(), path.c_str());
  std::printf("links %zu, joints %zu, degrees of freedom %d actuated + 6 floating base\n", m.links().size(),
              m.joints().size(), m.nq());
  std::printf("mass %.3f kg\n\n%s\n", m.mass(), describeTree(m).c_str());
  std::printf("a starter description (robot-info %s --describe > ROBOT.yaml writes it):\n\n%s", path.c_str(),
              guess.c_str());
  return 0;
}

}  // namespace

int robotInfo(const std::string& path, bool describe) {
  std::filesystem::path yaml(path);
  if (yaml.extension() == ".urdf") {
    yaml.replace_extension(".yaml");
    if (!std::filesystem::exists(yaml) || describe) return bareUrdf(path, describe);
  } else if (describe) {
    const RobotDescription r = loadRobot(path);
    return bareUrdf(r.urdf_path, true);
  }
  const RobotDescription r = loadRobot(path);
  const auto& m = r.model;
  walker::RobotData d(m);
  walker::forwardKinematics(m, r.half_sitting_base, r.half_sitting, d);
  const Eigen::Vector3d com = walker::centerOfMass(m, d);
  std::printf("robot %s (%s)\n", m.name().c_str(), r.urdf_path.c_str());
  std::printf("links %zu, joints %zu, degrees of freedom %d actuated + 6 floating base\n", m.links().size(),
              m.joints().size(), m.nq());
  std::printf("mass %.3f kg\n", m.mass());
  std::printf("half-sitting CoM (%.4f, %.4f, %.4f) m above the middle of the soles\n", com.x(), com.y(), com.z());
  double top = 0;
  for (size_t k = 0; k < m.links().size(); ++k)
    for (const auto& g : m.links()[k].visuals) {
      const Eigen::Vector3d c = d.pose[k] * g.origin.translation();
      top = std::max(top, c.z() + (g.kind == walker::Geometry::Kind::Box ? g.size.z() / 2 : g.radius));
    }
  std::printf("height in half-sitting %.3f m\n", top);
  std::printf("trunk %s%s%s\n", r.trunk.c_str(), r.camera.empty() ? "" : ", camera ", r.camera.c_str());
  for (int f = 0; f < 2; ++f) {
    const auto& s = r.feet[f];
    const Eigen::Vector3d c = r.sole(f, d).pose.translation();
    std::printf("%s foot %s: sole %.3f x %.3f m, sole centre (%.3f, %.3f, %.3f) in the foot frame, at (%.3f, %.3f)\n",
                f == 0 ? "left" : "right", s.link.c_str(), s.length, s.width, s.center.x(), s.center.y(),
                s.center.z(), c.x(), c.y());
  }
  std::printf("\ncollides with the ground as (links not named: nothing):\n");
  for (size_t l = 0; l < r.physics.shapes.size(); ++l)
    if (!r.physics.shapes[l].empty())
      std::printf("  %-20s %s\n", m.links()[l].name.c_str(), walker::describe(r.physics.shapes[l]).c_str());
  for (const auto& j : m.joints())
    if (!j.mimic_of.empty())
      std::printf("mimic joint %s: follows %s in the URDF; held at %.4g (not actuated)\n", j.name.c_str(),
                  j.mimic_of.c_str(), j.mimic_offset);
  std::printf("\n%-20s %-10s %9s %9s %8s %8s %9s\n", "joint", "type", "lower", "upper", "effort", "vel", "half-sit");
  for (int k = 0; k < m.nq(); ++k) {
    const auto& j = m.qJoint(k);
    const char* type = j.type == walker::RobotJoint::Type::Revolute     ? "revolute"
                       : j.type == walker::RobotJoint::Type::Continuous ? "continuous"
                                                                        : "prismatic";
    std::printf("%-20s %-10s %9.3f %9.3f %8.1f %8.2f %9.3f\n", j.name.c_str(), type, j.lower, j.upper, j.effort,
                j.velocity, r.half_sitting[k]);
  }
  return 0;
}

}  // namespace walksim
