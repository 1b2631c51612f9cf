#pragma once
// Rotation helpers: skew matrices and the quaternion torsional spring of the report (eq. 4).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace poise::math {

// Skew-symmetric matrix S(v) with S(v) w = v x w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

// Restoring torque of a quaternion torsional spring (report eq. 4), in world frame W.
//
// The error quaternion (eta, eps) = q_WB * q_WD^-1 rotates the desired orientation D onto
// the current one B, with eps expressed in W. The torque
//     m_r = -2 (eta I + S(eps)) K_r eps
// is the negative gradient of the potential V = 2 eps^T K_r eps along world angular
// velocities, so it is zero at the target, restoring near it, and unchanged when either
// quaternion is negated (double cover). K_r (3 x 3, symmetric positive semi-definite) acts
// on world axes.
Eigen::Vector3d OrientationSpringTorque(const Eigen::Quaterniond& q_WB,
                                        const Eigen::Quaterniond& q_WD,
                                        const Eigen::Matrix3d& K_r);

// Tilt of a body's z axis from the world z axis, in radians [0, pi].
double TiltAngle(const Eigen::Quaterniond& q_WB);

}  // namespace poise::math
