#include "poise/control/robot_state.h"

#include <cmath>

namespace poise::control {

namespace {
constexpr double kMinQuaternionNorm = 1e-6;
}  // namespace

void RobotState::Resize(const RobotInfo& info) {
  J_WCom.setZero(3, info.nv);
  q_joint.setZero(info.nu);
  v_joint.setZero(info.nu);
  v.setZero(info.nv);
  M.setIdentity(info.nv, info.nv);
  h.setZero(info.nv);
  contacts.resize(info.contacts.size());
  for (ContactState& c : contacts) c.J_WC.setZero(6, info.nv);
}

bool RobotState::IsValid() const {
  bool ok = std::isfinite(time) && p_WCom.allFinite() && v_WCom.allFinite() &&
            J_WCom.allFinite() && q_WB.coeffs().allFinite() && w_WB.allFinite() &&
            q_joint.allFinite() && v_joint.allFinite() && v.allFinite() && M.allFinite() &&
            h.allFinite();
  for (const ContactState& c : contacts) {
    ok = ok && c.p_WC.allFinite() && c.R_WC.allFinite() && c.J_WC.allFinite() &&
         c.max_normal_force >= 0;  // false for NaN; +inf is no limit
  }
  // any non-zero quaternion is an orientation (it is normalized where used); a (near-)zero
  // one has none to track
  return ok && q_WB.norm() > kMinQuaternionNorm;
}

}  // namespace poise::control
