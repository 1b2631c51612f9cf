#pragma once
// Internal to the api layer: what a poise::Simulation holds, for Controller::Compute's
// overload that reads a Simulation's state where its step left it.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/api/robot_model.h"
#include "poise/api/simulation.h"
#include "poise/mujoco/model.h"
#include "poise/sim/disturbances.h"

namespace poise::detail {

// The physics of one simulated robot. Between steps its data's position and velocity stages
// (kinematics, COM, mass matrix, bias and passive forces: mj_step1) are those of the current
// state, as they are inside `poise run` when the controller reads them.
struct SimulationState {
  SimulationState(std::shared_ptr<const RobotModel> m, const std::vector<std::string>& specs);

  void Reset();
  // the order of sim::Runner::Step: the controls, the push, then accelerations, contacts and
  // integration, the feet's ground forces; then the next state's positions and velocities
  // (the first half of the next step, which needs no control)
  void Step();
  // q as the step left it, then the current state's positions and velocities (mj_step1,
  // which normalizes the base quaternion in place)
  void Settle();

  std::shared_ptr<const RobotModel> model;
  mujoco::DataPtr data;
  sim::Disturbances pushes;
  Eigen::VectorXd wrenches, ctrl;
  Eigen::VectorXd q;  // the positions as the last step left them (before mj_step1)
  Eigen::Vector3d ground = Eigen::Vector3d::Zero();
  bool diverged = false;
};

}  // namespace poise::detail
