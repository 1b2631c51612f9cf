#include "poise/math/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace poise::math {

namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::vector<Eigen::Vector2d> hull;
  ConvexHullInto(&p, &hull);
  return hull;
}

void ConvexHullInto(std::vector<Eigen::Vector2d>* points, std::vector<Eigen::Vector2d>* out) {
  // Andrew's monotone chain
  std::vector<Eigen::Vector2d>& p = *points;
  std::vector<Eigen::Vector2d>& hull = *out;
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) {
    hull.assign(p.begin(), p.end());
    return;
  }
  hull.resize(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {  // upper chain
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);  // the last point repeats the first
}

double DistanceToEdge(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& from,
                      const Eigen::Vector2d& dir) {
  if (polygon.size() < 3) return 0;
  // for each edge (a -> b) with inward normal n: the ray leaves the half-plane
  // n.(x - a) >= 0 at t = n.(from - a) / -(n.dir) when n.dir < 0
  double t_exit = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d n(-(b.y() - a.y()), b.x() - a.x());  // left of a->b = inside (CCW)
    const double inside = n.dot(from - a);
    if (inside < 0) return 0;
    const double rate = n.dot(dir);
    if (rate < 0) t_exit = std::min(t_exit, inside / -rate);
  }
  return std::isfinite(t_exit) ? t_exit : 0;
}

Eigen::Vector2d NearestPointInPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                      const Eigen::Vector2d& p) {
  const size_t n = polygon.size();
  if (n == 0) return p;
  bool inside = n >= 3;
  Eigen::Vector2d best = polygon[0];
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % n];
    const Eigen::Vector2d e = b - a;
    // counter-clockwise: p is inside when it is left of (or on) every edge
    if (e.x() * (p - a).y() - e.y() * (p - a).x() < 0) inside = false;
    const double t = e.squaredNorm() > 0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + t * e;
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return inside ? p : best;
}

void AppendSoleCorners(const SoleLimits& sole, const Eigen::Vector3d& p_WS,
                       const Eigen::Matrix3d& R_WS, double share,
                       std::vector<Eigen::Vector2d>* corners) {
  const double a = share * sole.half_length, b = share * sole.half_width;
  for (const auto& [sx, sy] : {std::pair{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}) {
    const Eigen::Vector3d p = p_WS + R_WS * Eigen::Vector3d(sx * a, sy * b, 0.0);
    corners->emplace_back(p.x(), p.y());
  }
}

}  // namespace poise::math
