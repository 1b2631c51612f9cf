#include "poise/math/wrench_cone.h"

namespace poise::math {

Eigen::Matrix<double, kSoleConeRows, 6> SoleConeRows(const SoleLimits& sole) {
  const double mu = sole.mu;
  const double X = sole.half_length;
  const double Y = sole.half_width;
  Eigen::Matrix<double, kSoleConeRows, 6> C;
  // columns: f_x f_y f_z m_x m_y m_z
  C.row(0) << -1, 0, mu, 0, 0, 0;   // mu f_z - f_x >= 0
  C.row(1) << 1, 0, mu, 0, 0, 0;    // mu f_z + f_x >= 0
  C.row(2) << 0, -1, mu, 0, 0, 0;   // mu f_z - f_y >= 0
  C.row(3) << 0, 1, mu, 0, 0, 0;    // mu f_z + f_y >= 0
  C.row(4) << 0, 0, Y, -1, 0, 0;    // Y f_z - m_x >= 0   (cop_y = m_x / f_z <= Y)
  C.row(5) << 0, 0, Y, 1, 0, 0;     // Y f_z + m_x >= 0
  C.row(6) << 0, 0, X, 0, -1, 0;    // X f_z - m_y >= 0   (cop_x = -m_y / f_z >= -X)
  C.row(7) << 0, 0, X, 0, 1, 0;     // X f_z + m_y >= 0
  // torsion: for each sign pair (s, t)
  //   m_z + mu (X + Y) f_z - s (Y f_x - mu m_x) - t (X f_y - mu m_y) >= 0
  //  -m_z + mu (X + Y) f_z - s (Y f_x + mu m_x) - t (X f_y + mu m_y) >= 0
  int r = 8;
  for (const double s : {1.0, -1.0}) {
    for (const double t : {1.0, -1.0}) {
      C.row(r++) << -s * Y, -t * X, mu * (X + Y), s * mu, t * mu, 1;
      C.row(r++) << -s * Y, -t * X, mu * (X + Y), -s * mu, -t * mu, -1;
    }
  }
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

Eigen::Matrix<double, kSoleCreepRows, 6> SoleCreepRowsWorld(const SoleLimits& sole, double share,
                                                             const Eigen::Matrix3d& R_WS) {
  const double Y = sole.half_width;
  const double k = share * Y / sole.mu;
  Eigen::Matrix<double, kSoleCreepRows, 6> C_S;
  // Y f_z - a m_x - k (s f_x + t f_y) >= 0 for every sign a, s, t
  int r = 0;
  for (const double a : {1.0, -1.0}) {
    for (const double s : {1.0, -1.0}) {
      for (const double t : {1.0, -1.0}) C_S.row(r++) << -k * s, -k * t, Y, -a, 0, 0;
    }
  }
  Eigen::Matrix<double, kSoleCreepRows, 6> C_W;
  C_W.leftCols<3>() = C_S.leftCols<3>() * R_WS.transpose();
  C_W.rightCols<3>() = C_S.rightCols<3>() * R_WS.transpose();
  return C_W;
}

Eigen::Vector2d CenterOfPressure(const Vector6d& w_S) {
  // moment about the origin of a force f_z at (x, y): m_x = y f_z, m_y = -x f_z
  return Eigen::Vector2d(-w_S(4) / w_S(2), w_S(3) / w_S(2));
}

}  // namespace poise::math
