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
  std::vector<MarkerSighting> all;
  Impl() {
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    // a window well inside a cell: the default (5 px, an 11 px search) reaches the border's inner
    // corner on a marker 50 px wide (3 m away), and the marker comes out a cell smaller, farther
    params->cornerRefinementWinSize = 3;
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
  const auto pose = [](const cv::Mat& rvec, const cv::Mat& tvec) {
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) T.linear()(r, c) = R(r, c);
    T.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
    return T;
  };
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat errors;
  for (size_t i = 0; i < m.ids.size(); ++i) {
    // both of IPPE's poses, each refined by Levenberg-Marquardt on the four corners
    if (cv::solvePnPGeneric(square, m.corners[i], K, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE,
                            cv::noArray(), cv::noArray(), errors) < 1)
      continue;
    MarkerSighting s;
    s.id = m.ids[i];
    for (int c = 0; c < 4; ++c) s.corners[c] = Eigen::Vector2d(m.corners[i][c].x, m.corners[i][c].y);
    for (size_t k = 0; k < rvecs.size(); ++k) {
      cv::solvePnPRefineLM(square, m.corners[i], K, cv::noArray(), rvecs[k], tvecs[k]);
      std::vector<cv::Point2d> back;
      cv::projectPoints(square, rvecs[k], tvecs[k], K, cv::noArray(), back);
      double err = 0;
      for (int c = 0; c < 4; ++c) err += std::pow(back[c].x - m.corners[i][c].x, 2) + std::pow(back[c].y - m.corners[i][c].y, 2);
      err = std::sqrt(err / 4);
      if (k == 0) {
        s.camera_T_marker = pose(rvecs[k], tvecs[k]);
        s.reprojection_px = err;
      } else {
        s.alternative = pose(rvecs[k], tvecs[k]);
        s.alternative_reprojection_px = err;
      }
    }
    if (s.alternative_reprojection_px < s.reprojection_px) {
      std::swap(s.camera_T_marker, s.alternative);
      std::swap(s.reprojection_px, s.alternative_reprojection_px);
    }
    out.push_back(s);
  }
}

double MarkerSighting::perimeter() const {
  double p = 0;
  for (int c = 0; c < 4; ++c) p += (corners[(c + 1) % 4] - corners[c]).norm();
  return p;
}

bool MarkerDetector::find(const cv::Mat& image, const Intrinsics& k, int id, double size, MarkerSighting& out) {
  detect(image, k, size, impl_->all);
  return pick(impl_->all, id, out);
}

bool pick(const std::vector<MarkerSighting>& all, int id, MarkerSighting& out) {
  const MarkerSighting* best = nullptr;
  for (const MarkerSighting& s : all)
    if (s.id == id && (!best || s.perimeter() > best->perimeter())) best = &s;
  if (best) out = *best;
  return best != nullptr;
}

}  // namespace vision
