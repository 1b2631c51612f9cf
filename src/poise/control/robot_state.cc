#include "poise/control/robot_state.h"

#include <cmath>

#include "poise/math/finite.h"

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
  using math::AllFinite;
  bool ok = std::isfinite(time) && AllFinite(p_WCom) && AllFinite(v_WCom) &&
            AllFinite(J_WCom) && AllFinite(q_WB.coeffs()) && AllFinite(w_WB) &&
            AllFinite(q_joint) && AllFinite(v_joint) && AllFinite(v) && AllFinite(M) &&
            AllFinite(h);
  for (const ContactState& c : contacts) {
    ok = ok && AllFinite(c.p_WC) && AllFinite(c.R_WC) && AllFinite(c.J_WC) &&
         c.max_normal_force >= 0;  // false for NaN; +inf is no limit
  }
  // any non-zero quaternion is an orientation (it is normalized where used); a (near-)zero
  // one has none to track
  return ok && q_WB.norm() > kMinQuaternionNorm;
}

}  // namespace poise::control
