#include "telemetry/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "telemetry/png.h"

namespace telemetry {
namespace {

struct Frame {
  double x0, x1, y0, y1;  // data range
  int L = 90, R = 30, T = 50, B = 60, W, H;
  cv::Point px(double x, double y) const {
    const double u = L + (x - x0) / (x1 - x0) * (W - L - R);
    const double v = H - B - (y - y0) / (y1 - y0) * (H - T - B);
    return {static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v))};
  }
};

double niceStep(double span) {
  const double raw = span / 8.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

void axes(cv::Mat& img, const Frame& f, const std::string& title, const std::string& xl, const std::string& yl) {
  const cv::Scalar grid(225, 225, 225), ink(40, 40, 40);
  char buf[32];
  const double sx = niceStep(f.x1 - f.x0), sy = niceStep(f.y1 - f.y0);
  for (double x = std::ceil(f.x0 / sx) * sx; x <= f.x1 + 1e-12; x += sx) {
    cv::line(img, f.px(x, f.y0), f.px(x, f.y1), grid, 1);
    std::snprintf(buf, sizeof buf, "%g", std::abs(x) < 1e-12 ? 0.0 : x);
    cv::putText(img, buf, f.px(x, f.y0) + cv::Point(-12, 22), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(f.y0 / sy) * sy; y <= f.y1 + 1e-12; y += sy) {
    cv::line(img, f.px(f.x0, y), f.px(f.x1, y), grid, 1);
    std::snprintf(buf, sizeof buf, "%g", std::abs(y) < 1e-12 ? 0.0 : y);
    cv::putText(img, buf, f.px(f.x0, y) + cv::Point(-60, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  }
  cv::rectangle(img, f.px(f.x0, f.y1), f.px(f.x1, f.y0), ink, 1);
  cv::putText(img, title, {f.L, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.7, ink, 1, cv::LINE_AA);
  cv::putText(img, xl, {f.W / 2 - 40, f.H - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1, cv::LINE_AA);
  cv::putText(img, yl, {8, f.T - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1, cv::LINE_AA);
}

int legendLabels(const std::vector<Series>& series) {
  int labels = 0;
  for (const Series& s : series) labels += !s.label.empty();
  return labels;
}

constexpr int kLegendWidth = 232;
int legendHeight(int labels) { return 4 + 22 * labels; }

// The corner for the legend where it hides the fewest points of the curves (top right when
// it is a tie), and how many it hides there.
struct LegendPlace {
  cv::Point at;
  size_t hidden = SIZE_MAX;
};
LegendPlace legendCorner(const Frame& f, const std::vector<Series>& series) {
  const int bh = legendHeight(legendLabels(series));
  const cv::Point corners[] = {{f.W - f.R - 240, f.T + 4}, {f.L + 8, f.T + 4}, {f.W - f.R - 240, f.H - f.B - 8 - bh},
                               {f.L + 8, f.H - f.B - 8 - bh}};
  LegendPlace best{corners[0]};
  for (const cv::Point& c : corners) {
    const cv::Rect box(c.x, c.y, kLegendWidth, bh);
    size_t n = 0;
    for (const Series& s : series)
      for (size_t k = 0; k < s.x.size(); ++k) n += box.contains(f.px(s.x[k], s.y[k]));
    if (n < best.hidden) best = {c, n};
  }
  return best;
}

void draw(cv::Mat& img, const Frame& f, const std::vector<Series>& series) {
  for (const Series& s : series) {
    std::vector<cv::Point> pts;
    pts.reserve(s.x.size());
    for (size_t k = 0; k < s.x.size(); ++k) pts.push_back(f.px(s.x[k], s.y[k]));
    if (pts.size() > 1) cv::polylines(img, pts, false, cv::Scalar(s.b, s.g, s.r), s.thickness, cv::LINE_AA);
  }
  const int labels = legendLabels(series);
  if (labels == 0) return;
  // the legend is drawn last, on a white box, so that no curve runs through it
  const cv::Point at = legendCorner(f, series).at;
  cv::rectangle(img, cv::Rect(at.x, at.y, kLegendWidth, legendHeight(labels)), cv::Scalar(255, 255, 255), cv::FILLED);
  int ly = at.y + 16;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    cv::line(img, {at.x + 10, ly - 5}, {at.x + 40, ly - 5}, cv::Scalar(s.b, s.g, s.r), 3, cv::LINE_AA);
    cv::putText(img, s.label, {at.x + 50, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {40, 40, 40}, 1, cv::LINE_AA);
    ly += 22;
  }
}

void range(const std::vector<Series>& series, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = 1e300;
  x1 = y1 = -1e300;
  for (const Series& s : series)
    for (size_t k = 0; k < s.x.size(); ++k) {
      x0 = std::min(x0, s.x[k]);
      x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, s.y[k]);
      y1 = std::max(y1, s.y[k]);
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
}

}  // namespace

void plotLines(const std::string& path, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::vector<Series>& series, int width, int height) {
  Frame f;
  range(series, f.x0, f.x1, f.y0, f.y1);
  const double pad = std::max(1e-3, 0.08 * (f.y1 - f.y0));
  f.y0 -= pad;
  f.y1 += pad;
  if (f.x1 <= f.x0) f.x1 = f.x0 + 1;
  f.W = width;
  f.H = height;
  // when every corner of the legend would hide some curve, room for it above the curves
  if (legendCorner(f, series).hidden > 0) {
    const double top = f.y1 - pad, room = legendHeight(legendLabels(series)) + 12, plot = f.H - f.T - f.B;
    if (room < plot) f.y1 = (top * plot - f.y0 * room) / (plot - room);
  }
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  axes(img, f, title, xlabel, ylabel);
  draw(img, f, series);
  writePng(path, img);
}

void plotTopView(const std::string& path, const std::string& title, const std::vector<Series>& series,
                 const std::vector<FootRect>& feet, double foot_length, double foot_width, int width) {
  Frame f;
  range(series, f.x0, f.x1, f.y0, f.y1);
  for (const FootRect& r : feet) {
    f.x0 = std::min(f.x0, r.x - foot_length);
    f.x1 = std::max(f.x1, r.x + foot_length);
    f.y0 = std::min(f.y0, r.y - foot_length);
    f.y1 = std::max(f.y1, r.y + foot_length);
  }
  const double pad = 0.1;
  f.x0 -= pad, f.x1 += pad, f.y0 -= pad, f.y1 += pad;
  // equal scales: choose the height from the width
  f.W = width;
  const double ppm = (width - f.L - f.R) / (f.x1 - f.x0);
  f.H = static_cast<int>(std::lround((f.y1 - f.y0) * ppm)) + f.T + f.B;
  f.H = std::clamp(f.H, 300, 2400);
  cv::Mat img(f.H, f.W, CV_8UC3, cv::Scalar(255, 255, 255));
  axes(img, f, title, "x [m]", "y [m]");
  for (int pass = 0; pass < 2; ++pass)  // the filled footprints under the outlines
  for (const FootRect& r : feet) {
    if (r.filled != (pass == 0)) continue;
    const double c = std::cos(r.yaw), s = std::sin(r.yaw);
    std::vector<cv::Point> poly;
    for (auto [u, v] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const double dx = u * foot_length / 2, dy = v * foot_width / 2;
      poly.push_back(f.px(r.x + c * dx - s * dy, r.y + s * dx + c * dy));
    }
    const cv::Scalar col = r.left ? cv::Scalar(200, 140, 60) : cv::Scalar(60, 160, 60);
    if (r.filled) cv::fillConvexPoly(img, poly, r.left ? cv::Scalar(245, 215, 185) : cv::Scalar(195, 235, 195), cv::LINE_AA);
    else if (r.faded) cv::polylines(img, poly, true, cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
    else cv::polylines(img, poly, true, col, 2, cv::LINE_AA);
  }
  draw(img, f, series);
  writePng(path, img);
}

}  // namespace telemetry
