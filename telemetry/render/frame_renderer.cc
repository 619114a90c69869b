#include "telemetry/render/frame_renderer.h"

#include "walker/mpc/input_error.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/aruco.hpp>

#include "telemetry/render/overlay.h"

namespace telemetry {
namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

Eigen::Isometry3d flatPose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// The angle from a to b, in (-pi, pi].
double angleTo(double a, double b) { return std::atan2(std::sin(b - a), std::cos(b - a)); }

}  // namespace

bool FrameRenderer::knownCamera(const std::string& name) {
  return name == "follow" || name == "side" || name == "top" || name == "camera" || name == "fixed";
}

FrameRenderer::FrameRenderer(const ViewOptions& o, const walksim::RobotDescription* robot, double foot_length,
                             double foot_width)
    : o_(o), robot_(robot), foot_length_(foot_length), foot_width_(foot_width), gl_(o.width, o.height, o.samples) {
  if (!knownCamera(o_.camera))
    throw walker::OptionError("camera", o_.camera, "expected follow, side, top or camera");
  if (o_.camera == "camera" && (!robot_ || robot_->camera.empty()))
    throw walker::OptionError("camera", "camera", "the robot description names no camera link");
  if (!(o_.fov_deg > 1 && o_.fov_deg < 170)) throw walker::OptionError("field of view", "", "expected 1 to 170 degrees");
  if (robot_) {
    visuals_ = std::make_unique<RobotVisuals>(robot_->model, robot_->urdf_path, scene_);
    data_ = std::make_unique<walker::RobotData>(robot_->model);
  }
  cam_.width = o_.width;
  cam_.height = o_.height;
  cam_.fov_y = o_.fov_deg * M_PI / 180.0;
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::placeCamera(const FrameState& f) {
  const Eigen::Vector2d c = f.measured ? f.meas_com.head<2>() : f.com.head<2>();
  const double yaw = f.measured ? f.meas_trunk_yaw : f.trunk_yaw;
  // the cameras frame the robot at its size: drawn for our humanoid (CoM kDrawnForComHeight
  // up), placed in proportion for another (the 0.6 m robot's CoM is 0.30 m up)
  constexpr double kDrawnForComHeight = 0.81;
  const double k = f.com.z() > 0 ? std::clamp(f.com.z() / kDrawnForComHeight, 0.25, 4.0) : 1.0;
  const Eigen::Vector3d focus(c.x(), c.y(), 0.7 * k);
  if (last_t_ < 0 || f.t <= last_t_) {
    target_ = focus;
    heading_ = yaw;
  } else {  // the camera follows with a lag: no shake from the sway of each step
    const double dt = f.t - last_t_;
    target_ += (1.0 - std::exp(-dt / 0.5)) * (focus - target_);
    heading_ += (1.0 - std::exp(-dt / 1.5)) * angleTo(heading_, yaw);
  }
  last_t_ = f.t;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(heading_, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (o_.camera == "follow") {
    cam_.pose = lookAt(target_ + k * (R * Eigen::Vector3d(1.9, -2.7, 0.6)), target_ - k * Eigen::Vector3d(0, 0, 0.2));
  } else if (o_.camera == "side") {
    cam_.pose = lookAt(target_ + k * Eigen::Vector3d(0, -3.8, 0.0), target_);
  } else if (o_.camera == "top") {
    const Eigen::Vector3d ground(target_.x(), target_.y(), 0.0);
    cam_.pose = lookAt(ground + k * Eigen::Vector3d(0, 0, 6.0), ground, Eigen::Vector3d::UnitX());
  } else if (o_.camera == "fixed") {
    cam_.pose = o_.pose;
  } else {  // the head camera: its link's x forward and z up, as an optical frame
    cam_.pose = opticalFromLink(data_->pose[robot_->model.linkIndex(robot_->camera)]);
  }
}

// A marker: its black cells (OpenCV's own drawing of it, a cell a pixel) just before a white
// board with a quiet zone of 0.4 of its size all round (a narrower one, dark against the sky,
// is taken for the marker by the detector), on a grey post to the ground.
void FrameRenderer::worldItems(double t) {
  if (!world_) return;
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat cells;
  for (const walksim::Marker& m : world_->markers) {
    const Eigen::Isometry3d T = m.pose();
    const Eigen::Vector3d n = T.linear().col(2);
    SceneItem board;
    board.pose = T;
    board.pose.translation() -= 0.006 * n;
    board.scale = Eigen::Vector3d(1.8 * m.size, 1.8 * m.size, 0.01);
    board.rgba = Eigen::Vector4f(0.97f, 0.97f, 0.97f, 1.0f);
    solid_.push_back(board);
    const double bottom = m.centre.z() - 0.9 * m.size;
    if (bottom > 0.01) {
      SceneItem post;
      post.pose = Eigen::Isometry3d::Identity();
      post.pose.linear() = T.linear();
      post.pose.translation() = Eigen::Vector3d(m.centre.x(), m.centre.y(), 0.5 * bottom) - 0.03 * n;
      post.scale = Eigen::Vector3d(0.04, bottom, 0.04);
      post.rgba = Eigen::Vector4f(0.45f, 0.45f, 0.48f, 1.0f);
      solid_.push_back(post);
    }
    cv::aruco::drawMarker(dict, m.id, 6, cells, 1);
    const double cell = m.size / 6.0;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        if (cells.at<unsigned char>(r, c) > 127) continue;
        SceneItem it;
        it.pose = T;
        it.pose.translation() = T * Eigen::Vector3d((c + 0.5) * cell - 0.5 * m.size, 0.5 * m.size - (r + 0.5) * cell, 0.0005);
        it.scale = Eigen::Vector3d(cell, cell, 0.001);
        it.rgba = Eigen::Vector4f(0.02f, 0.02f, 0.02f, 1.0f);
        it.shadow = false;
        solid_.push_back(it);
      }
  }
  for (const walksim::Box& b : world_->boxes) {
    SceneItem it;
    it.pose = b.poseAt(t);
    it.scale = b.size;
    it.rgba = Eigen::Vector4f(0.62f, 0.50f, 0.38f, 1.0f);
    solid_.push_back(it);
  }
}

void FrameRenderer::sceneItems(const FrameState& f, const std::vector<FrameStep>& steps) {
  flat_.clear();
  solid_.clear();
  const Eigen::Vector3d sole(foot_length_, foot_width_, 0.001);
  for (const FrameStep& s : steps) {
    if (s.t_touchdown > f.t + 1e-9) continue;
    SceneItem it;
    it.pose = flatPose(s.x, s.y, 0.0006, s.yaw);
    it.scale = sole;
    it.rgba = s.left ? Eigen::Vector4f(0.20f, 0.40f, 0.95f, 0.40f) : Eigen::Vector4f(0.20f, 0.70f, 0.30f, 0.40f);
    flat_.push_back(it);
  }
  for (int k = 0; k < f.next_count; ++k) {  // the MPC's preview: the next step bright, the one after pale
    SceneItem it;
    it.pose = flatPose(f.next[k].x, f.next[k].y, 0.0008, f.next[k].yaw);
    it.scale = sole;
    it.rgba = k == 0 ? Eigen::Vector4f(1.0f, 0.55f, 0.05f, 0.60f) : Eigen::Vector4f(1.0f, 0.80f, 0.30f, 0.40f);
    flat_.push_back(it);
  }
  worldItems(f.t);
  if (visuals_) {
    visuals_->items(data_->pose, solid_);
    return;
  }
  // open loop: the planned soles and the CoM
  for (int k = 0; k < 2; ++k) {
    SceneItem it;
    it.pose = flatPose(f.foot[k].x, f.foot[k].y, f.foot[k].z + 0.01, f.foot[k].yaw);
    it.scale = Eigen::Vector3d(foot_length_, foot_width_, 0.02);
    it.rgba = k == 0 ? Eigen::Vector4f(0.25f, 0.40f, 0.80f, 1.0f) : Eigen::Vector4f(0.25f, 0.65f, 0.35f, 1.0f);
    solid_.push_back(it);
  }
  SceneItem com;
  com.shape = SceneRenderer::kSphere;
  com.pose = flatPose(f.com.x(), f.com.y(), f.com.z(), 0.0);
  com.scale = Eigen::Vector3d::Constant(0.04);
  com.rgba = Eigen::Vector4f(0.85f, 0.15f, 0.15f, 1.0f);
  solid_.push_back(com);
}

void FrameRenderer::draw(const FrameState& f, const FrameHistory& history, const std::vector<FrameStep>& steps,
                         cv::Mat& out) {
  const auto t0 = Clock::now();
  if (robot_ && f.q.size() == robot_->model.nq()) walker::forwardKinematics(robot_->model, f.base(), f.q, *data_);
  placeCamera(f);
  sceneItems(f, steps);
  gl_.begin();
  scene_.draw(cam_, flat_, solid_);
  gl_.finish();
  const auto t1 = Clock::now();
  gl_.readBack(out);
  const auto t2 = Clock::now();
  if (o_.overlays) {
    drawGroundOverlay(out, cam_, f, history, steps, foot_length_, foot_width_);
    drawTopView(out, f, history, steps, foot_length_, foot_width_);
    drawHud(out, f);
  }
  const auto t3 = Clock::now();
  times_.render += ms(t0, t1);
  times_.readback += ms(t1, t2);
  times_.overlay += ms(t2, t3);
  ++times_.frames;
}

}  // namespace telemetry
