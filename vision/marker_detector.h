#pragma once
// Finding a printed ArUco marker in a camera image and its pose: OpenCV's detector
// (DICT_4X4_50), then the square's pose by solvePnP with SOLVEPNP_IPPE_SQUARE, refined by
// Levenberg-Marquardt on the four corners. The camera is a pinhole without distortion, its
// intrinsics as the renderer's (telemetry/render/camera.h): pixel k covers [k, k+1), so
// OpenCV's pixel centres sit half a pixel before the optical axis' (w/2, h/2).
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace vision {

struct Intrinsics {
  int width = 640, height = 480;
  double fx = 554.3, fy = 554.3;  // [px]
  double cx = 320, cy = 240;      // the optical axis in the renderer's pixel coordinates [px]
  // From a horizontal field of view [rad], square pixels.
  static Intrinsics fromHorizontalFov(int width, int height, double hfov);
  double verticalFov() const { return 2.0 * std::atan(0.5 * height / fy); }
};

struct MarkerSighting {
  int id = -1;
  // the marker's frame (x right, y up, z out of its face) in the camera's optical frame
  Eigen::Isometry3d camera_T_marker = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector2d, 4> corners;  // image, OpenCV's pixel coordinates
  double reprojection_px = 0;              // RMS of the corners after the pose
  // A square seen small is ambiguous: IPPE's other pose, the square tilted the other way, fits
  // the corners nearly as well. Its fit [px]; a servo may prefer it when it agrees with the past.
  Eigen::Isometry3d alternative = Eigen::Isometry3d::Identity();
  double alternative_reprojection_px = 1e9;
  double perimeter() const;  // in the image [px]
};

// The sighting of marker `id` (then true): the largest, where the black border's inside, a
// cell in, was taken for a marker too (its pattern decodes to the same id at times).
bool pick(const std::vector<MarkerSighting>& all, int id, MarkerSighting& out);

class MarkerDetector {
 public:
  MarkerDetector();
  ~MarkerDetector();
  MarkerDetector(const MarkerDetector&) = delete;
  MarkerDetector& operator=(const MarkerDetector&) = delete;
  // Every marker of the dictionary in the image (grey or BGR), each with its pose for a
  // printed side of `size` metres.
  void detect(const cv::Mat& image, const Intrinsics& k, double size, std::vector<MarkerSighting>& out);
  // The one marker `id`, if it is in view (then true): pick() of detect().
  bool find(const cv::Mat& image, const Intrinsics& k, int id, double size, MarkerSighting& out);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace vision
