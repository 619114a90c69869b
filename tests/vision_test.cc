// The camera's perception: a marker's pose from frames the renderer draws from known camera
// poses, against the truth the world says (issue: within 1 cm and 1 degree at 1.5 m).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "telemetry/render/camera.h"
#include "telemetry/render/frame_renderer.h"
#include "vision/marker_detector.h"

namespace {

using walksim::Marker;

// The camera's optical frame at `eye` looking at `target`.
Eigen::Isometry3d looking(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  return telemetry::lookAt(eye, target);
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

class MarkerPose : public ::testing::Test {
 protected:
  void SetUp() override {
    marker_.id = 7;
    marker_.size = 0.3;
    marker_.centre = Eigen::Vector3d(3.0, 0.5, 1.2);
    marker_.yaw = M_PI;  // its face looks back along -x, at the cameras
    world_.markers.push_back(marker_);
    k_ = vision::Intrinsics::fromHorizontalFov(640, 480, 60.0 * M_PI / 180.0);
  }
  // The frame the camera at `pose` sees.
  cv::Mat see(const Eigen::Isometry3d& pose) {
    telemetry::ViewOptions v;
    v.width = k_.width;
    v.height = k_.height;
    v.fov_deg = k_.verticalFov() * 180.0 / M_PI;
    v.camera = "fixed";
    v.overlays = false;
    v.samples = 8;  // a camera integrates each pixel: edges come out grey in proportion
    v.pose = pose;
    telemetry::FrameRenderer r(v, nullptr, 0.2, 0.1);
    r.setWorld(&world_);
    walksim::FrameState f;
    f.com = Eigen::Vector3d(0, 0, -10);  // nothing of the robot in view
    f.foot[0].z = f.foot[1].z = -10;
    cv::Mat image;
    r.draw(f, {}, {}, image);
    return image;
  }
  Marker marker_;
  walksim::World world_;
  vision::Intrinsics k_;
};

TEST_F(MarkerPose, FromRenderedFramesOfKnownCameraPosesWithinOneCentimetreAndOneDegreeAtOneAndAHalfMetres) {
  const Eigen::Vector3d c = marker_.centre;
  // 1.5 m from the marker: straight on, off to each side, from above and below, turned
  const std::vector<Eigen::Isometry3d> cameras = {
      looking(c + Eigen::Vector3d(-1.5, 0, 0), c),
      looking(c + Eigen::Vector3d(-1.5 * std::cos(0.5), 1.5 * std::sin(0.5), 0), c),
      looking(c + Eigen::Vector3d(-1.5 * std::cos(0.6), -1.5 * std::sin(0.6), 0), c),
      looking(c + Eigen::Vector3d(-1.45, 0.1, -0.35), c),
      looking(c + Eigen::Vector3d(-1.4, -0.2, 0.45), c + Eigen::Vector3d(0, 0.3, -0.1)),  // the marker off centre
      looking(c + Eigen::Vector3d(-1.5, 0, 0), c + Eigen::Vector3d(0, -0.4, 0.2)),
  };
  vision::MarkerDetector detector;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const cv::Mat image = see(cameras[i]);
    vision::MarkerSighting s;
    ASSERT_TRUE(detector.find(image, k_, marker_.id, marker_.size, s)) << "camera " << i << ": the marker is not found";
    const Eigen::Isometry3d truth = cameras[i].inverse() * marker_.pose();
    const double dp = (s.camera_T_marker.translation() - truth.translation()).norm();
    const double da = angleBetween(s.camera_T_marker.linear(), truth.linear()) * 180.0 / M_PI;
    EXPECT_LT(dp, 0.01) << "camera " << i << ": position off by " << dp << " m";
    EXPECT_LT(da, 1.0) << "camera " << i << ": orientation off by " << da << " degrees";
    EXPECT_LT(s.reprojection_px, 1.0) << "camera " << i;
  }
}

TEST_F(MarkerPose, AMarkerOutOfViewOrOfAnotherIdIsNotFound) {
  vision::MarkerDetector detector;
  vision::MarkerSighting s;
  const Eigen::Vector3d c = marker_.centre;
  EXPECT_FALSE(detector.find(see(looking(c + Eigen::Vector3d(-1.5, 0, 0), c + Eigen::Vector3d(0, 3, 0))), k_, 7, 0.3, s));
  EXPECT_FALSE(detector.find(see(looking(c + Eigen::Vector3d(-1.5, 0, 0), c)), k_, 8, 0.3, s));
  // from behind the board: its back is plain
  EXPECT_FALSE(detector.find(see(looking(c + Eigen::Vector3d(1.5, 0, 0), c)), k_, 7, 0.3, s));
}

}  // namespace
