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

}  // namespace poise::math
