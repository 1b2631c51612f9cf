#include "poise/control/push_observer.h"

namespace poise::control {

namespace {
// a longer gap than this between ticks (a pause, a reset) restarts the observer
constexpr double kMaxStep = 0.05;  // s
}  // namespace

Eigen::Vector2d PushObserver::Update(const RobotInfo& info, double gain, const RobotState& state,
                                     const Eigen::Vector3d& previous_ground_force) {
  const Eigen::Vector2d momentum = info.mass * state.v_WCom.head<2>();
  const double dt = state.time - t_previous_;
  t_previous_ = state.time;
  if (gain <= 0 || !started_ || !(dt > 0) || dt > kMaxStep) {
    started_ = gain > 0;
    momentum0_ = momentum;
    integral_.setZero();
    estimate_.setZero();
    return estimate_;
  }
  // gravity has no horizontal part in W
  integral_ += dt * (previous_ground_force.head<2>() + estimate_);
  estimate_ = gain * (momentum - momentum0_ - integral_);
  return estimate_;
}

}  // namespace poise::control
