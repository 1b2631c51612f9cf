#include "poise/api/simulation.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <mujoco/mujoco.h>

#include "poise/api/robot_model.h"
#include "poise/api/simulation_state.h"
#include "poise/math/finite.h"
#include "poise/mujoco/model.h"
#include "poise/sim/disturbances.h"
#include "poise/sim/faults.h"
#include "poise/sim/push.h"

namespace poise {

namespace detail {

namespace {

std::vector<sim::Push> ParsePushes(const std::vector<std::string>& specs) {
  std::vector<sim::Push> pushes;
  for (const std::string& s : specs) pushes.push_back(sim::ParsePush(s));
  return pushes;
}

}  // namespace

SimulationState::SimulationState(std::shared_ptr<const RobotModel> m,
                                 const std::vector<std::string>& specs)
    : model(std::move(m)),
      data(mujoco::MakeData(model->robot.model())),
      pushes(model->robot.model(), model->robot.base_body(), ParsePushes(specs)) {
  const size_t feet = model->robot.info().contacts.size();
  wrenches.setZero(6 * static_cast<Eigen::Index>(feet));
  ctrl.setZero(model->robot.info().nu);
  Reset();
}

void SimulationState::Reset() {
  const mujoco::Robot& r = model->robot;
  r.ResetToKeyframe(data.get(), r.model());
  sim::PlaceOnFloor(r, sim::Faults{}, r.model(), data.get());
  pushes.Reset();
  ground.setZero();
  diverged = false;
  Settle();
}

void SimulationState::Step() {
  const mujoco::Robot& r = model->robot;
  const mjModel* m = r.model();
  mjData* d = data.get();
  // MuJoCo resets its data after an instability (mj_step2: a bad acceleration; mj_step1: a
  // bad position or velocity), the time back to 0
  const double before = d->time;
  r.ApplyControls(ctrl, d);
  pushes.Apply(d);
  mj_step2(m, d);
  r.MeasureContactWrenches(d, &wrenches);
  ground = mujoco::Robot::TotalForce(wrenches);
  Settle();
  if (!(d->time > before)) diverged = true;
}

void SimulationState::Settle() {
  const mjModel* m = model->robot.model();
  mjData* d = data.get();
  q = Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq);
  mj_step1(m, d);
}

SimulationState& StateOf(Simulation& sim) { return *sim.state_; }

}  // namespace detail

Simulation::Simulation(const Robot& robot, const std::vector<std::string>& pushes)
    : state_(std::make_unique<detail::SimulationState>(detail::ModelOf(robot), pushes)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::Reset() { state_->Reset(); }

namespace {

// Throws std::invalid_argument naming the call and the vector unless it has one finite
// entry per actuator.
void RequireActuatorVector(const char* call, const char* name,
                           const Eigen::Ref<const Eigen::VectorXd>& x, int nu) {
  if (x.size() != nu) {
    throw std::invalid_argument(std::string("Simulation::") + call + ": " + name + " has " +
                                std::to_string(x.size()) + " entries, the robot has " +
                                std::to_string(nu) + " actuators");
  }
  if (!math::AllFinite(x)) {
    throw std::invalid_argument(std::string("Simulation::") + call + ": " + name + " is not finite");
  }
}

}  // namespace

void Simulation::Step(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const control::RobotInfo& info = state_->model->robot.info();
  RequireActuatorVector("Step", "tau", tau, info.nu);
  state_->ctrl = tau.cwiseQuotient(info.gear);
  state_->Step();
}

void Simulation::StepControls(const Eigen::Ref<const Eigen::VectorXd>& ctrl) {
  RequireActuatorVector("StepControls", "ctrl", ctrl, state_->model->robot.info().nu);
  state_->ctrl = ctrl;
  state_->Step();
}

double Simulation::time() const { return state_->data->time; }
Eigen::Map<const Eigen::VectorXd> Simulation::q() const {
  return {state_->q.data(), state_->q.size()};
}
Eigen::Map<const Eigen::VectorXd> Simulation::v() const {
  return {state_->data->qvel, state_->model->robot.model()->nv};
}
const Eigen::Vector3d& Simulation::ground_force() const { return state_->ground; }
const Eigen::Vector3d& Simulation::push_force() const { return state_->pushes.force_W(); }
bool Simulation::diverged() const { return state_->diverged; }

}  // namespace poise
