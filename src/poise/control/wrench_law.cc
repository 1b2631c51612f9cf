#include "poise/control/wrench_law.h"

#include "poise/math/rotation.h"

namespace poise::control {

Vector6d DesiredComWrench(const RobotInfo& info, const ComWrenchGains& gains,
                          const BalanceTargets& targets, const RobotState& state) {
  Vector6d wrench;
  // f = m g e_z + K_t (p_d - p) - D_t v   (eq. 3; gravity compensation included),
  // with a moving target's m a_d + D_t v_d (both zero for the captured targets)
  wrench.head<3>() = info.mass * (info.gravity * Eigen::Vector3d::UnitZ() + targets.a_WCom) +
                     gains.K_t.cwiseProduct(targets.p_WCom - state.p_WCom) -
                     gains.D_t.cwiseProduct(state.v_WCom - targets.v_WCom);
  // m = -2 (eta I + S(eps)) K_r eps - D_r (w - w_d)   (eq. 4-5)
  wrench.tail<3>() =
      math::OrientationSpringTorque(state.q_WB, targets.q_WB, gains.K_r.asDiagonal()) -
      gains.D_r.cwiseProduct(state.w_WB - targets.w_WB);
  return wrench;
}

}  // namespace poise::control
