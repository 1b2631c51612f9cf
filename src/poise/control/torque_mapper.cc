#include "poise/control/torque_mapper.h"

#include <algorithm>

namespace poise::control {


void ContactWrenchesToTorques(const RobotState& state, const Eigen::VectorXd& wrenches,
                              Eigen::VectorXd* tau) {
  // tau = J_WCom^T sum_i f_i - sum_i J_WC,i^T F_i
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero();
  tau->setZero();
  for (size_t i = 0; i < state.contacts.size(); ++i) {
    const auto F_i = wrenches.segment<6>(6 * i);
    f_sum += F_i.head<3>();
    tau->noalias() -= state.contacts[i].J_WC.transpose() * F_i;
  }
  tau->noalias() += state.J_WCom.transpose() * f_sum;
}

int TorquesToControls(const RobotInfo& info, const Eigen::VectorXd& tau,
                      Eigen::VectorXd* ctrl_unclamped, Eigen::VectorXd* ctrl) {
  int saturated = 0;
  for (int k = 0; k < info.nu; ++k) {
    // ctrl = tau / gear, clamped to ctrlrange
    const double u = tau(info.actuated_dof[k]) / info.gear(k);
    (*ctrl_unclamped)(k) = u;
    const double clamped = std::clamp(u, info.ctrl_min(k), info.ctrl_max(k));
    saturated += clamped != u ? 1 : 0;
    (*ctrl)(k) = clamped;
  }
  return saturated;
}

}  // namespace poise::control
