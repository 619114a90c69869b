#include "walker/robot/description_writer.h"

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "walker/robot/mesh.h"
#include "walker/robot/robot_description.h"

namespace walksim {
namespace {

using walker::Geometry;
using walker::RobotJoint;
using walker::RobotModel;

bool hasChildren(const RobotModel& m, int link) {
  for (const auto& j : m.joints())
    if (j.parent == link) return true;
  return false;
}

const char* kindName(Geometry::Kind k) {
  switch (k) {
    case Geometry::Kind::Box: return "box";
    case Geometry::Kind::Cylinder: return "cylinder";
    case Geometry::Kind::Sphere: return "sphere";
    case Geometry::Kind::Mesh: return "mesh";
  }
  return "?";
}

// The lowest point of a geometry in the world frame at q = 0 (pose: its link's).
double lowest(const Geometry& g, const Eigen::Isometry3d& pose) {
  const Eigen::Isometry3d T = pose * g.origin;
  if (g.kind == Geometry::Kind::Box) {
    double z = INFINITY;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1 ? 0.5 : -0.5) * g.size.x(), (c & 2 ? 0.5 : -0.5) * g.size.y(),
                                   (c & 4 ? 0.5 : -0.5) * g.size.z());
      z = std::min(z, (T * corner).z());
    }
    return z;
  }
  const double r = g.kind == Geometry::Kind::Sphere ? g.radius : g.kind == Geometry::Kind::Cylinder ? g.radius + g.length / 2 : 0;
  return T.translation().z() - r;
}

double lowestOf(const walker::RobotLink& l, const Eigen::Isometry3d& pose) {
  double z = INFINITY;
  for (const auto* gs : {&l.collisions, &l.visuals})
    for (const auto& g : *gs) z = std::min(z, lowest(g, pose));
  return std::isfinite(z) ? z : pose.translation().z();
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::abs(v) < 5e-5 ? 0.0 : v);
  return buf;
}

}  // namespace

std::string describeTree(const RobotModel& m) {
  std::ostringstream out;
  out << "tree (link: mass, collides as; joints: type, axis):\n";
  std::vector<int> depth(m.links().size(), 0);
  for (size_t k = 0; k < m.links().size(); ++k) {
    const auto& l = m.links()[k];
    std::string joint;
    if (l.parent_joint >= 0) {
      const RobotJoint& j = m.joints()[l.parent_joint];
      depth[k] = depth[j.parent] + 1;
      const char* type = j.type == RobotJoint::Type::Revolute     ? "revolute"
                         : j.type == RobotJoint::Type::Continuous ? "continuous"
                         : j.type == RobotJoint::Type::Prismatic  ? "prismatic"
                                                                  : "fixed";
      joint = " <- " + j.name + " (" + type +
              (!j.mimic_of.empty()                ? ": mimics " + j.mimic_of + ", held at " + num(j.mimic_offset) + ")"
               : j.type == RobotJoint::Type::Fixed ? ")"
                                                   : ", axis " + num(j.axis.x()) + " " + num(j.axis.y()) + " " + num(j.axis.z()) + ")");
    }
    std::string collides;
    for (const auto& g : l.collisions)
      collides += (collides.empty() ? "" : " + ") +
                  (g.kind == Geometry::Kind::Mesh ? "the convex hull of " + g.mesh : std::string(kindName(g.kind)));
    if (collides.empty()) collides = "nothing";
    out << std::string(2 * depth[k], ' ') << l.name << ": " << num(l.mass) << " kg, collides as " << collides << joint
        << "\n";
  }
  return out.str();
}

namespace {
// The bottom face of a mesh's bounding box (scaled) in the link frame, as a box geometry; false
// if the mesh cannot be read.
bool meshBox(const Geometry& g, const std::string& urdf_path, Geometry& box) {
  try {
    Eigen::Vector3d lo, hi;
    if (!walker::meshBounds(walker::loadMesh(walker::resolveMeshPath(g.mesh, urdf_path)), g.scale, lo, hi)) return false;
    box = g;
    box.kind = Geometry::Kind::Box;
    box.size = hi - lo;
    box.origin = g.origin * Eigen::Translation3d((lo + hi) / 2);
    return true;
  } catch (const walker::MeshError&) {
    return false;
  }
}
}  // namespace

