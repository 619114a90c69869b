#pragma once
// What each link of the robot collides with the ground as: the URDF's boxes, spheres and
// cylinders, the convex hull of each collision mesh, and on the two feet -- whatever the URDF
// has there -- a box whose bottom face is the robot description's sole rectangle, so that the
// contact the walker plans with is the contact the physics has.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "walker/robot/mesh.h"
#include "walker/robot/robot_model.h"

namespace walker {

struct SoleRectangle {  // in the foot link's frame, its z axis up; length 0: none given
  double length = 0, width = 0;
  Eigen::Vector3d center{0, 0, 0};
};

struct CollisionSetup {
  std::string urdf_path;   // mesh file names are relative to it (empty: no meshes can be read)
  PackageDirs packages;    // package:// folders, see resolveMeshPath
  SoleRectangle soles[2];  // left, right
};

struct CollisionShape {
  enum class Kind { Box, Sphere, Cylinder, ConvexHull } kind = Kind::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d size{0, 0, 0};       // box: full size; sphere: (r, r, r); cylinder: (r, r, length)
  std::vector<Eigen::Vector3d> points; // convex hull: its vertices, in the shape frame, scaled
  std::string what;                    // as robot-info and run.json say it
};

constexpr double kSoleThickness = 0.03;  // of the sole box above the sole rectangle [m]

// The shapes of every link (model order); feet: the two sole links (left, right). Throws
// MeshError naming the URDF, the link and the mesh when a collision mesh cannot be read.
std::vector<std::vector<CollisionShape>> collisionShapes(const walker::RobotModel& m, const CollisionSetup& s,
                                                         const int feet[2]);
// Reads every visual mesh of the URDF once (the renderer draws them), so that a missing or
// unreadable one is bad input at load, not a failure of --video. Throws MeshError naming the
// URDF, the link and the mesh.
void checkVisualMeshes(const walker::RobotModel& m, const CollisionSetup& s);
// "box 0.22 x 0.14 x 0.03, sphere r 0.05", or "nothing".
std::string describe(const std::vector<CollisionShape>& shapes);

}  // namespace walker
