#pragma once
// The plain, MuJoCo-free description of a robot and of its state at one control tick.
//
// Frames: W world (z up, gravity along -z), B floating base, C_i contact frame i (origin at
// the sole centre, z the sole normal). Wrenches are (force; moment), SI units.

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "poise/math/types.h"
#include "poise/math/wrench_cone.h"

namespace poise::control {

// A foot contact as described once by the robot config.
struct ContactInfo {
  std::string name;              // e.g. "left"
  math::SoleLimits sole;         // sole half sizes and the model's friction coefficient
};

// What the controller knows about the robot and never changes while it runs.
struct RobotInfo {
  double mass = 0;                         // total mass, kg
  double gravity = 9.81;                   // |g|, m/s^2, acting along -z of W
  int nv = 0;                              // generalized velocities (6 for the free base + joints)
  int nu = 0;                              // actuators (one per actuated joint)
  std::vector<std::string> actuator_names; // (nu)
  std::vector<int> actuated_dof;           // (nu) velocity index each actuator drives
  Eigen::VectorXd gear;                    // (nu) joint torque = gear * ctrl
  Eigen::VectorXd ctrl_min, ctrl_max;      // (nu) actuator control range (ctrl units)
  // Actuator k's joint-torque range (N m or N), lo <= hi: gear x the control range.
  std::pair<double, double> TorqueRange(int k) const {
    const double a = gear(k) * ctrl_min(k), b = gear(k) * ctrl_max(k);
    return {std::min(a, b), std::max(a, b)};
  }
  Eigen::VectorXd q_home;                  // (nu) joint positions of the standing keyframe
  // (nu) each actuated joint's own joint-space inertia M_jj at the keyframe, kg m^2, and
  // the control period, s (one tick per physics step): the joint damping and the settle
  // gains are capped per joint so that a light joint (a 50 g wrist) stays stable under
  // explicit integration (unstable past damping x timestep / M_jj = 2). Empty / 0: no cap.
  Eigen::VectorXd joint_inertia;
  double timestep = 0;
  // (nu) each actuated joint's dry friction, N m (MuJoCo's frictionloss): the most torque
  // it takes from the motor while the joint moves. Empty: none.
  Eigen::VectorXd joint_friction;
  // How soft the ground's friction is next to its normal contact, in (0, 1]: 1 when
  // friction is as soft as the normal contact (MuJoCo's pyramidal cones, whose edges mix
  // the two; or elliptic cones with impratio 1), 1 / impratio for elliptic cones. A
  // foot's creep under a steady horizontal force scales with it.
  double friction_softness = 1.0;
  std::vector<ContactInfo> contacts;       // (m) foot contacts
};

// A joint damping (N m s/rad) or stiffness (N m/rad) for actuated joint k, capped at a
// quarter of what explicit integration tolerates on that joint alone: damping x dt / M_jj
// <= 0.5, stiffness x dt^2 / M_jj <= 0.25 (w dt <= 0.5). Heavier joints keep the gain.
inline double StableDamping(const RobotInfo& info, int k, double damping) {
  if (info.joint_inertia.size() == 0 || !(info.timestep > 0)) return damping;
  return std::min(damping, 0.5 * info.joint_inertia(k) / info.timestep);
}
inline double StableStiffness(const RobotInfo& info, int k, double stiffness) {
  if (info.joint_inertia.size() == 0 || !(info.timestep > 0)) return stiffness;
  return std::min(stiffness, 0.25 * info.joint_inertia(k) / (info.timestep * info.timestep));
}

// One contact at one tick.
struct ContactState {
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();  // contact frame origin in W
  Eigen::Matrix3d R_WC = Eigen::Matrix3d::Identity();
  MatrixXdR J_WC;                                  // (6 x nv) rows: linear (3), angular (3)
  bool active = true;                              // whether it may carry load this tick
  // the most normal force it may carry this tick, N: a contact schedule ramps it down
  // before a foot lifts and up after it lands, so the load moves without a jump
  double max_normal_force = std::numeric_limits<double>::infinity();
};

// The robot's state at one tick, filled by an adapter (MuJoCo or hardware). Sized once by
// Resize(); filling it must not allocate.
struct RobotState {
  double time = 0;                                  // s
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero(); // whole-body COM in W
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero(); // its velocity, J_WCom * v
  MatrixXdR J_WCom;                                 // (3 x nv) whole-body COM Jacobian
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // base orientation
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();   // base angular velocity, in W
  Eigen::VectorXd q_joint;                          // (nu) actuated joint positions
  Eigen::VectorXd v_joint;                          // (nu) actuated joint velocities
  Eigen::VectorXd v;                                // (nv) generalized velocity
  // rigid-body dynamics M(q) vdot + h(q, v) = S^T tau + sum_i J_i^T F_i, for the
  // inverse-dynamics torque mapping: h holds gravity, Coriolis and centrifugal forces less
  // the model's passive joint forces (damping, springs)
  MatrixXdR M;                                      // (nv x nv) joint-space inertia
  Eigen::VectorXd h;                                // (nv)
  std::vector<ContactState> contacts;               // (m)
  // the sum of the ground forces that acted on the feet since the last tick, in W, N, when
  // the adapter measures them (force sensors, a simulator); else the push observer uses
  // the forces the controller planned
  bool has_measured_ground_force = false;
  Eigen::Vector3d measured_ground_force = Eigen::Vector3d::Zero();

  void Resize(const RobotInfo& info);
  // True when every number in the state is finite and q_WB is not (near) zero.
  bool IsValid() const;
};

}  // namespace poise::control
