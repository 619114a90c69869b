#include "telemetry/render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "walker/mpc/types.h"

namespace telemetry {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of OpenCV's drawing
constexpr double kScale = 1 << kShift;

bool toPixel(const PinholeCamera& cam, const Eigen::Vector3d& p, cv::Point& out) {
  const auto px = cam.project(p);
  if (!px) return false;
  if (std::abs(px->x()) > 1e5 || std::abs(px->y()) > 1e5) return false;
  out = cv::Point(static_cast<int>(std::lround(px->x() * kScale)), static_cast<int>(std::lround(px->y() * kScale)));
  return true;
}

Eigen::Vector3d onGround(const Eigen::Vector2d& p) { return {p.x(), p.y(), 0.0}; }

// The corners of a sole rectangle on the ground.
std::vector<Eigen::Vector2d> soleCorners(double x, double y, double yaw, double l, double w) {
  const Eigen::Matrix2d R = walker::rot2(yaw);
  std::vector<Eigen::Vector2d> c;
  for (const auto& d : {Eigen::Vector2d(l, w), Eigen::Vector2d(-l, w), Eigen::Vector2d(-l, -w), Eigen::Vector2d(l, -w)})
    c.push_back(Eigen::Vector2d(x, y) + R * (0.5 * d));
  return c;
}

void polyline(cv::Mat& img, const PinholeCamera& cam, const std::vector<Eigen::Vector2d>& pts, bool closed,
              const cv::Scalar& color, int thickness) {
  std::vector<cv::Point> px;
  for (const auto& p : pts) {
    cv::Point q;
    if (toPixel(cam, onGround(p), q)) px.push_back(q);
  }
  if (px.size() >= 2) cv::polylines(img, px, closed, color, thickness, cv::LINE_AA, kShift);
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& color, int thick = 1) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, thick, cv::LINE_AA);
}

// A translucent box, for text to stand on.
void panel(cv::Mat& img, cv::Rect r, const cv::Scalar& color, double alpha) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.area() <= 0) return;
  cv::Mat roi = img(r);
  cv::Mat fill(roi.size(), roi.type(), color);
  cv::addWeighted(fill, alpha, roi, 1.0 - alpha, 0.0, roi);
}

}  // namespace

void drawGroundOverlay(cv::Mat& img, const PinholeCamera& cam, const FrameState& f, const FrameHistory& h,
                       const std::vector<FrameStep>& steps, double foot_length, double foot_width) {
  // where the soles really landed (physics)
  for (const FrameStep& s : steps)
    if (s.measured && s.t_touchdown <= f.t + 1e-9)
      polyline(img, cam, soleCorners(s.meas_x, s.meas_y, s.meas_yaw, foot_length, foot_width), true,
               cv::Scalar(60, 60, 60), 1);
  // the support polygon: the hull of the soles on the ground
  std::vector<cv::Point> corners;
  for (const FrameFoot& foot : f.foot) {
    if (!foot.contact) continue;
    for (const auto& c : soleCorners(foot.x, foot.y, foot.yaw, foot_length, foot_width)) {
      cv::Point q;
      if (toPixel(cam, onGround(c), q)) corners.push_back(q);
    }
  }
  if (corners.size() >= 3) {
    std::vector<cv::Point> hull;
    cv::convexHull(corners, hull);
    cv::polylines(img, hull, true, colors::kSupport, 2, cv::LINE_AA, kShift);
  }
  // the measured CoP's last half second
  if (f.measured && !h.meas_cop.empty()) {
    size_t from = h.meas_cop.size();
    while (from > 0 && h.t[from - 1] > f.t - 0.5) --from;
    polyline(img, cam, std::vector<Eigen::Vector2d>(h.meas_cop.begin() + from, h.meas_cop.end()), false,
             colors::kMeasuredCop, 2);
  }
  cv::Point p;
  if (toPixel(cam, onGround(f.cop), p)) cv::circle(img, p, 5 * kScale, colors::kPlannedCop, cv::FILLED, cv::LINE_AA, kShift);
  if (f.measured && toPixel(cam, onGround(f.meas_cop), p))
    cv::circle(img, p, 5 * kScale, colors::kMeasuredCop, cv::FILLED, cv::LINE_AA, kShift);
  // the CoM on the ground, the command from it and the trunk's heading
  const Eigen::Vector2d com = f.com.head<2>();
  cv::Point c;
  if (!toPixel(cam, onGround(com), c)) return;
  const Eigen::Matrix2d R = walker::rot2(f.trunk_yaw);
  const Eigen::Vector2d v = R * f.ref.head<2>();
  cv::Point q;
  if (v.norm() > 1e-3 && toPixel(cam, onGround(com + 1.5 * v), q))
    cv::arrowedLine(img, c, q, colors::kCommand, 3, cv::LINE_AA, kShift, 0.15);
  if (toPixel(cam, onGround(com + 0.35 * R.col(0)), q)) cv::arrowedLine(img, c, q, colors::kHeading, 2, cv::LINE_AA, kShift, 0.2);
  cv::circle(img, c, 7 * kScale, colors::kPlannedCom, cv::FILLED, cv::LINE_AA, kShift);
  if (f.measured && toPixel(cam, onGround(f.meas_com.head<2>()), q))
    cv::circle(img, q, 10 * kScale, colors::kMeasuredCom, 2, cv::LINE_AA, kShift);
}

