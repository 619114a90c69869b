#pragma once
// What stands in the world besides the robot and the ground (a session's `world:`): ArUco
// markers printed on white boards, to be seen by the robot's camera, and plain boxes: solid
// obstacles in physics (standing, or sliding at their velocity whatever they meet; the markers'
// boards are not solid). The renderer draws them in the video and in the camera's frames.
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace walksim {

struct Marker {
  int id = 0;                 // in the dictionary (OpenCV's DICT_4X4_50)
  double size = 0.2;          // the printed black square's side [m]
  Eigen::Vector3d centre{0, 0, 1};
  double yaw = 0;             // the direction its printed face looks [rad], about z

  // The marker's frame as OpenCV's ArUco has it: origin at the centre, x to the right and y up
  // as one facing it sees them, z out of the printed face.
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double c = std::cos(yaw), s = std::sin(yaw);
    T.linear().col(0) = Eigen::Vector3d(-s, c, 0);
    T.linear().col(1) = Eigen::Vector3d::UnitZ();
    T.linear().col(2) = Eigen::Vector3d(c, s, 0);
    T.translation() = centre;
    return T;
  }
};

struct Box {
  Eigen::Vector3d size{0.5, 0.5, 1.0};  // [m]
  Eigen::Vector3d centre{0, 0, 0.5};    // at t = 0
  double yaw = 0;  // [rad]
  Eigen::Vector2d velocity{0, 0};       // it slides along the ground [m/s] (an occluder crossing the view)
  Eigen::Vector3d centreAt(double t) const { return centre + Eigen::Vector3d(velocity.x(), velocity.y(), 0) * t; }
  // Its pose at time t: at centreAt(t), turned by yaw about z.
  Eigen::Isometry3d poseAt(double t) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = centreAt(t);
    return T;
  }
};

struct World {
  std::vector<Marker> markers;
  std::vector<Box> boxes;
  bool empty() const { return markers.empty() && boxes.empty(); }
};

}  // namespace walksim
