#include "walker/robot/mesh.h"
#include "telemetry/render/gl_context.h"
#include "telemetry/render/scene.h"

namespace telemetry {

std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path, const walker::PackageDirs& packages) {
  try {
    return walker::resolveMeshPath(uri, urdf_path, packages);
  } catch (const walker::MeshError& e) {
    throw RenderError(e.what());
  }
}

MeshData loadMesh(const std::string& path) {
  try {
    return MeshData{walker::loadMesh(path).vertices};
  } catch (const walker::MeshError& e) {
    throw RenderError(e.what());
  }
}

RobotVisuals::RobotVisuals(const walker::RobotModel& model, const std::string& urdf_path, SceneRenderer& scene,
                           const walker::PackageDirs& packages)
    : m_(model) {
  std::map<std::string, int> loaded;  // one upload per file
  for (const auto& link : m_.links())
    for (const auto& g : link.visuals) {
      int shape = -1;
      if (g.kind == walker::Geometry::Kind::Mesh) {
        const std::string path = resolveMeshPath(g.mesh, urdf_path, packages);
        auto it = loaded.find(path);
        if (it == loaded.end()) it = loaded.emplace(path, scene.addMesh(loadMesh(path))).first;
        shape = it->second;
      }
      mesh_shape_.push_back(shape);
    }
}

void RobotVisuals::items(const std::vector<Eigen::Isometry3d>& pose, std::vector<SceneItem>& out) const {
  size_t k = 0;
  for (size_t l = 0; l < m_.links().size(); ++l)
    for (const auto& g : m_.links()[l].visuals) {
      SceneItem it;
      it.pose = pose[l] * g.origin;
      it.rgba = g.rgba.cast<float>();
      switch (g.kind) {
        case walker::Geometry::Kind::Box:
          it.shape = SceneRenderer::kBox;
          it.scale = g.size;
          break;
        case walker::Geometry::Kind::Cylinder:
          it.shape = SceneRenderer::kCylinder;
          it.scale = {g.radius, g.radius, g.length};
          break;
        case walker::Geometry::Kind::Sphere:
          it.shape = SceneRenderer::kSphere;
          it.scale = Eigen::Vector3d::Constant(g.radius);
          break;
        case walker::Geometry::Kind::Mesh:
          it.shape = mesh_shape_[k];
          it.scale = g.scale;
          break;
      }
      out.push_back(it);
      ++k;
    }
}

}  // namespace telemetry