std::string guessDescription(const RobotModel& m, const std::string& urdf_path) {
  const std::string urdf_file_name = std::filesystem::path(urdf_path).filename().string();
  walker::RobotData d(m);
  walker::forwardKinematics(m, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(m.nq()), d);
  // the feet: the lowest leaf link on each side of the root
  int foot[2] = {-1, -1};
  double low[2] = {INFINITY, INFINITY};
  for (size_t k = 1; k < m.links().size(); ++k) {
    if (hasChildren(m, static_cast<int>(k))) continue;
    const double y = d.pose[k].translation().y(), z = lowestOf(m.links()[k], d.pose[k]);
    const int side = y > 0 ? 0 : 1;
    if (std::abs(y) > 1e-4 && z < low[side] - 1e-6) low[side] = z, foot[side] = static_cast<int>(k);
  }
  if (foot[0] < 0 || foot[1] < 0)
    throw walker::RobotModelError(urdf_file_name, 0, "cannot guess the feet (no leaf link on each side of the root)");
  std::ostringstream out;
  out << "# A starter description guessed by walksim robot-info from " << urdf_file_name << ": check every line.\n";
  out << "urdf: " << urdf_file_name << "\ntrunk: " << m.links()[0].name << "\nfeet:\n";
  double side = INFINITY;  // the soles' smaller side
  for (int f = 0; f < 2; ++f) {
    // the sole: the link's lowest box, its bottom face; else a 0.2 x 0.1 m rectangle at the lowest point
    const auto& l = m.links()[foot[f]];
    const Geometry* box = nullptr;
    for (const auto* gs : {&l.collisions, &l.visuals})
      for (const auto& g : *gs)
        if (!box && g.kind == Geometry::Kind::Box) box = &g;
    Geometry from_mesh;  // else the bounding box of its mesh
    for (const auto* gs : {&l.collisions, &l.visuals})
      for (const auto& g : *gs)
        if (!box && g.kind == Geometry::Kind::Mesh && meshBox(g, urdf_path, from_mesh)) box = &from_mesh;
    double length = 0.2, width = 0.1;
    Eigen::Vector3d centre = d.pose[foot[f]].inverse() * Eigen::Vector3d(d.pose[foot[f]].translation().x(),
                                                                          d.pose[foot[f]].translation().y(), low[f]);
    if (box) {
      length = box->size.x();
      width = box->size.y();
      centre = box->origin * Eigen::Vector3d(0, 0, -box->size.z() / 2);
    }
    side = std::min({side, length, width});
    out << "  " << (f == 0 ? "left:  " : "right: ") << "{link: " << l.name << ", sole_length: " << num(length)
        << ", sole_width: " << num(width) << ", sole_center: [" << num(centre.x()) << ", " << num(centre.y()) << ", "
        << num(centre.z()) << "]}" << (box ? (box == &from_mesh ? "   # the bottom of its mesh's bounding box" : "")
                : "   # no box or mesh on this link: measure the sole")
        << "\n";
  }
  // the CoP's margin the run will use (walksim::adaptToRobot): said here, so that the run has
  // nothing to warn of and the user sees what to tune
  const double margin = walker::WalkerParams{}.cop_margin;
  if (!(2 * margin < side))
    out << "walker: {cop_margin: " << num(side / 4) << "}   # a quarter of the soles' smaller side (the default "
        << num(margin) << " m leaves the CoP no room in them)\n";
  // half-sitting: the pitch joints above each sole, from the ankle up
  out << "postures:\n  half_sitting:   # knees bent, sole and trunk level (joints not named are 0)\n";
  // as deep as our humanoid's (0.9 rad): a straighter knee leaves the legs little reach at the
  // CoM's fixed height (the stance knee straightens to its limit at the end of a step)
  const double knee = 0.9;
  for (int f = 0; f < 2; ++f) {
    std::vector<int> pitch;  // joint indices, ankle first
    for (int l = foot[f]; m.parentLink(l) >= 0 && pitch.size() < 3; l = m.parentLink(l)) {
      const int ji = m.links()[l].parent_joint;
      const RobotJoint& j = m.joints()[ji];
      if (j.q >= 0 && j.type != RobotJoint::Type::Prismatic && std::abs(d.axis[ji].y()) > 0.9) pitch.push_back(ji);
    }
    if (pitch.size() < 3) {
      out << "    # no ankle, knee and hip pitch found above " << m.links()[foot[f]].name << ": name the posture\n";
      continue;
    }
    // a positive world-y rotation of the shank (knee) brings the knee forward; hip and ankle
    // take half of it back each, so that the sole and the trunk stay level
    auto sign = [&](int j) { return d.axis[j].y() > 0 ? 1.0 : -1.0; };
    const RobotJoint& kj = m.joints()[pitch[1]];
    double qk = knee * sign(pitch[1]);
    if (qk < kj.lower || qk > kj.upper) qk = -qk;  // the knee bends the other way in this URDF
    const double world = qk * sign(pitch[1]);
    out << "    " << m.joints()[pitch[0]].name << ": " << num(-world / 2 * sign(pitch[0])) << "\n";
    out << "    " << kj.name << ": " << num(qk) << "\n";
    out << "    " << m.joints()[pitch[2]].name << ": " << num(-world / 2 * sign(pitch[2])) << "\n";
  }
  // servo and contact: what a description without them gets (walksim::physicsFor)
  const physics::PhysicsParams ph = walksim::physicsFor(m.mass());
  out << "# servo and contact: without these sections a description gets the same, our humanoid's\n"
      << "# scaled by the mass (" << num(m.mass()) << " kg); edit them here\n";
  out << "servo: {kp_leg: " << num(ph.kp_leg) << ", kd_leg: " << num(ph.kd_leg) << ", kp_other: " << num(ph.kp_other)
      << ", kd_other: " << num(ph.kd_other) << ", motor_damping: " << num(ph.motor_damping) << "}\n";
  out << "contact: {friction: " << num(ph.friction) << ", stiffness: " << num(ph.contact_stiffness)
      << ", damping: " << num(ph.contact_damping) << ", spinning_friction: " << num(ph.spinning_friction) << "}\n";
  return out.str();
}

}  // namespace walksim
