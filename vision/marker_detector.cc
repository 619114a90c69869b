#include "vision/marker_detector.h"

#include <cmath>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vision {

Intrinsics Intrinsics::fromHorizontalFov(int width, int height, double hfov) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

struct MarkerDetector::Impl {
  cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  cv::Mat grey;
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners, rejected;
  Impl() {
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    params->minMarkerDistanceRate = 0.02;  // the board's edge, a quiet zone away, is another candidate
  }
};

MarkerDetector::MarkerDetector() : impl_(new Impl) {}
MarkerDetector::~MarkerDetector() { delete impl_; }

void MarkerDetector::detect(const cv::Mat& image, const Intrinsics& k, double size, std::vector<MarkerSighting>& out) {
  Impl& m = *impl_;
  out.clear();
  if (image.channels() == 3) cv::cvtColor(image, m.grey, cv::COLOR_BGR2GRAY);
  else m.grey = image;
  cv::aruco::detectMarkers(m.grey, m.dict, m.corners, m.ids, m.params, m.rejected);
  // OpenCV's pixel (u, v) is centred on u + 0.5 of the renderer's coordinates
  const cv::Matx33d K(k.fx, 0, k.cx - 0.5, 0, k.fy, k.cy - 0.5, 0, 0, 1);
  const double h = 0.5 * size;
  const std::vector<cv::Point3d> square = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};  // IPPE_SQUARE's order
  for (size_t i = 0; i < m.ids.size(); ++i) {
    cv::Vec3d rvec, tvec;
    if (!cv::solvePnP(square, m.corners[i], K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE)) continue;
    cv::solvePnPRefineLM(square, m.corners[i], K, cv::noArray(), rvec, tvec);
    std::vector<cv::Point2d> back;
    cv::projectPoints(square, rvec, tvec, K, cv::noArray(), back);
    MarkerSighting s;
    s.id = m.ids[i];
    double err = 0;
    for (int c = 0; c < 4; ++c) {
      s.corners[c] = Eigen::Vector2d(m.corners[i][c].x, m.corners[i][c].y);
      err += std::pow(back[c].x - m.corners[i][c].x, 2) + std::pow(back[c].y - m.corners[i][c].y, 2);
    }
    s.reprojection_px = std::sqrt(err / 4);
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s.camera_T_marker.linear()(r, c) = R(r, c);
    s.camera_T_marker.translation() = Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
    out.push_back(s);
  }
}

bool MarkerDetector::find(const cv::Mat& image, const Intrinsics& k, int id, double size, MarkerSighting& out) {
  std::vector<MarkerSighting> all;
  detect(image, k, size, all);
  for (const MarkerSighting& s : all)
    if (s.id == id) {
      out = s;
      return true;
    }
  return false;
}

}  // namespace vision
