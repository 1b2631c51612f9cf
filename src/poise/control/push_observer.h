#pragma once
// An estimate of the external horizontal force on the robot (a push, a payload, a slope),
// from its linear momentum: with the ground reactions f_i measured (force sensors, the
// simulator: RobotState::measured_ground_force) or, without them, those the controller
// planned,
//     m dv/dt = sum_i f_i + m g + f_ext,
// the momentum observer
//     r(t) = K [ m v(t) - m v(0) - integral_0^t (sum_i f_i + m g + r) ]
// obeys dr/dt = K (f_ext - r): r is f_ext low-passed at K rad/s, with no differentiation of
// a measured velocity. The capture-point law adds r / (m w^2) to its centre of pressure, so
// a push held on the robot is met at once rather than after the COM has drifted with it.
// Planned forces make r hold, besides the push, whatever the ground did not deliver of the
// plan: on feet that rock on a few contact points (mesh soles) that part oscillates, and
// at a gain near the rocking's frequency the observer feeds it back (a 14 Hz sway on
// Dodo's mesh-foot variant that walks the feet 4 mm in 20 s); measured forces leave r the
// push alone.

#include <Eigen/Core>

#include "poise/control/robot_state.h"

namespace poise::control {

// The largest push-observer gain times the timestep a controller takes: the discrete update
// r += K dt (f_ext - r) follows f_ext without overshoot up to K dt = 1, diverges past 2.
inline constexpr double kMaxObserverGainSteps = 1.0;

class PushObserver {
 public:
  // Forgets the history; the next Update starts from zero force.
  void Reset() { started_ = false; }

  // One tick: the state, and the sum of the ground forces acting since the previous tick
  // (measured, or planned at the previous tick). Returns the estimate (x, y), N. gain: K, 1/s (0: always zero).
  Eigen::Vector2d Update(const RobotInfo& info, double gain, const RobotState& state,
                         const Eigen::Vector3d& previous_ground_force);

 private:
  bool started_ = false;
  double t_previous_ = 0;
  Eigen::Vector2d momentum0_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
};

}  // namespace poise::control
