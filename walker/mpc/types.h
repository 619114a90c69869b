#pragma once
// Small value types shared by the walker's parts.
#include <cmath>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

namespace walker {

// Standard gravity [m/s^2]: WalkerParams::g's default, the one value of gravity a run has (the
// plan's LIPM, the static torques, the stabiliser and the physics all take WalkerParams::g).
inline constexpr double kStandardGravity = 9.81;

enum class Foot : int { Left = 0, Right = 1 };
inline Foot other(Foot f) { return f == Foot::Left ? Foot::Right : Foot::Left; }
inline std::string_view name(Foot f) { return f == Foot::Left ? "left" : "right"; }

// The feet on the ground: both, or the left or the right alone (trace.csv's `phase`).
enum class Phase : int { Double = 0, Left = 1, Right = 2 };
inline std::string_view name(Phase p) { return p == Phase::Double ? "double" : p == Phase::Left ? "left" : "right"; }
inline bool single(Phase p) { return p != Phase::Double; }
inline Foot stance(Phase p) { return p == Phase::Right ? Foot::Right : Foot::Left; }  // single support
// +1 for the left foot, -1 for the right: the side a foot lies on in its partner's frame.
inline double side(Foot f) { return f == Foot::Left ? 1.0 : -1.0; }

// Velocity reference in the trunk's heading frame (what a teleoperator means by "forward").
struct VelocityCommand {
  double vx = 0.0;  // forward [m/s]
  double vy = 0.0;  // leftward [m/s]
  double wz = 0.0;  // yaw rate [rad/s]
  bool isZero() const { return vx == 0.0 && vy == 0.0 && wz == 0.0; }
};

// A foot on the ground: position of the sole centre and yaw.
struct FootPose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

inline Eigen::Matrix2d rot2(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

}  // namespace walker
