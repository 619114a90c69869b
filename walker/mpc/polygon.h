#pragma once
// A convex polygon as half-planes n_k . p <= b_k, built from counter-clockwise vertices.
#include <algorithm>
#include <array>
#include <vector>

#include <Eigen/Core>

namespace walker {

struct ConvexPolygon {
  std::vector<Eigen::Vector2d> vertices;  // counter-clockwise
  std::vector<Eigen::Vector2d> normals;   // outward unit normals, one per edge
  std::vector<double> offsets;            // n_k . p <= b_k

  static ConvexPolygon fromVertices(std::vector<Eigen::Vector2d> v);
  static ConvexPolygon rectangle(double xmin, double xmax, double ymin, double ymax);
  int edges() const { return static_cast<int>(normals.size()); }
  // Largest n_k . p - b_k: <= 0 inside, the distance outside for the nearest violated edge.
  double violation(const Eigen::Vector2d& p) const;
};

inline ConvexPolygon ConvexPolygon::fromVertices(std::vector<Eigen::Vector2d> v) {
  ConvexPolygon poly;
  // orient counter-clockwise
  double area2 = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % v.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (area2 < 0) std::reverse(v.begin(), v.end());
  poly.vertices = v;
  for (size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d e = v[(i + 1) % v.size()] - v[i];
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
    poly.normals.push_back(n);
    poly.offsets.push_back(n.dot(v[i]));
  }
  return poly;
}

inline ConvexPolygon ConvexPolygon::rectangle(double xmin, double xmax, double ymin, double ymax) {
  return fromVertices({{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}});
}

inline double ConvexPolygon::violation(const Eigen::Vector2d& p) const {
  double worst = -1e300;
  for (size_t k = 0; k < normals.size(); ++k) worst = std::max(worst, normals[k].dot(p) - offsets[k]);
  return worst;
}

// Largest signed distance of q outside the convex hull of pts[0..n) (<= 0 inside), without
// building the hull's polygon: Andrew's monotone chain in place, in fixed storage. pts is
// reordered.
template <size_t M>
double hullViolation(std::array<Eigen::Vector2d, M>& pts, size_t n, const Eigen::Vector2d& q) {
  std::sort(pts.begin(), pts.begin() + n, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::array<Eigen::Vector2d, 2 * M> h;
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = n - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  double worst = -1e300;
  for (size_t i = 0; i + 1 < k; ++i) {  // h[k-1] repeats h[0]; counter-clockwise edges
    const Eigen::Vector2d e = h[i + 1] - h[i];
    const Eigen::Vector2d nrm = Eigen::Vector2d(e.y(), -e.x()).normalized();
    worst = std::max(worst, nrm.dot(q - h[i]));
  }
  return worst;
}

// Convex hull of points (Andrew's monotone chain), counter-clockwise.
inline ConvexPolygon convexHull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return ConvexPolygon::fromVertices(h);
}

}  // namespace walker
