#pragma once
// The pinhole camera model shared by the 3-D renderer and the overlays drawn on its images, so
// that a point drawn by OpenCV lands on the pixel where OpenGL put the same point.
// Camera frame (OpenCV's optical frame): x right, y down, z forward. Pixel (u, v): origin at
// the image's top-left corner, pixel k covering [k, k+1).
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace telemetry {

struct PinholeCamera {
  int width = 1280, height = 720;
  double fov_y = 50.0 * M_PI / 180.0;  // vertical field of view [rad]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // camera (optical) frame in the world
  double near = 0.05, far = 200.0;  // clipping distances [m]

  double focal() const { return 0.5 * height / std::tan(0.5 * fov_y); }  // [px]
  // The pixel of a world point; none behind the near plane.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world) const;
  // OpenGL's view and projection matrices (column-major, as glUniformMatrix4fv wants them)
  // for this camera; the image comes out with its top row first in memory (glReadPixels order).
  Eigen::Matrix4f viewMatrix() const;
  Eigen::Matrix4f projectionMatrix() const;
};

// A camera link's frame (x forward, z up, as URDFs have it) as the optical frame it carries.
Eigen::Isometry3d opticalFromLink(const Eigen::Isometry3d& link);

// The camera at `eye` looking at `target`, the image's up along `up` (projected).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace telemetry
