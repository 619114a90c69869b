#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "telemetry/render/gl_context.h"
#include "telemetry/render/scene.h"

namespace telemetry {
namespace {

namespace fs = std::filesystem;

// The folder of package NAME: on ROS_PACKAGE_PATH, else a folder NAME (or one whose
// package.xml names it) at or above the URDF's.
std::string packageDir(const std::string& name, const std::string& urdf_path) {
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream ss(rpp);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty() && fs::is_directory(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  }
  for (fs::path d = fs::absolute(urdf_path).parent_path(); !d.empty(); d = d.parent_path()) {
    if (d.filename() == name) return d.string();
    if (fs::is_directory(d / name)) return (d / name).string();
    if (d == d.parent_path()) break;
  }
  return "";
}

void collect(const aiScene* s, const aiNode* node, const aiMatrix4x4& parent, MeshData& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  aiMatrix3x3 R(T);
  R.Inverse().Transpose();
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* m = s->mMeshes[node->mMeshes[k]];
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned i = 0; i < 3; ++i) {
        const unsigned v = face.mIndices[i];
        const aiVector3D p = T * m->mVertices[v];
        aiVector3D n = m->mNormals ? R * m->mNormals[v] : aiVector3D(0, 0, 1);
        n.Normalize();
        out.vertices.insert(out.vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
      }
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(s, node->mChildren[c], T, out);
}

}  // namespace

std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path) {
  const std::string pkg = "package://", file = "file://";
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string dir = packageDir(name, urdf_path);
    if (dir.empty())
      throw RenderError(urdf_path + ": mesh " + uri + ": no package '" + name +
                        "' on ROS_PACKAGE_PATH nor a folder of that name above the URDF");
    return (fs::path(dir) / (slash == std::string::npos ? "" : rest.substr(slash + 1))).string();
  }
  const std::string path = uri.rfind(file, 0) == 0 ? uri.substr(file.size()) : uri;
  if (fs::path(path).is_absolute()) return path;
  return (fs::path(urdf_path).parent_path() / path).string();
}

MeshData loadMesh(const std::string& path) {
  Assimp::Importer importer;
  // normals smoothed across edges under 30 degrees only: a machined part keeps its edges
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 30.0f);
  // COLLADA files carry their unit and up axis: assimp applies them to the root transform
  const aiScene* s = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                 aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!s || !s->mRootNode) throw RenderError(path + ": cannot read the mesh: " + importer.GetErrorString());
  MeshData out;
  collect(s, s->mRootNode, aiMatrix4x4(), out);
  if (out.vertices.empty()) throw RenderError(path + ": the mesh has no triangles");
  return out;
}

RobotVisuals::RobotVisuals(const walker::RobotModel& model, const std::string& urdf_path, SceneRenderer& scene)
    : m_(model) {
  std::map<std::string, int> loaded;  // one upload per file
  for (const auto& link : m_.links())
    for (const auto& g : link.visuals) {
      int shape = -1;
      if (g.kind == walker::Geometry::Kind::Mesh) {
        const std::string path = resolveMeshPath(g.mesh, urdf_path);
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
