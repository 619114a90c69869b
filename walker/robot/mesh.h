#pragma once
// Mesh files of a URDF, for the physics (convex hulls of collision meshes) and the renderer:
// where a mesh URI points, and its triangles (STL, DAE, OBJ, ... through assimp).
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "walker/mpc/input_error.h"

namespace walker {

struct MeshError : walker::InputError {  // bad input (walker/mpc/input_error.h): exit 2
  using walker::InputError::InputError;
  const char* kind() const noexcept override { return "robot error"; }
};

// Package name -> folder, as a robot description's `packages:` gives them.
using PackageDirs = std::map<std::string, std::string>;

// A URDF mesh file name as a path. package://NAME/rest: NAME's folder from `packages`, else on
// ROS_PACKAGE_PATH, else a folder named NAME (or holding a package.xml naming it) at or above
// the URDF's folder. file:// and relative names against the URDF's folder. Throws MeshError
// naming the URDF and the URI when NAME is nowhere.
std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path, const PackageDirs& packages = {});

struct TriangleMesh {
  std::vector<float> vertices;  // x, y, z, nx, ny, nz per vertex, three vertices a triangle [m]
};
// The mesh in its own frame, in metres (a COLLADA file's unit and up axis applied). Throws
// MeshError naming the file.
TriangleMesh loadMesh(const std::string& path);
// The axis-aligned bounds of its vertices, each scaled by `scale`; false when it has none.
bool meshBounds(const TriangleMesh& mesh, const Eigen::Vector3d& scale, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

}  // namespace walker
