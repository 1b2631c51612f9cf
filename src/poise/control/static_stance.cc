#include "poise/control/static_stance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <Eigen/LU>

#include "poise/math/wrench_cone.h"
#include "poise/qp/dense_qp.h"

namespace poise::control {

namespace {

// Weight of an unlimited actuator, relative to the largest finite limit.
constexpr double kUnlimitedScale = 100.0;
// ActuationShare's search resolution, a share of the weight.
constexpr double kActuationResolution = 1e-4;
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

double MaxStaticPush(const RobotInfo& info, const RobotState& state,
                     const Eigen::Vector3d& direction, double upper, double resolution,
                     bool torque_limits) {
  Eigen::Vector3d u(direction.x(), direction.y(), 0.0);
  if (!(upper > 0) || !(resolution > 0) || !(u.norm() > 1e-9)) {
    throw std::invalid_argument(
        "MaxStaticPush needs a positive upper bound and resolution and a horizontal direction");
  }
  u.normalize();
  const int nv = info.nv;
  const int nu = info.nu;
  std::vector<int> active;
  for (size_t i = 0; i < info.contacts.size(); ++i) {
    if (state.contacts[i].active) active.push_back(static_cast<int>(i));
  }
  if (active.empty()) return 0;
  const int n = 6 * static_cast<int>(active.size());
  std::vector<int> actuator_of(nv, -1);
  for (int k = 0; k < nu; ++k) actuator_of[info.actuated_dof[k]] = k;
  // J^T of the active contacts; rows split into actuated (tau = h_A - B F) and unactuated
  // (U F = h_U)
  Eigen::MatrixXd Jt(nv, n);
  for (size_t j = 0; j < active.size(); ++j) {
    Jt.middleCols(6 * j, 6) = state.contacts[active[j]].J_WC.transpose();
  }
  // an unactuated dof the contacts do not reach (a passive joint away from the legs) is not
  // the feet's to balance: its row is left out
  const double reach_tol = 1e-9 * std::max(1.0, Jt.cwiseAbs().maxCoeff());
  Eigen::VectorXi row_of = Eigen::VectorXi::Constant(nv, -1);
  int nU = 0;
  for (int dof = 0; dof < nv; ++dof) {
    if (actuator_of[dof] < 0 && Jt.row(dof).cwiseAbs().maxCoeff() > reach_tol) row_of(dof) = nU++;
  }
  Eigen::MatrixXd B(nu, n), U(nU, n);
  for (int dof = 0; dof < nv; ++dof) {
    if (actuator_of[dof] >= 0) B.row(actuator_of[dof]) = Jt.row(dof);
    if (row_of(dof) >= 0) U.row(row_of(dof)) = Jt.row(dof);
  }
  // inequalities: each sole's cone, then lo <= h_A - B F <= hi for the limited actuators
  const int cone_rows = math::kSoleConeRows * static_cast<int>(active.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(cone_rows + 2 * nu, n);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(cone_rows + 2 * nu);
  for (size_t j = 0; j < active.size(); ++j) {
    C.block(math::kSoleConeRows * j, 6 * j, math::kSoleConeRows, 6) = math::SoleConeRowsWorld(
        info.contacts[active[j]].sole, state.contacts[active[j]].R_WC);
  }
  Eigen::VectorXd lo(nu), hi(nu);
  for (int k = 0; k < nu; ++k) std::tie(lo(k), hi(k)) = info.TorqueRange(k);
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  qp::DenseQpSolver solver(n, nU, cone_rows + 2 * nu);
  Eigen::VectorXd x(n), hA(nu), hU(nU);
  // whether the push f u is held: the static forces less the push's J_com^T f u
  const auto held = [&](double f) {
    const Eigen::VectorXd h = state.h - state.J_WCom.transpose() * (f * u);
    for (int dof = 0; dof < nv; ++dof) {
      const int k = actuator_of[dof];
      if (k >= 0) hA(k) = h(dof);
      if (row_of(dof) >= 0) hU(row_of(dof)) = h(dof);
    }
    for (int k = 0; k < nu; ++k) {
      const bool limited = torque_limits && std::isfinite(lo(k)) && std::isfinite(hi(k));
      // -B F >= lo - h_A  and  B F >= h_A - hi (zero rows, always met, when unlimited)
      C.row(cone_rows + 2 * k) = limited ? Eigen::RowVectorXd(-B.row(k)) : Eigen::RowVectorXd::Zero(n);
      C.row(cone_rows + 2 * k + 1) = limited ? Eigen::RowVectorXd(B.row(k)) : Eigen::RowVectorXd::Zero(n);
      d(cone_rows + 2 * k) = limited ? lo(k) - hA(k) : -1.0;
      d(cone_rows + 2 * k + 1) = limited ? hA(k) - hi(k) : -1.0;
    }
    return solver.Solve(H, g, U, hU, C, d, &x).status == qp::Status::kSolved;
  };
  if (held(upper)) return upper;
  if (!held(0.0)) return 0;
  double a = 0, b = upper;
  while (b - a > resolution) {
    const double mid = 0.5 * (a + b);
    (held(mid) ? a : b) = mid;
  }
  return a;
}

double ActuationShare(const RobotInfo& info, const RobotState& state,
                      const Eigen::Vector3d& direction) {
  double mu = 0;
  for (const ContactInfo& c : info.contacts) mu = std::max(mu, c.sole.mu);
  const double weight = info.mass * info.gravity;
  const double upper = 2.0 * std::max(mu, 1.0) * weight;
  const double resolution = kActuationResolution * weight;
  const double soles = MaxStaticPush(info, state, direction, upper, resolution, false);
  if (soles <= 0) return 1.0;
  const double held = MaxStaticPush(info, state, direction, upper, resolution, true);
  return std::clamp(held / soles, 0.0, 1.0);
}

}  // namespace poise::control
