#pragma once
// Step 3: joint torques from the planned contact wrenches (report eq. 14).

#include <Eigen/Core>

#include "poise/control/inverse_dynamics.h"
#include "poise/control/robot_state.h"

namespace poise::control {

// How step 3 turns the planned contact wrenches into joint torques.
enum class TorqueMapping {
  kJacobianTranspose,  // tau = -sum_i J_i^T F_i with COM-relative Jacobians (report eq. 14)
  kInverseDynamics,    // whole-body inverse dynamics with held feet (inverse_dynamics.h)
};
inline const char* ToString(TorqueMapping t) {
  switch (t) {
    case TorqueMapping::kJacobianTranspose: return "jacobian-transpose";
    case TorqueMapping::kInverseDynamics: return "inverse-dynamics";
  }
  return "?";
}

// Step 3's method and gains.
struct TorqueMappingParams {
  TorqueMapping method = TorqueMapping::kJacobianTranspose;
  // joint velocity damping added to the torques, N m s/rad (0 = none, as the report),
  // capped per joint by StableDamping (robot_state.h)
  double joint_damping = 0;
  InverseDynamicsGains inverse_dynamics;  // used by kInverseDynamics only
};

// Writes the generalized forces (nv) that make the legs deliver the ground reactions F_i:
//     tau = - sum_i J_i^T F_i,    J_i = [J_p,i - J_WCom ; J_w,i]   (report eq. 14, Fig. 14)
// with J_i the Jacobian of contact frame i relative to the COM. The report writes
// tau = sum_i J_i^T F_i with F_i the wrench the foot applies to the ground; poise plans
// ground reactions (the wrench the ground applies to the foot), hence the minus sign.
// Expanded, tau = J_WCom^T sum_i f_i - sum_i J_WC,i^T F_i: the first term is the legs'
// gravity compensation when sum_i f_i = m g. Rows of the free base are not actuated.
// wrenches: (6m) in W; tau: (nv), preallocated.
void ContactWrenchesToTorques(const RobotState& state, const Eigen::VectorXd& wrenches,
                              Eigen::VectorXd* tau);

// Maps generalized forces to actuator controls, clamped to each actuator's range.
// tau: (nv); ctrl_unclamped, ctrl: (nu). Returns how many actuators were clamped.
int TorquesToControls(const RobotInfo& info, const Eigen::VectorXd& tau,
                      Eigen::VectorXd* ctrl_unclamped, Eigen::VectorXd* ctrl);

}  // namespace poise::control
