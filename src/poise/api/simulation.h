#pragma once
// poise's own MuJoCo simulation of a robot, stepped by the caller: the physics of `poise run`
// with the loop opened, for driving poise::Controller (or any controller) from outside. It
// starts as `poise run` does (the standing keyframe set on the floor, t = 0) and applies the
// pushes it was given at the base's COM, as `poise run --push` does; each Step() is one
// physics step of the model's timestep.
//
//   poise::Simulation sim(robot, {"force,dir=x,mag=15,start=1.5,dur=0.1"});
//   while (sim.time() < 3) {
//     controller.Compute(sim.time(), sim.q(), sim.v(), tau, &sim.ground_force());
//     sim.Step(tau);
//   }

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/api/controller.h"

namespace poise {

class Simulation;
namespace detail {
struct SimulationState;
SimulationState& StateOf(Simulation& sim);  // (internal: poise/api/simulation_state.h)
}  // namespace detail

class Simulation {
 public:
  // pushes: as `poise run --push` takes them (KIND,dir=...,mag=...,start=...,dur=...,
  // README, The command line). Throws std::invalid_argument naming a bad push.
  explicit Simulation(const Robot& robot, const std::vector<std::string>& pushes = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Back to the start: the keyframe on the floor, t = 0.
  void Reset();
  // One physics step with these actuator torques (nu, Robot::actuator_names() order, N m or
  // N; MuJoCo clamps them to the actuators' ranges). Step(tau) with a tau of the wrong size
  // or not finite throws std::invalid_argument (nothing is stepped).
  void Step(const Eigen::Ref<const Eigen::VectorXd>& tau);
  // The same with MuJoCo controls (tau / gear, Controller::ctrl()).
  void StepControls(const Eigen::Ref<const Eigen::VectorXd>& ctrl);

  double time() const;  // s
  // The state as the last step left it, in Controller::Compute's conventions; views valid
  // until the next Step() or Reset().
  Eigen::Map<const Eigen::VectorXd> q() const;
  Eigen::Map<const Eigen::VectorXd> v() const;
  // The sum of the ground's forces on the feet in the last step (W, N; zero before the first)
  const Eigen::Vector3d& ground_force() const;
  // The push force and torque applied in the last step (W; at the base's COM)
  const Eigen::Vector3d& push_force() const;
  // True once MuJoCo found the state unstable and reset it (the run cannot go on).
  bool diverged() const;

 private:
  friend detail::SimulationState& detail::StateOf(Simulation& sim);
  std::unique_ptr<detail::SimulationState> state_;
};

}  // namespace poise
