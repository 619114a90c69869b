#include "walker/robot/mesh.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace walker {
namespace {

namespace fs = std::filesystem;

// Whether folder d holds a package.xml whose <name> is `name`.
bool namesPackage(const fs::path& d, const std::string& name) {
  std::ifstream in(d / "package.xml");
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  std::smatch m;
  const std::string xml = ss.str();
  static const std::regex kName("<name>\\s*([^<\\s]+)\\s*</name>");
  return std::regex_search(xml, m, kName) && m[1] == name;
}

std::string packageDir(const std::string& name, const std::string& urdf_path, const PackageDirs& packages) {
  if (auto it = packages.find(name); it != packages.end()) return it->second;
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream ss(rpp);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty() && fs::is_directory(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  }
  for (fs::path d = fs::absolute(urdf_path).parent_path(); !d.empty(); d = d.parent_path()) {
    if (d.filename() == name || namesPackage(d, name)) return d.string();
    if (fs::is_directory(d / name)) return (d / name).string();
    if (d == d.parent_path()) break;
  }
  return "";
}

void collect(const aiScene* s, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out) {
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

std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path, const PackageDirs& packages) {
  const std::string pkg = "package://", file = "file://";
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string dir = packageDir(name, urdf_path, packages);
    if (dir.empty())
      throw MeshError(urdf_path, 0, std::string("mesh ") + uri + ": no package '" + name +
                      "' in the robot description's packages, on ROS_PACKAGE_PATH, nor a folder of that name "
                      "(or with a package.xml naming it) above the URDF");
    return (fs::path(dir) / (slash == std::string::npos ? "" : rest.substr(slash + 1))).string();
  }
  const std::string path = uri.rfind(file, 0) == 0 ? uri.substr(file.size()) : uri;
  if (fs::path(path).is_absolute()) return path;
  return (fs::path(urdf_path).parent_path() / path).string();
}

// Whether a COLLADA file says its up axis is y (Blender's export, for one).
bool colladaYUp(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".dae") return false;
  std::ifstream in(path);
  std::string head(8192, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find("<up_axis>Y_UP</up_axis>") != std::string::npos;
}

TriangleMesh loadMesh(const std::string& path) {
  Assimp::Importer importer;
  // normals smoothed across edges under 30 degrees only: a machined part keeps its edges
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 30.0f);
  // A COLLADA file's unit is applied (assimp scales the root). Its up axis is taken as URDF
  // tools take it: Z_UP as authored in the link frame (assimp would turn it to its own y-up),
  // Y_UP turned so that its y points up the link's z.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* s = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                 aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!s || !s->mRootNode) throw MeshError(path, 0, std::string("cannot read the mesh: ") + importer.GetErrorString());
  TriangleMesh out;
  aiMatrix4x4 up;  // identity; for Y_UP a quarter turn about x: (x, y, z) -> (x, -z, y)
  if (colladaYUp(path)) aiMatrix4x4::RotationX(static_cast<float>(M_PI / 2), up);
  collect(s, s->mRootNode, up, out);
  if (out.vertices.empty()) throw MeshError(path, 0, "the mesh has no triangles");
  return out;
}

bool meshBounds(const TriangleMesh& mesh, const Eigen::Vector3d& scale, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo.setConstant(INFINITY);
  hi.setConstant(-INFINITY);
  for (size_t v = 0; v + 2 < mesh.vertices.size(); v += 6) {
    const Eigen::Vector3d p = Eigen::Vector3d(mesh.vertices[v], mesh.vertices[v + 1], mesh.vertices[v + 2]).cwiseProduct(scale);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return lo.x() <= hi.x();
}

}  // namespace walker