void drawHud(cv::Mat& img, const FrameState& f) {
  char line[5][128];
  const char* support = f.phase == walker::Phase::Double ? "double support"
                        : f.phase == walker::Phase::Left ? "left support"
                                                         : "right support";
  std::snprintf(line[0], sizeof line[0], "t %6.2f s   %s", f.t, support);
  std::snprintf(line[1], sizeof line[1], "ref   vx %+.2f  vy %+.2f m/s  wz %+.2f rad/s", f.ref.x(), f.ref.y(), f.ref.z());
  // the command not reached on average over whole gait periods (the walker's limits): said so
  const char* short_of = f.short_x && f.short_y ? "   short: vx vy" : f.short_x ? "   short: vx" : f.short_y ? "   short: vy" : "";
  if (f.measured) {  // in the measured trunk's heading frame, like the reference
    const Eigen::Vector2d v = walker::rot2(f.meas_trunk_yaw).transpose() * f.meas_com_vel;
    std::snprintf(line[2], sizeof line[2], "meas  vx %+.2f  vy %+.2f m/s%s", v.x(), v.y(), short_of);
  } else {
    const Eigen::Vector2d v = walker::rot2(f.trunk_yaw).transpose() * f.com_vel;
    std::snprintf(line[2], sizeof line[2], "plan  vx %+.2f  vy %+.2f m/s%s", v.x(), v.y(), short_of);
  }
  if (std::isnan(f.qp_us))
    std::snprintf(line[3], sizeof line[3], "QP %d iterations, %s", f.qp_iters, f.qp_status.c_str());
  else
    std::snprintf(line[3], sizeof line[3], "QP %.0f us, %d iterations, %s", f.qp_us, f.qp_iters, f.qp_status.c_str());
  if (std::isnan(f.realtime_factor)) std::snprintf(line[4], sizeof line[4], "%s", f.measured ? "physics" : "open loop");
  else std::snprintf(line[4], sizeof line[4], "%.1fx real time (%s)", f.realtime_factor, f.measured ? "physics" : "open loop");
  const double scale = std::max(0.45, img.rows / 1300.0);
  const int dy = static_cast<int>(30 * scale / 0.55);
  panel(img, cv::Rect(10, 10, static_cast<int>(470 * scale / 0.55), dy * 5 + 14), cv::Scalar(30, 30, 30), 0.55);
  const cv::Scalar white(255, 255, 255), amber(60, 190, 255);  // BGR
  for (int k = 0; k < 5; ++k) text(img, line[k], cv::Point(20, 10 + dy * (k + 1)), scale, k == 2 && *short_of ? amber : white);
  if (f.fallen) {
    const int h = img.rows / 9;
    panel(img, cv::Rect(0, img.rows / 2 - h / 2, img.cols, h), cv::Scalar(30, 30, 200), 0.7);
    text(img, "FALLEN", cv::Point(img.cols / 2 - static_cast<int>(h * 1.3), img.rows / 2 + h / 4), h / 30.0,
         cv::Scalar(255, 255, 255), 3);
  }
}

void drawTopView(cv::Mat& img, const FrameState& f, const FrameHistory& h, const std::vector<FrameStep>& steps,
                 double foot_length, double foot_width) {
  const int side = std::min(img.rows, img.cols) * 2 / 5, margin = 12;
  const cv::Rect box(img.cols - side - margin, img.rows - side - margin, side, side);
  panel(img, box, cv::Scalar(255, 255, 255), 0.85);
  // what the run has covered so far, with a margin, equal scales
  Eigen::Vector2d lo = f.com.head<2>(), hi = lo;
  auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& p : h.com) grow(p);
  for (const auto& p : h.meas_com) grow(p);
  for (const FrameStep& s : steps)
    if (s.t_touchdown <= f.t + 1e-9) grow({s.x, s.y});
  lo -= Eigen::Vector2d::Constant(0.25);
  hi += Eigen::Vector2d::Constant(0.25);
  const double s = (side - 16) / std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  auto px = [&](const Eigen::Vector2d& p) {  // x to the right, y up, like the paper's Fig. 3
    return cv::Point(static_cast<int>(std::lround((box.x + side / 2 + (p.x() - mid.x()) * s) * kScale)),
                     static_cast<int>(std::lround((box.y + side / 2 - (p.y() - mid.y()) * s) * kScale)));
  };
  auto line = [&](const std::vector<Eigen::Vector2d>& pts, const cv::Scalar& color, int thickness) {
    std::vector<cv::Point> q;
    q.reserve(pts.size());
    for (const auto& p : pts) q.push_back(px(p));
    if (q.size() >= 2) cv::polylines(img, q, false, color, thickness, cv::LINE_AA, kShift);
  };
  for (const FrameStep& st : steps) {
    if (st.t_touchdown > f.t + 1e-9) continue;
    std::vector<cv::Point> q;
    for (const auto& c : soleCorners(st.x, st.y, st.yaw, foot_length, foot_width)) q.push_back(px(c));
    cv::polylines(img, q, true, st.left ? cv::Scalar(220, 110, 40) : cv::Scalar(60, 160, 60), 1, cv::LINE_AA, kShift);
  }
  line(h.cop, colors::kPlannedCop, 1);
  line(h.com, colors::kPlannedCom, 2);
  line(h.meas_com, colors::kMeasuredCom, 1);
  cv::rectangle(img, box, cv::Scalar(120, 120, 120), 1);
  text(img, "top view", cv::Point(box.x + 6, box.y + 16), 0.45, cv::Scalar(60, 60, 60));
}

}  // namespace telemetry
