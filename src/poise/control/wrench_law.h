#pragma once
// Step 1: the desired wrench at the COM (report eq. 2-5).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "poise/control/robot_state.h"
#include "poise/math/types.h"

namespace poise::control {

// Step 1's gains, diagonal, on world axes (report eq. 3-5).
struct ComWrenchGains {
  Eigen::Vector3d K_t = Eigen::Vector3d::Zero();  // N/m
  Eigen::Vector3d D_t = Eigen::Vector3d::Zero();  // N s/m
  Eigen::Vector3d K_r = Eigen::Vector3d::Zero();  // N m (per unit of quaternion error)
  Eigen::Vector3d D_r = Eigen::Vector3d::Zero();  // N m s/rad
};

// Targets captured at the end of the settle phase (report Fig. 8).
struct BalanceTargets {
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();            // desired COM position
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();    // desired base orientation
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();              // desired angular velocity
  // A moving COM target's velocity (m/s) and acceleration (m/s^2, fed forward as m a_d);
  // zero for the captured targets (report eq. 3 regulates to rest).
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_WCom = Eigen::Vector3d::Zero();
};

// The wrench the environment must apply to the robot, about its COM, in W:
//   f = m g e_z + K_t (p_d - p) - D_t v                       (report eq. 3)
//       + m a_d + D_t v_d                                      (a moving target)
//   m = m_r(q_WB, q_d) - D_r (w - w_d)                         (report eq. 4-5)
// The report writes eq. 5 with a rotation to the base frame; poise keeps every term in W,
// so the diagonal gains act on world axes.
Vector6d DesiredComWrench(const RobotInfo& info, const ComWrenchGains& gains,
                          const BalanceTargets& targets, const RobotState& state);

}  // namespace poise::control
