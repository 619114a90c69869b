#include "telemetry/render/camera.h"

namespace telemetry {

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = pose.inverse() * world;
  if (c.z() < near) return std::nullopt;
  const double f = focal();
  return Eigen::Vector2d(f * c.x() / c.z() + 0.5 * width, f * c.y() / c.z() + 0.5 * height);
}

Eigen::Matrix4f PinholeCamera::viewMatrix() const { return pose.inverse().matrix().cast<float>(); }

Eigen::Matrix4f PinholeCamera::projectionMatrix() const {
  // clip = P * camera point: x_ndc = 2u/w - 1 and y_ndc = 2v/h - 1 (v down: row 0 first in
  // memory), z_ndc from -1 at `near` to 1 at `far`, w = z
  const double f = focal();
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * f / width;
  P(1, 1) = 2.0 * f / height;
  P(2, 2) = (far + near) / (far - near);
  P(2, 3) = -2.0 * far * near / (far - near);
  P(3, 2) = 1.0;
  return P.cast<float>();
}

Eigen::Isometry3d opticalFromLink(const Eigen::Isometry3d& link) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = -link.linear().col(1);  // right
  T.linear().col(1) = -link.linear().col(2);  // down
  T.linear().col(2) = link.linear().col(0);   // forward
  T.translation() = link.translation();
  return T;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();  // forward
  Eigen::Vector3d x = z.cross(up);                         // right
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitX());  // looking along `up`
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

}  // namespace telemetry
