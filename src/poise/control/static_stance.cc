#include "poise/control/static_stance.h"

#include <cmath>
#include <vector>

#include <Eigen/LU>

namespace poise::control {

namespace {

// Weight of an unlimited actuator, relative to the largest finite limit.
constexpr double kUnlimitedScale = 100.0;
// Regularisation of the wrenches, relative to the torque cost's scale: picks the
// smallest-norm split among equal torque costs without changing the torques noticeably.
constexpr double kWrenchRegularisation = 1e-9;

}  // namespace

StaticStance SolveStaticStance(const RobotInfo& info, const RobotState& state) {
  const int nv = info.nv;
  const int nu = info.nu;
  const int m6 = 6 * static_cast<int>(info.contacts.size());
  // torque limits (joint units) and which dofs are actuated
  Eigen::VectorXd limit(nu);
  double largest = 0;
  for (int k = 0; k < nu; ++k) {
    limit(k) = std::max(std::abs(info.ctrl_min(k)), std::abs(info.ctrl_max(k))) * std::abs(info.gear(k));
    if (std::isfinite(limit(k))) largest = std::max(largest, limit(k));
  }
  if (largest <= 0) largest = 1;
  std::vector<int> actuator_of(nv, -1);
  for (int k = 0; k < nu; ++k) actuator_of[info.actuated_dof[k]] = k;
  // J^T (nv x 6m) of the active contacts
  Eigen::MatrixXd Jt = Eigen::MatrixXd::Zero(nv, m6);
  for (size_t i = 0; i < info.contacts.size(); ++i) {
    if (state.contacts[i].active) Jt.middleCols(6 * i, 6) = state.contacts[i].J_WC.transpose();
  }
  // actuated rows: tau = h_A - B F; unactuated rows: C F = h_U
  const int nU = nv - nu;
  Eigen::MatrixXd B(nu, m6), C(nU, m6);
  Eigen::VectorXd hA(nu), hU(nU), w2(nu);
  for (int dof = 0, u = 0; dof < nv; ++dof) {
    const int k = actuator_of[dof];
    if (k >= 0) {
      B.row(k) = Jt.row(dof);
      hA(k) = state.h(dof);
      const double l = std::isfinite(limit(k)) && limit(k) > 0 ? limit(k) : kUnlimitedScale * largest;
      w2(k) = 1.0 / (l * l);
    } else {
      C.row(u) = Jt.row(dof);
      hU(u) = state.h(dof);
      ++u;
    }
  }
  // KKT of min |W (hA - B F)|^2 + eps |F|^2  s.t.  C F = hU
  const Eigen::MatrixXd H = B.transpose() * w2.asDiagonal() * B;
  const double eps = kWrenchRegularisation * std::max(1.0, H.trace() / std::max(1, m6));
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m6 + nU, m6 + nU);
  K.topLeftCorner(m6, m6) = H + eps * Eigen::MatrixXd::Identity(m6, m6);
  K.topRightCorner(m6, nU) = C.transpose();
  K.bottomLeftCorner(nU, m6) = C;
  Eigen::VectorXd rhs(m6 + nU);
  rhs.head(m6) = B.transpose() * w2.asDiagonal() * hA;
  rhs.tail(nU) = hU;
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);

  StaticStance s;
  s.wrenches = sol.head(m6);
  s.tau = hA - B * s.wrenches;
  s.residual = (C * s.wrenches - hU).norm();
  s.share = Eigen::VectorXd::Zero(nu);
  for (int k = 0; k < nu; ++k) {
    if (std::isfinite(limit(k)) && limit(k) > 0) s.share(k) = std::abs(s.tau(k)) / limit(k);
    if (s.worst < 0 || s.share(k) > s.worst_share) {
      s.worst = k;
      s.worst_share = s.share(k);
    }
  }
  return s;
}

}  // namespace poise::control
