#pragma once
// One video frame: the 3-D view of the robot (or, open loop, of the planned soles and CoM)
// from a camera rig, with the overlays drawn on it through the same camera model, the HUD and
// a picture-in-picture top view. Cameras: follow (a smoothed three-quarter view), side, top,
// and `camera`, the robot description's head camera link (x forward, z up); `fixed` stands
// where it is put. Markers and boxes of the world are drawn too (a marker on a white board on
// a post, its cells from OpenCV's ArUco dictionary).
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/world.h"
#include "walker/robot/robot_description.h"
#include "telemetry/render/camera.h"
#include "telemetry/render/frame.h"
#include "telemetry/render/gl_context.h"
#include "telemetry/render/scene.h"

namespace telemetry {

struct ViewOptions {
  int width = 1280, height = 720;
  double fov_deg = 50.0;           // vertical field of view
  std::string camera = "follow";  // follow, side, top, camera, or fixed (at `pose`)
  int samples = 1;                 // multisampling (anti-aliasing) per pixel
  bool overlays = true;            // false: the 3-D view alone, as a camera sensor sees it
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the fixed camera's optical frame
};

// Wall time of a frame's parts [ms], summed over the frames rendered.
struct FrameTimes {
  double render = 0, readback = 0, overlay = 0;
  int frames = 0;
};

class FrameRenderer {
 public:
  // robot: null open loop (the soles are drawn, foot_length x foot_width). Throws RenderError
  // (no EGL device, a mesh that cannot be read) or std::invalid_argument (an unknown camera,
  // a field of view out of range).
  FrameRenderer(const ViewOptions& o, const walksim::RobotDescription* robot, double foot_length, double foot_width);
  ~FrameRenderer();

  // What stands in the world (markers, boxes), drawn in every frame from now on; null: nothing.
  void setWorld(const walksim::World* world) { world_ = world; }
  // Where the fixed camera (camera: fixed) stands from now on (its optical frame).
  void setFixedPose(const Eigen::Isometry3d& pose) { o_.pose = pose; }
  // Draws frame f into `out` (BGR). The follow camera is smoothed over the frames drawn before.
  void draw(const FrameState& f, const FrameHistory& history, const std::vector<FrameStep>& steps, cv::Mat& out);
  // The camera of the last frame drawn.
  const PinholeCamera& camera() const { return cam_; }
  const FrameTimes& times() const { return times_; }
  const std::string& renderer() const { return gl_.renderer(); }

  static bool knownCamera(const std::string& name);

 private:
  void placeCamera(const FrameState& f);
  void sceneItems(const FrameState& f, const std::vector<FrameStep>& steps);

  ViewOptions o_;
  void worldItems(double t);
  const walksim::RobotDescription* robot_;
  const walksim::World* world_ = nullptr;
  double foot_length_, foot_width_;
  GlContext gl_;
  SceneRenderer scene_;
  std::unique_ptr<RobotVisuals> visuals_;
  std::unique_ptr<walker::RobotData> data_;
  PinholeCamera cam_;
  // the follow camera's smoothed target and heading, and the time of the last frame
  Eigen::Vector3d target_{0, 0, 0};
  double heading_ = 0, last_t_ = -1;
  std::vector<SceneItem> flat_, solid_;
  FrameTimes times_;
};

}  // namespace telemetry
