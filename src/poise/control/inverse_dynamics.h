#pragma once
// Step 3 as whole-body inverse dynamics: the joint torques that, with every active foot held
// in place, make the ground push back with exactly the planned contact wrenches, on the
// rigid-body model
//     M(q) vdot + h(q, v) = S^T tau + sum_i J_i^T F_i
// (the report's eq. 14 instead maps wrenches to torques statically, tau = -sum J_i^T F_i,
// which neglects the legs' and the body's inertia: during a push the ground then does not
// push back as planned, and a foot planned at its sole's edge rocks).
//
// Per tick, with F the planned ground reactions:
//   unactuated rows (the floating base, any passive joint):  M_U vdot = J_U^T F - h_U
//   each active contact i, held at its captured pose:        J_i vdot = a_i - Jdot_i v
//     a_i = kp (pose error) - kd (frame velocity)             (the foot hold)
// solved for the accelerations vdot nearest to a joint posture reference
//     vdot_ref = posture_kp (q_home - q) - posture_kd v      (the null space of the above)
// in least squares; then tau = M vdot + h - sum_i J_i^T F_i on the actuated rows. When a
// robot with two 6-D feet has exactly 12 actuated joints the equations fix vdot, and the
// posture term has no effect in double support; on one foot it moves the free leg.
// Jdot_i v comes from differencing J_i between ticks (zero on the first tick).

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "poise/control/preset.h"
#include "poise/control/robot_state.h"
#include "poise/math/types.h"

namespace poise::control {

class InverseDynamics {
 public:
  explicit InverseDynamics(const RobotInfo& info);

  // Captures every contact frame's pose as the pose its foot holds, and forgets the
  // Jacobian history.
  void Capture(const RobotState& state);

  // Writes tau (nv): joint torques on the actuated rows; on the unactuated rows the
  // residual of their equations (zero up to rounding). wrenches: (6m) ground reactions in
  // W about each contact frame origin; inactive contacts must have zero wrench. Does not
  // allocate.
  void Compute(const Preset& preset, const RobotState& state, const Eigen::VectorXd& wrenches,
               Eigen::VectorXd* tau);

  // The accelerations of the last Compute(), (nv).
  const Eigen::VectorXd& accelerations() const { return vdot_; }

 private:
  // The equations of k active contacts: nU + 6k rows.
  struct Workspace {
    Workspace(int rows, int nv)
        : A(Eigen::MatrixXd::Zero(rows, nv)),
          b(Eigen::VectorXd::Zero(rows)),
          S(Eigen::MatrixXd::Zero(rows, rows)),
          lambda(Eigen::VectorXd::Zero(rows)),
          llt(rows) {}
    Eigen::MatrixXd A;
    Eigen::VectorXd b;
    Eigen::MatrixXd S;
    Eigen::VectorXd lambda;
    Eigen::LLT<Eigen::MatrixXd> llt;
  };

  int nv_;
  Eigen::VectorXd q_home_;            // (nu)
  std::vector<int> unactuated_;        // velocity indices without an actuator
  std::vector<int> joint_of_dof_;      // (nv) actuator index of each dof, or -1
  std::vector<Eigen::Vector3d> p_hold_;
  std::vector<Eigen::Matrix3d> R_hold_;
  std::vector<MatrixXdR> J_previous_;  // (m) contact Jacobians of the last tick
  double t_previous_ = 0;
  bool have_previous_ = false;
  std::vector<Workspace> work_;        // by number of active contacts, 0..m
  Eigen::VectorXd vdot_ref_, vdot_;
  Vector6d a_, jdot_v_;
};

}  // namespace poise::control
