#include "app/robot_info.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "walker/robot/description_reader.h"
#include "walker/robot/description_writer.h"
#include "walker/robot/mesh.h"

namespace walksim {
namespace {

// The robot description of a URDF, as the README says it is found: ROBOT.yaml beside
// ROBOT.urdf, else the one YAML file beside it whose `urdf:` names it; empty when none (or
// when several do, which the bare URDF's message lists).
std::filesystem::path descriptionBeside(const std::string& urdf, std::vector<std::string>* naming = nullptr) {
  namespace fs = std::filesystem;
  fs::path same(urdf);
  same.replace_extension(".yaml");
  if (fs::exists(same)) return same;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(urdf, ec);
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(fs::path(urdf).parent_path().empty() ? "." : fs::path(urdf).parent_path(), ec)) {
    if (e.path().extension() != ".yaml") continue;
    try {
      const YAML::Node root = YAML::LoadFile(e.path().string());
      if (!root.IsMap() || !root["urdf"] || !root["urdf"].IsScalar()) continue;
      if (fs::weakly_canonical(e.path().parent_path() / root["urdf"].as<std::string>(), ec) == target) found.push_back(e.path());
    } catch (const YAML::Exception&) {
      continue;  // not a description
    }
  }
  std::sort(found.begin(), found.end());
  if (naming)
    for (const auto& f : found) naming->push_back(f.string());
  return found.size() == 1 ? found[0] : fs::path();
}

// naming: the descriptions beside it that name it, when more than one does (descriptionBeside)
int bareUrdf(const std::string& path, bool describe, const std::vector<std::string>& naming = {}) {
  const walker::RobotModel m = walker::RobotModel::fromUrdfFile(path);
  const std::string guess = guessDescription(m, path);
  if (describe) {
    std::fputs(guess.c_str(), stdout);
    return 0;
  }
  std::filesystem::path same(path);
  same.replace_extension(".yaml");
  std::printf("robot %s (%s): no robot description beside it (%s, or the one .yaml there whose urdf: names %s)\n",
              m.name().c_str(), path.c_str(), same.filename().string().c_str(),
              std::filesystem::path(path).filename().string().c_str());
  for (const auto& n : naming) std::printf("  %s names it: which one? run robot-info on that file\n", n.c_str());
  std::printf("links %zu, joints %zu, degrees of freedom %d actuated + 6 floating base\n", m.links().size(),
              m.joints().size(), m.nq());
  std::printf("mass %.3f kg\n\n%s\n", m.mass(), describeTree(m).c_str());
  std::printf("a starter description (robot-info %s --describe > ROBOT.yaml writes it):\n\n%s", path.c_str(),
              guess.c_str());
  return 0;
}

// The highest point of a visual at its link's pose: its bounding box's corners (a mesh's from
// its vertices, scaled; one that cannot be read counts as its origin).
double topOf(const walker::Geometry& g, const Eigen::Isometry3d& link, const walker::CollisionSetup& where) {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = lo;
  switch (g.kind) {
    case walker::Geometry::Kind::Box: hi = g.size / 2; break;
    case walker::Geometry::Kind::Sphere: hi.setConstant(g.radius); break;
    case walker::Geometry::Kind::Cylinder: hi = Eigen::Vector3d(g.radius, g.radius, g.length / 2); break;
    case walker::Geometry::Kind::Mesh:
      try {
        if (walker::meshBounds(walker::loadMesh(walker::resolveMeshPath(g.mesh, where.urdf_path, where.packages)),
                               g.scale, lo, hi))
          break;
      } catch (const walker::MeshError&) {
      }
      lo = hi = Eigen::Vector3d::Zero();
      break;
  }
  if (g.kind != walker::Geometry::Kind::Mesh) lo = -hi;
  double top = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
    top = std::max(top, (link * g.origin * corner).z());
  }
  return top;
}

}  // namespace

int robotInfo(const std::string& path, bool describe) {
  std::filesystem::path yaml(path);
  if (yaml.extension() == ".urdf") {
    if (describe) return bareUrdf(path, true);
    std::vector<std::string> naming;
    yaml = descriptionBeside(path, &naming);
    if (yaml.empty()) return bareUrdf(path, false, naming);
  } else if (describe) {
    const RobotDescription r = loadRobot(path);
    return bareUrdf(r.urdf_path, true);
  }
  const RobotDescription r = loadRobot(yaml.string());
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
    for (const auto& g : m.links()[k].visuals) top = std::max(top, topOf(g, d.pose[k], r.physics.collision));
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
  // what `run` makes of it: the walker adapted to the robot (or the error run would stop on),
  // and the warnings it would print
  walker::WalkerParams p = r.walker;
  const std::vector<std::string> warnings = adaptToRobot(r, p, r.walker_keys);  // throws what run would
  std::printf("\nthe walker for it (as run adapts it; a config or the walker: section may say otherwise):\n");
  std::printf("  com_height %.4f m, feet_distance %.4f m, soles %.3f x %.3f m, cop_margin %.3f m\n", p.com_height,
              p.feet_distance, p.foot_length, p.foot_width, p.cop_margin);
  std::printf("  feet turned from the trunk at most %.3f rad inward, %.3f outward (31); steps reach %.3f m forward, "
              "%.3f m sideways (placement polygon)\n",
              p.foot_trunk_angle_in, p.foot_trunk_angle_out, p.placement_x.maxCoeff(), -p.placement_y.minCoeff());
  for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
  return 0;
}

}  // namespace walksim
