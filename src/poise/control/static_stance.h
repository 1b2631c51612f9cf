#pragma once
// Static feasibility of standing: the joint torques and ground wrenches that hold a robot
// at rest in its current posture with every active contact on the ground,
//     h(q, 0) = S^T tau + sum_i J_i^T F_i,
// chosen to keep the torques smallest relative to their limits. Used by `poise robot
// check` to tell whether the motors can hold the standing keyframe.

#include <Eigen/Core>

#include "poise/control/robot_state.h"

namespace poise::control {

struct StaticStance {
  Eigen::VectorXd tau;       // (nu) joint torques, N m (or N)
  Eigen::VectorXd wrenches;  // (6m) ground reactions in W about each contact frame origin
  Eigen::VectorXd share;     // (nu) |tau| / torque limit (0 for an unlimited actuator)
  int worst = -1;            // actuator with the largest share
  double worst_share = 0;
  double residual = 0;       // |unactuated rows' equilibrium error|, N: > 0 when the contacts
                             // cannot hold the base and the passive joints at all
};

// state.h must hold the static generalized forces (gravity less passive forces, velocity
// zero). Minimises sum_k (tau_k / limit_k)^2 + eps |F|^2 subject to the unactuated rows
// (floating base, passive joints) balanced exactly; an unlimited actuator is weighted as
// if its limit were kUnlimitedScale times the largest finite one.
StaticStance SolveStaticStance(const RobotInfo& info, const RobotState& state);

// The largest horizontal force along `direction` (W; its horizontal part, normalised, is
// used) at the whole-body COM that the robot can hold at rest in its current posture: the
// generalized forces h(q, 0) - J_com^T f balanced by actuated torques within their limits
// and by wrenches of the active contacts inside their soles' contact wrench cones (the
// model's friction, the whole sole; math::SoleConeRowsWorld). It is what the actuators let
// the centre of pressure reach: weak ankles hold it short of the sole's edge. Bisects a
// feasibility QP up to `upper` N, to `resolution` N; returns `upper` when that is held and
// 0 when not even standing is. state.h as for SolveStaticStance. Throws
// std::invalid_argument for a non-positive upper or resolution or a vertical direction.
// Without torque_limits the torques are free: the largest push the soles alone allow.
double MaxStaticPush(const RobotInfo& info, const RobotState& state,
                     const Eigen::Vector3d& direction, double upper, double resolution,
                     bool torque_limits = true);

// The actuation share along a horizontal direction: of the largest static push at the COM
// the soles alone allow (MaxStaticPush without torque limits), the share the torque limits
// also allow, in [0, 1] (1 when the soles allow none). Both searches run on the same bracket
// (up to 2 max(mu, 1) m g) and resolution (1e-4 m g, far below the 2% push searches
// resolve): where the torque limits never bind they test the same forces with the same
// outcomes, and the share is exactly 1.
double ActuationShare(const RobotInfo& info, const RobotState& state,
                      const Eigen::Vector3d& direction);

}  // namespace poise::control
