#include "telemetry/heat_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "telemetry/png.h"

namespace telemetry {
namespace {

const cv::Scalar kInk(40, 40, 40);

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& c = kInk) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

int textWidth(const std::string& s, double scale) {
  int base = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base).width;
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// Every k-th label, so that they do not overlap.
int labelEvery(const std::vector<std::string>& labels, int room, double scale) {
  int widest = 1;
  for (const auto& l : labels) widest = std::max(widest, textWidth(l, scale) + 6);
  return std::max(1, (widest + room - 1) / std::max(room, 1));
}

}  // namespace

std::array<unsigned char, 3> heatColour(double u) {
  static const cv::Mat lut = [] {  // OpenCV's viridis, its 256 colours looked up once
    cv::Mat levels(1, 256, CV_8UC1), colours;
    for (int k = 0; k < 256; ++k) levels.at<unsigned char>(0, k) = static_cast<unsigned char>(k);
    cv::applyColorMap(levels, colours, cv::COLORMAP_VIRIDIS);
    return colours;
  }();
  const cv::Vec3b c = lut.at<cv::Vec3b>(0, static_cast<int>(std::clamp(std::lround(u * 255.0), 0L, 255L)));
  return {c[0], c[1], c[2]};
}

HeatMapLayout heatMapLayout(const HeatMap& m, int width, int height) {
  HeatMapLayout l;
  l.nx = std::max<int>(1, m.xs.size());
  l.ny = std::max<int>(1, m.ys.size());
  l.left = 100;
  l.top = 60;
  const int right = 150, bottom = 80;
  l.cell_w = std::max(1, (width - l.left - right) / l.nx);
  l.cell_h = std::max(1, (height - l.top - bottom) / l.ny);
  l.bar_left = l.left + l.cell_w * l.nx + 30;
  l.bar_top = l.top;
  l.bar_w = 24;
  l.bar_h = l.cell_h * l.ny;
  return l;
}

void plotHeatMap(const std::string& path, const HeatMap& m, int width, int height) {
  if (m.values.size() != m.xs.size() * m.ys.size())
    throw std::invalid_argument("plotHeatMap: expected xs.size() * ys.size() values");
  const HeatMapLayout l = heatMapLayout(m, width, height);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = INFINITY, hi = -INFINITY;
  for (double v : m.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  const bool any = lo <= hi;
  auto unitOf = [&](double v) { return hi > lo ? (v - lo) / (hi - lo) : 0.5; };

  for (size_t j = 0; j < m.ys.size(); ++j)
    for (size_t i = 0; i < m.xs.size(); ++i) {
      const double v = m.values[j * m.xs.size() + i];
      const cv::Rect r(l.x(i), l.y(j), l.cell_w, l.cell_h);
      if (!std::isfinite(v)) {
        cv::rectangle(img, r, cv::Scalar(kNoDataGrey, kNoDataGrey, kNoDataGrey), cv::FILLED);
        continue;
      }
      const double u = unitOf(v);
      const auto c = heatColour(u);
      cv::rectangle(img, r, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
      const std::string s = label(v);
      const double scale = 0.4;
      if (textWidth(s, scale) + 4 < l.cell_w && l.cell_h >= 16)  // the value, dark on light colours
        text(img, s, {r.x + (l.cell_w - textWidth(s, scale)) / 2, r.y + l.cell_h / 2 + 5}, scale,
             u > 0.55 ? kInk : cv::Scalar(245, 245, 245));
    }
  cv::rectangle(img, cv::Rect(l.left, l.top, l.cell_w * l.nx, l.cell_h * l.ny), kInk, 1);

  // the axes: a tick label under each column and beside each row (thinned when they crowd)
  const int ex = labelEvery(m.xs, l.cell_w, 0.45);
  for (size_t i = 0; i < m.xs.size(); i += ex)
    text(img, m.xs[i], {l.x(i) + (l.cell_w - textWidth(m.xs[i], 0.45)) / 2, l.top + l.cell_h * l.ny + 20}, 0.45);
  const int ey = std::max(1, 18 / std::max(l.cell_h, 1) + (l.cell_h < 18));
  for (size_t j = 0; j < m.ys.size(); j += ey)
    text(img, m.ys[j], {l.left - 8 - textWidth(m.ys[j], 0.45), l.y(j) + l.cell_h / 2 + 5}, 0.45);
  text(img, m.title, {l.left, 32}, 0.7);
  text(img, m.xlabel, {l.left + (l.cell_w * l.nx - textWidth(m.xlabel, 0.55)) / 2, height - 25}, 0.55);
  text(img, m.ylabel, {8, l.top - 12}, 0.55);

  // the colour bar: the largest value at its top
  for (int k = 0; k < l.bar_h; ++k) {
    const auto c = heatColour(1.0 - static_cast<double>(k) / std::max(l.bar_h - 1, 1));
    cv::line(img, {l.bar_left, l.bar_top + k}, {l.bar_left + l.bar_w - 1, l.bar_top + k}, cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(img, cv::Rect(l.bar_left, l.bar_top, l.bar_w, l.bar_h), kInk, 1);
  if (any) {
    for (int k = 0; k <= 4; ++k) {
      const double v = hi > lo ? hi - (hi - lo) * k / 4 : hi;
      const int y = l.bar_top + (l.bar_h - 1) * k / 4;
      cv::line(img, {l.bar_left + l.bar_w, y}, {l.bar_left + l.bar_w + 4, y}, kInk);
      text(img, label(v), {l.bar_left + l.bar_w + 8, y + 5}, 0.45);
      if (hi <= lo) break;
    }
  }
  text(img, m.value_label, {l.bar_left - 10, l.top - 12}, 0.5);
  writePng(path, img);
}

}  // namespace telemetry
