#pragma once
// The 3-D view: a sky gradient, a checkered ground with a metre grid, flat footprints on it,
// and the robot drawn from its URDF's visual geometry (boxes, cylinders, spheres, meshes) in
// its material colours, lit by a sun whose planar shadow falls on the ground. OpenGL 3.3
// core; the caller owns the context (GlContext) and the camera.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walker/robot/mesh.h"
#include "telemetry/render/camera.h"
#include "walker/robot/robot_model.h"

namespace telemetry {

// Triangles with normals, ready for the GPU.
struct MeshData {
  std::vector<float> vertices;  // x, y, z, nx, ny, nz per vertex, three vertices a triangle
};

// A thing in the scene: a unit shape (box of side 1, cylinder and sphere of radius 1 and
// length 1, or a loaded mesh) placed by `pose` and scaled by `scale`.
struct SceneItem {
  int shape = 0;  // SceneRenderer::kBox, kCylinder, kSphere, or a mesh's id
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale{1, 1, 1};
  Eigen::Vector4f rgba{0.8f, 0.8f, 0.8f, 1.0f};
  bool shadow = true;  // casts a shadow
};

class SceneRenderer {
 public:
  static constexpr int kBox = 0, kCylinder = 1, kSphere = 2;
  SceneRenderer();  // needs a current context
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // A mesh uploaded once; returns its shape id.
  int addMesh(const MeshData& mesh);
  // Draws the scene into the bound framebuffer: sky and ground, then the flat items
  // (footprints, drawn blended) and the solid ones with their shadows.
  void draw(const PinholeCamera& cam, const std::vector<SceneItem>& flat, const std::vector<SceneItem>& solid);

 private:
  struct Gpu {
    unsigned vao = 0, vbo = 0;
    int count = 0;
  };
  Gpu upload(const MeshData& m);
  void drawItem(const SceneItem& it, const Eigen::Matrix4f& viewproj, const Eigen::Matrix4d& extra, bool lit);
  unsigned lit_ = 0, background_ = 0;  // programs
  struct Uniforms {  // their locations
    int mvp, model, normal_matrix, color, lit, sun, eye;  // lit_
    int bg_eye, bg_rot, bg_intrinsics;                    // background_
  } u_{};
  Eigen::Matrix4d shadow_;  // the sun's planar projection onto the ground
  unsigned empty_vao_ = 0;
  std::vector<Gpu> shapes_;
};

// The robot's visual geometry at the link poses `pose` (forward kinematics), as scene items;
// meshes are loaded (assimp) and uploaded on first use. Throws RenderError naming a mesh file
// that cannot be read.
class RobotVisuals {
 public:
  // urdf_path: for mesh file names relative to the URDF and package:// URIs.
  RobotVisuals(const walker::RobotModel& model, const std::string& urdf_path, SceneRenderer& scene,
               const walker::PackageDirs& packages = {});
  void items(const std::vector<Eigen::Isometry3d>& pose, std::vector<SceneItem>& out) const;

 private:
  const walker::RobotModel& m_;
  std::vector<int> mesh_shape_;  // per visual (links in order, then their visuals): shape id
};

// Loads a mesh file (STL, DAE, OBJ, ... through assimp) as triangles in its own frame, in
// metres. Throws RenderError naming the file.
MeshData loadMesh(const std::string& path);
// A URDF mesh file name as a path (walker::resolveMeshPath); throws RenderError.
std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path,
                            const walker::PackageDirs& packages = {});

}  // namespace telemetry
