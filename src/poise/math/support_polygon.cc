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

LoadSharedPolygon::LoadSharedPolygon(int max_soles) {
  const size_t m = static_cast<size_t>(std::max(max_soles, 1));
  polygons_.resize(kMaxLimitedSoles + 1);
  for (auto& p : polygons_) p.reserve(8 * m);
  bounds_.reserve(kMaxLimitedSoles + 1);
  weights_.reserve(kMaxLimitedSoles + 1);
  // a Minkowski sum of convex polygons has at most as many corners as its terms together
  // (4 per sole); each hull step works on at most 4 x that many points, its output twice
  const size_t most = 4 * 4 * m + 16;
  points_.reserve(2 * most);
  sum_.reserve(2 * most);
  merged_.reserve(2 * most);
}

void LoadSharedPolygon::AddScaled(const std::vector<Eigen::Vector2d>& poly, double share) {
  points_.clear();
  if (sum_.empty()) {
    for (const Eigen::Vector2d& c : poly) points_.push_back(share * c);
  } else {
    for (const Eigen::Vector2d& a : sum_) {
      for (const Eigen::Vector2d& c : poly) points_.push_back(a + share * c);
    }
  }
  ConvexHullInto(&points_, &sum_);
}

void LoadSharedPolygon::Compute(const std::vector<Eigen::Vector2d>& corners,
                                const std::vector<double>& shares,
                                std::vector<Eigen::Vector2d>* hull) {
  hull->clear();
  const size_t m = shares.size();
  // polygon 0: the hull of every sole without a limit; then one per limited sole
  points_.clear();
  size_t limited = 0;
  for (size_t i = 0; i < m; ++i) {
    if (shares[i] >= 1) {
      for (int k = 0; k < 4; ++k) points_.push_back(corners[4 * i + k]);
    } else if (shares[i] > 0) {
      ++limited;
    }
  }
  const bool any_unlimited = !points_.empty();
  if (!any_unlimited && (limited == 0 || limited > kMaxLimitedSoles)) return;  // no set
  if (any_unlimited) ConvexHullInto(&points_, &polygons_[0]);
  if (limited == 0 || limited > kMaxLimitedSoles) {
    // (beyond kMaxLimitedSoles: the unlimited soles alone, a subset of the set)
    hull->assign(polygons_[0].begin(), polygons_[0].end());
    return;
  }
  bounds_.clear();
  size_t n = 0;
  if (any_unlimited) {
    bounds_.push_back(1.0);
    n = 1;
  }
  for (size_t i = 0; i < m; ++i) {
    if (!(shares[i] > 0 && shares[i] < 1)) continue;
    std::vector<Eigen::Vector2d>& p = polygons_[n++];
    p.assign(corners.begin() + 4 * i, corners.begin() + 4 * i + 4);
    bounds_.push_back(shares[i]);
  }
  double total = 0;
  for (double u : bounds_) total += u;
  if (total < 1 - 1e-12) return;
  // the vertices of {sum s = 1, 0 <= s <= u}: every share but one (the free one) at a bound
  constexpr double kTolerance = 1e-12;
  for (size_t free = 0; free < n; ++free) {
    for (unsigned mask = 0; mask < (1u << (n - 1)); ++mask) {
      weights_.assign(n, 0.0);
      double rest = 1;
      for (size_t k = 0, bit = 0; k < n; ++k) {
        if (k == free) continue;
        if (mask & (1u << bit++)) weights_[k] = bounds_[k];
        rest -= weights_[k];
      }
      if (rest < -kTolerance || rest > bounds_[free] + kTolerance) continue;
      weights_[free] = std::clamp(rest, 0.0, bounds_[free]);
      sum_.clear();
      for (size_t k = 0; k < n; ++k) {
        if (weights_[k] > 0) AddScaled(polygons_[k], weights_[k]);
      }
      merged_.assign(hull->begin(), hull->end());
      merged_.insert(merged_.end(), sum_.begin(), sum_.end());
      ConvexHullInto(&merged_, hull);
    }
  }
}

}  // namespace poise::math
