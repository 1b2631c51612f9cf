#include "poise/math/rotation.h"

#include <algorithm>
#include <cmath>

namespace poise::math {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return s;
}

Eigen::Vector3d OrientationSpringTorque(const Eigen::Quaterniond& q_WB,
                                        const Eigen::Quaterniond& q_WD,
                                        const Eigen::Matrix3d& K_r) {
  // error quaternion: rotation from desired to current, in world frame
  const Eigen::Quaterniond q_err = q_WB.normalized() * q_WD.normalized().conjugate();
  const double eta = q_err.w();
  const Eigen::Vector3d eps = q_err.vec();
  // m_r = -2 (eta I + S(eps)) K_r eps   (report eq. 4)
  return -2.0 * (eta * Eigen::Matrix3d::Identity() + Skew(eps)) * (K_r * eps);
}

double TiltAngle(const Eigen::Quaterniond& q_WB) {
  const Eigen::Vector3d z_B = q_WB.normalized() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z_B.z(), -1.0, 1.0));
}

}  // namespace poise::math
