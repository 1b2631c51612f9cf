#pragma once
// Linear inequalities C w >= 0 that keep a contact wrench w = (f; m) transmittable by a
// flat rectangular sole: unilateral, friction pyramid, centre of pressure inside the sole.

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

// Rows of the sole's wrench cone acting on the wrench expressed in S:
//     f_z >= 0,  |f_x| <= mu f_z,  |f_y| <= mu f_z,
//     |m_x| <= half_width f_z,  |m_y| <= half_length f_z    (centre of pressure in the sole)
// as kSoleConeRows rows of C with C (f_S; m_S) >= 0.
inline constexpr int kSoleConeRows = 9;
Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRows(const SoleLimits& sole);

// The same rows acting on the wrench expressed in world W, for a contact frame with
// orientation R_WS: C_W = C_S diag(R_WS^T, R_WS^T).
Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRowsWorld(const SoleLimits& sole,
                                                           const Eigen::Matrix3d& R_WS);

// Centre of pressure of a wrench expressed in S about the frame origin, in S (x, y); only
// meaningful when f_z > 0.
Eigen::Vector2d CenterOfPressure(const Vector6d& w_S);

}  // namespace poise::math
