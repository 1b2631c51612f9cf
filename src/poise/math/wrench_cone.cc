#include "poise/math/wrench_cone.h"

namespace poise::math {

Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRows(const SoleLimits& sole) {
  const double mu = sole.mu;
  const double a = sole.half_length;
  const double b = sole.half_width;
  Eigen::Matrix<double, kSoleConeRows, 6> C;
  // columns: f_x f_y f_z m_x m_y m_z
  C << 0, 0, 1, 0, 0, 0,      // f_z >= 0
      -1, 0, mu, 0, 0, 0,     // mu f_z - f_x >= 0
      1, 0, mu, 0, 0, 0,      // mu f_z + f_x >= 0
      0, -1, mu, 0, 0, 0,     // mu f_z - f_y >= 0
      0, 1, mu, 0, 0, 0,      // mu f_z + f_y >= 0
      0, 0, b, -1, 0, 0,      // b f_z - m_x >= 0   (cop_y = m_x / f_z <= b)
      0, 0, b, 1, 0, 0,       // b f_z + m_x >= 0
      0, 0, a, 0, -1, 0,      // a f_z - m_y >= 0   (cop_x = -m_y / f_z >= -a)
      0, 0, a, 0, 1, 0;       // a f_z + m_y >= 0
  return C;
}

Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRowsWorld(const SoleLimits& sole,
                                                           const Eigen::Matrix3d& R_WS) {
  const Eigen::Matrix<double, kSoleConeRows, 6> C_S = SoleConeRows(sole);
  Eigen::Matrix<double, kSoleConeRows, 6> C_W;
  // w_S = diag(R^T, R^T) w_W, so C_W = C_S diag(R^T, R^T)
  C_W.leftCols<3>() = C_S.leftCols<3>() * R_WS.transpose();
  C_W.rightCols<3>() = C_S.rightCols<3>() * R_WS.transpose();
  return C_W;
}

Eigen::Vector2d CenterOfPressure(const Vector6d& w_S) {
  // moment about the origin of a force f_z at (x, y): m_x = y f_z, m_y = -x f_z
  return Eigen::Vector2d(-w_S(4) / w_S(2), w_S(3) / w_S(2));
}

}  // namespace poise::math
