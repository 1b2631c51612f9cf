#pragma once
// Support polygons in the horizontal plane: convex hull and distances to the edge.

#include <vector>

#include <Eigen/Core>

#include "poise/math/wrench_cone.h"

namespace poise::math {

// Appends the corners of a rectangular sole, its half sizes times `share`, centred on a
// contact frame at p_WS with orientation R_WS, as points of the horizontal plane (x, y of
// p_WS + R_WS (+-a, +-b, 0)), in the order (+a, +b), (+a, -b), (-a, +b), (-a, -b).
void AppendSoleCorners(const SoleLimits& sole, const Eigen::Vector3d& p_WS,
                       const Eigen::Matrix3d& R_WS, double share,
                       std::vector<Eigen::Vector2d>* corners);

// Convex hull of points in the plane, counter-clockwise, without collinear points. Fewer
// than three distinct points give the points themselves (a segment or a point).
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);
// The same into *hull, reordering *points; allocates nothing when hull's capacity is at
// least 2 points->size().
void ConvexHullInto(std::vector<Eigen::Vector2d>* points, std::vector<Eigen::Vector2d>* hull);

// Distance from `from` (inside the polygon) along the unit direction `dir` to the boundary
// of a convex counter-clockwise polygon; 0 if `from` is outside or the polygon has no area.
double DistanceToEdge(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& from,
                      const Eigen::Vector2d& dir);

// The point of a convex counter-clockwise polygon (its inside included) nearest to p: p
// itself when inside. A polygon of fewer than three points is taken as its segment or
// point; an empty one gives p.
Eigen::Vector2d NearestPointInPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                      const Eigen::Vector2d& p);

// The centres of pressure a set of soles can make when they share one total normal force and
// sole i may carry at most the share u_i of it (a foot a contact schedule is unloading or
// loading): the points sum_i s_i p_i, p_i in sole i, with sum_i s_i = 1 and 0 <= s_i <= u_i.
// That set is convex; the soles without a limit (u_i >= 1) act as the hull of theirs, and
// its corners are those of the Minkowski sums sum_i s_i P_i at the vertices s of the shares'
// polytope (at most one share strictly between its bounds). Exact up to kMaxLimitedSoles
// limited soles; beyond that the limited ones are left out, the set the unlimited ones make
// alone (none if there are none).
// Holds its scratch buffers: after construction for at most max_soles soles it allocates
// nothing.
class LoadSharedPolygon {
 public:
  static constexpr int kMaxLimitedSoles = 4;
  explicit LoadSharedPolygon(int max_soles);

  // corners: 4 per sole (AppendSoleCorners), shares: one per sole (NaN is not allowed; a
  // share <= 0 leaves its sole out). Writes the set's convex hull, counter-clockwise, into
  // *hull; empty when the shares cannot add up to 1 (no such centre of pressure).
  void Compute(const std::vector<Eigen::Vector2d>& corners, const std::vector<double>& shares,
               std::vector<Eigen::Vector2d>* hull);

 private:
  // adds share x polygon poly to the Minkowski sum in sum_ (kept convex)
  void AddScaled(const std::vector<Eigen::Vector2d>& poly, double share);
  std::vector<std::vector<Eigen::Vector2d>> polygons_;  // [0]: the unlimited soles' hull
  std::vector<double> bounds_;                          // each polygon's largest share
  std::vector<double> weights_;                         // a vertex of the shares' polytope
  std::vector<Eigen::Vector2d> points_, sum_, merged_;
};

}  // namespace poise::math
