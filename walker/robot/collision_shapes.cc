#include "walker/robot/collision_shapes.h"

#include <cstdio>
#include <map>
#include <set>

#include <LinearMath/btConvexHullComputer.h>

namespace walker {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// The vertices of the convex hull of a mesh's points (scaled), in the mesh's frame.
std::vector<Eigen::Vector3d> hullOf(const TriangleMesh& mesh, const Eigen::Vector3d& scale) {
  const size_t nv = mesh.vertices.size() / 6;
  std::vector<double> pts(3 * nv);
  for (size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) pts[3 * v + k] = mesh.vertices[6 * v + k] * scale[k];
  btConvexHullComputer hull;
  hull.compute(pts.data(), 3 * sizeof(double), static_cast<int>(nv), 0.0, 0.0);
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < hull.vertices.size(); ++k)
    out.emplace_back(hull.vertices[k].x(), hull.vertices[k].y(), hull.vertices[k].z());
  return out;
}

}  // namespace

std::vector<std::vector<CollisionShape>> collisionShapes(const walker::RobotModel& m, const CollisionSetup& s,
                                                         const int feet[2]) {
  std::vector<std::vector<CollisionShape>> out(m.links().size());
  std::map<std::string, std::vector<Eigen::Vector3d>> hulls;  // per file and scale: one hull
  for (size_t l = 0; l < m.links().size(); ++l) {
    const int foot = static_cast<int>(l) == feet[0] ? 0 : static_cast<int>(l) == feet[1] ? 1 : -1;
    if (foot >= 0 && s.soles[foot].length > 0) {
      const SoleRectangle& r = s.soles[foot];
      CollisionShape c;
      c.kind = CollisionShape::Kind::Box;
      c.size = {r.length, r.width, kSoleThickness};
      c.origin.translation() = r.center + Eigen::Vector3d(0, 0, kSoleThickness / 2);
      c.what = fmt("sole box %.3g x %.3g from the robot description", r.length, r.width);
      out[l].push_back(c);
      continue;  // whatever the URDF's foot geometry
    }
    for (const walker::Geometry& g : m.links()[l].collisions) {
      CollisionShape c;
      c.origin = g.origin;
      switch (g.kind) {
        case walker::Geometry::Kind::Box:
          c.kind = CollisionShape::Kind::Box;
          c.size = g.size;
          c.what = fmt("box %.3g x %.3g x %.3g", g.size.x(), g.size.y(), g.size.z());
          break;
        case walker::Geometry::Kind::Sphere:
          c.kind = CollisionShape::Kind::Sphere;
          c.size.setConstant(g.radius);
          c.what = fmt("sphere r %.3g", g.radius);
          break;
        case walker::Geometry::Kind::Cylinder:
          c.kind = CollisionShape::Kind::Cylinder;
          c.size = {g.radius, g.radius, g.length};
          c.what = fmt("cylinder r %.3g length %.3g", g.radius, g.length);
          break;
        case walker::Geometry::Kind::Mesh: {
          c.kind = CollisionShape::Kind::ConvexHull;
          std::string path;
          try {
            path = resolveMeshPath(g.mesh, s.urdf_path, s.packages);
            const std::string key = path + fmt(" %.17g %.17g %.17g", g.scale.x(), g.scale.y(), g.scale.z());
            auto it = hulls.find(key);
            if (it == hulls.end()) it = hulls.emplace(key, hullOf(loadMesh(path), g.scale)).first;
            c.points = it->second;
          } catch (const MeshError& e) {
            throw MeshError(s.urdf_path, 0, std::string("link '") + m.links()[l].name + "': collision mesh " + g.mesh + ": " + e.what());
          }
          if (c.points.size() < 4)
            throw MeshError(s.urdf_path, 0, std::string("link '") + m.links()[l].name + "': collision mesh " + g.mesh +
                            ": flat or empty, no convex hull");
          c.what = "convex hull of " + g.mesh + " (" + std::to_string(c.points.size()) + " vertices)";
          break;
        }
      }
      out[l].push_back(c);
    }
  }
  return out;
}

void checkVisualMeshes(const walker::RobotModel& m, const CollisionSetup& s) {
  std::set<std::string> read;  // each file once
  for (const auto& link : m.links())
    for (const auto& g : link.visuals) {
      if (g.kind != walker::Geometry::Kind::Mesh) continue;
      try {
        const std::string path = resolveMeshPath(g.mesh, s.urdf_path, s.packages);
        if (read.insert(path).second) loadMesh(path);
      } catch (const MeshError& e) {
        throw MeshError(s.urdf_path, 0, std::string("link '") + link.name + "': visual mesh " + g.mesh + ": " + e.what());
      }
    }
}

std::string describe(const std::vector<CollisionShape>& shapes) {
  std::string s;
  for (const CollisionShape& c : shapes) s += (s.empty() ? "" : ", ") + c.what;
  return s.empty() ? "nothing" : s;
}

}  // namespace walker
