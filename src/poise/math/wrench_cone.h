#pragma once
// Linear inequalities C w >= 0 that keep a contact wrench w = (f; m) transmittable by a
// flat rectangular sole: unilateral, friction pyramid, centre of pressure inside the sole,
// and the yaw torsion the sole's friction can resist.

#include <Eigen/Core>

#include "poise/math/types.h"

namespace poise::math {

// Sole geometry and friction in the contact frame S: x along the sole's length, y across,
// z the outward normal (up into the foot).
struct SoleLimits {
  double mu = 0.5;          // friction coefficient used by the constraints (> 0)
  double half_length = 0;   // half the sole length along x, m
  double half_width = 0;    // half the sole width along y, m
};

// Rows of the sole's contact wrench cone acting on the wrench (f; m) expressed in S, about
// the sole centre: the wrenches that four point forces at the sole's corners, each inside its
// own friction pyramid (|f_x|, |f_y| <= mu f_z), can sum to. With X, Y the half length and
// half width:
//     |f_x| <= mu f_z,  |f_y| <= mu f_z,                 (friction; implies f_z >= 0)
//     |m_x| <= Y f_z,   |m_y| <= X f_z,                  (centre of pressure in the sole)
//     m_z >= -mu (X + Y) f_z + |Y f_x - mu m_x| + |X f_y - mu m_y|,   (yaw torsion)
//     m_z <=  mu (X + Y) f_z - |Y f_x + mu m_x| - |X f_y + mu m_y|,
// the absolute values expanded into four rows each: kSoleConeRows rows of C with
// C (f_S; m_S) >= 0. This is the closed form of Caron, Pham and Nakamura, "Stability of
// surface contacts for humanoid robots" (ICRA 2015); tests/math/wrench_cone_test.cc checks
// it against the facets of the cone spanned by the corner pyramids' edges. It matches how
// MuJoCo touches a box sole on a plane (corner points, pyramidal friction).
inline constexpr int kSoleConeRows = 16;
Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRows(const SoleLimits& sole);

// The same rows acting on the wrench expressed in world W, for a contact frame with
// orientation R_WS: C_W = C_S diag(R_WS^T, R_WS^T).
Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRowsWorld(const SoleLimits& sole,
                                                           const Eigen::Matrix3d& R_WS);

// Rows that keep the sole's inner edge loaded enough to carry its share of the sole's
// horizontal force. On MuJoCo's soft contacts the points of a rigid sole slide together, so
// each unsaturated point carries the same share of the tangential force, and a sole creeps
// at a speed proportional to that share. When the centre of pressure nears one long edge
// (a sideways push on the loaded foot) the points of the other edge carry little normal
// force, reach their friction limit and leave their share to the loaded edge, which then
// creeps two to three times faster. With the edge loads linear in the centre of pressure,
// f_z/2 (1 -+ c_y / Y), each edge keeps its half of |f_t| <= |f_x| + |f_y| within friction
// (scaled by `share`, the ground's friction softness) while
//     |m_x| <= Y (f_z - share (|f_x| + |f_y|) / mu),
// expanded into kSoleCreepRows rows of C with C (f_W; m_W) >= 0. Only across the sole: its
// width is a small part of a double-support polygon's reach, so this costs the bound little,
// whereas along the sole its length is the whole reach of a forward or backward push.
inline constexpr int kSoleCreepRows = 8;
Eigen::Matrix<double, kSoleCreepRows, 6> SoleCreepRowsWorld(const SoleLimits& sole, double share,
                                                             const Eigen::Matrix3d& R_WS);

// Centre of pressure of a wrench expressed in S about the frame origin, in S (x, y); only
// meaningful when f_z > 0.
Eigen::Vector2d CenterOfPressure(const Vector6d& w_S);

}  // namespace poise::math
