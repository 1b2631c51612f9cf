#include "poise/api/controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <mujoco/mujoco.h>

#include "poise/api/robot_model.h"
#include "poise/api/simulation_state.h"
#include "poise/config/presets.h"
#include "poise/config/robot_config.h"
#include "poise/control/balance_controller.h"
#include "poise/math/finite.h"
#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/contact_scheduler.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/stance_schedule.h"

namespace poise {

namespace detail {

// A controller with its own mjData for the model's kinematics and dynamics.
struct ControllerState {
  ControllerState(std::shared_ptr<const RobotModel> m, const ControllerOptions& options)
      : model(std::move(m)),
        controller(model->robot.info(), model->presets.Find(options.preset),
                   model->robot.config().settle),
        scheduler(model->robot.info(), model->robot.config().settle.duration,
                  options.one_foot.empty() ? sim::OneFootStance{}
                                           : sim::ParseOneFootStance(options.one_foot)),
        data(mujoco::MakeData(model->robot.model())) {
    const mujoco::Robot& r = model->robot;
    // the checks poise run makes of a schedule: each phase at least one physics step
    sim::RequireStepLongPhases(scheduler.schedule(), r.info().timestep);
    sim::EnablePresetStepping(controller.preset(), r, !options.one_foot.empty(), &scheduler);
    state.Resize(r.info());
    command = controller.MakeCommand();
    in_contact.assign(r.info().contacts.size(), true);
    r.ResetToKeyframe(data.get());
    Reset();
  }

  void Reset() {
    controller.Reset();
    scheduler.Reset(&controller);
    command = controller.MakeCommand();
    have_last = false;
  }

  std::shared_ptr<const RobotModel> model;
  control::BalanceController controller;
  sim::ContactScheduler scheduler;
  mujoco::DataPtr data;
  control::RobotState state;
  control::Command command;
  std::vector<bool> in_contact;
  double last_t = 0;
  bool have_last = false;
  double compute_us = 0;
};

}  // namespace detail

const char* ToString(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kWrongSize: return "wrong size";
    case Status::kNotFinite: return "not finite";
    case Status::kTimeNotAdvancing: return "time not advancing";
    case Status::kSolverFailed: return "solver failed";
    case Status::kNoContact: return "no contact";
    case Status::kOtherRobot: return "other robot";
  }
  return "unknown";
}

namespace detail {
std::shared_ptr<const RobotModel> ModelOf(const Robot& robot) { return robot.model_; }
}  // namespace detail

Robot::Robot(const std::string& config_path)
    : model_(std::make_shared<const detail::RobotModel>(config_path)) {}
Robot::~Robot() = default;
Robot::Robot(const Robot&) = default;
Robot& Robot::operator=(const Robot&) = default;

const std::string& Robot::name() const { return model_->robot.config().name; }
int Robot::nq() const { return model_->robot.model()->nq; }
int Robot::nv() const { return model_->robot.model()->nv; }
int Robot::nu() const { return model_->robot.info().nu; }
double Robot::timestep() const { return model_->robot.info().timestep; }
double Robot::mass() const { return model_->robot.info().mass; }
const std::vector<std::string>& Robot::position_names() const { return model_->position_names; }
const std::vector<std::string>& Robot::velocity_names() const { return model_->velocity_names; }
const std::vector<std::string>& Robot::actuator_names() const {
  return model_->robot.info().actuator_names;
}
const std::vector<std::string>& Robot::contact_names() const { return model_->contact_names; }
const Eigen::VectorXd& Robot::standing_q() const { return model_->robot.standing_qpos(); }
std::vector<std::string> Robot::preset_names() const { return model_->preset_names; }
const std::string& Robot::default_preset() const { return model_->presets.default_preset; }

Controller::Controller(const Robot& robot, const ControllerOptions& options)
    : state_(std::make_unique<detail::ControllerState>(detail::ModelOf(robot), options)) {}

Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

void Controller::Reset() { state_->Reset(); }

bool Controller::SetPushEstimate(const Eigen::Vector2d& force) {
  if (!force.allFinite()) return false;
  state_->controller.SetKnownPush(&force);
  return true;
}
void Controller::ClearPushEstimate() { state_->controller.SetKnownPush(nullptr); }
const Eigen::Vector2d& Controller::push_estimate() const { return state_->command.push_estimate; }

namespace detail {

namespace {

Status FromControlStatus(control::ControlStatus s) {
  switch (s) {
    case control::ControlStatus::kOk: return Status::kOk;
    case control::ControlStatus::kInvalidState: return Status::kNotFinite;
    case control::ControlStatus::kSolverFailed: return Status::kSolverFailed;
    case control::ControlStatus::kNoContact: return Status::kNoContact;
  }
  return Status::kOk;
}

}  // namespace

// One tick's bookkeeping: the wall time, and zero torques for a refused state.
class Tick {
 public:
  Tick(ControllerState* s, Eigen::Ref<Eigen::VectorXd>* tau)
      : s_(*s), tau_(*tau), start_(std::chrono::steady_clock::now()) {}
  Status Done(Status status) {
    s_.compute_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() -
                                                              start_).count();
    return status;
  }
  Status Refuse(Status status) {
    if (tau_.size() == s_.model->robot.info().nu) tau_.setZero();
    s_.command.ctrl.setZero();
    return Done(status);
  }
  // Refuses a time that does not advance; else takes it as the last tick's.
  bool Advances(double t) {
    if (s_.have_last && !(t > s_.last_t)) return false;
    s_.last_t = t;
    s_.have_last = true;
    return true;
  }
  // The controller on a state whose kinematics and dynamics d holds.
  Status Control(mjData* d, const Eigen::Vector3d* ground_force) {
    const mujoco::Robot& robot = s_.model->robot;
    const control::RobotInfo& info = robot.info();
    robot.ExtractState(d, &s_.state);
    s_.state.has_measured_ground_force = ground_force != nullptr;
    if (ground_force != nullptr) s_.state.measured_ground_force = *ground_force;
    s_.scheduler.Apply(&s_.state, &s_.controller, s_.command.push_estimate);
    s_.controller.Compute(s_.state, &s_.command);
    for (int k = 0; k < info.nu; ++k) tau_(k) = s_.command.ctrl(k) * info.gear(k);
    for (size_t i = 0; i < s_.in_contact.size(); ++i) {
      s_.in_contact[i] = s_.state.contacts[i].active;
    }
    return Done(FromControlStatus(s_.command.status));
  }

 private:
  ControllerState& s_;
  Eigen::Ref<Eigen::VectorXd>& tau_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace detail

Status Controller::Compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           Eigen::Ref<Eigen::VectorXd> tau, const Eigen::Vector3d* ground_force) {
  detail::ControllerState& s = *state_;
  detail::Tick tick(&s, &tau);
  const mjModel* m = s.model->robot.model();
  if (q.size() != m->nq || v.size() != m->nv || tau.size() != s.model->robot.info().nu) {
    return tick.Refuse(Status::kWrongSize);
  }
  if (!std::isfinite(t) || !math::AllFinite(q) || !math::AllFinite(v)) {
    return tick.Refuse(Status::kNotFinite);
  }
  if (!tick.Advances(t)) return tick.Refuse(Status::kTimeNotAdvancing);
  mjData* d = s.data.get();
  d->time = t;
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q(i);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = v(i);
  // the stages the state is read from, without the collision detection and the constraints
  // a simulation step also makes (mj_fwdPosition): kinematics (the base quaternion normalized
  // in place, as a step does), the COM, tendons, the mass matrix; then the velocity stage
  // (passive and bias forces)
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_tendon(m, d);
  mj_crb(m, d);
  mj_fwdVelocity(m, d);
  return tick.Control(d, ground_force);
}

Status Controller::Compute(Simulation& sim, Eigen::Ref<Eigen::VectorXd> tau) {
  detail::ControllerState& s = *state_;
  detail::Tick tick(&s, &tau);
  detail::SimulationState& physics = detail::StateOf(sim);
  if (physics.model != s.model) return tick.Refuse(Status::kOtherRobot);
  if (tau.size() != s.model->robot.info().nu) return tick.Refuse(Status::kWrongSize);
  if (physics.diverged) return tick.Refuse(Status::kNotFinite);
  if (!tick.Advances(physics.data->time)) return tick.Refuse(Status::kTimeNotAdvancing);
  return tick.Control(physics.data.get(), &physics.ground);
}

const Eigen::VectorXd& Controller::ctrl() const { return state_->command.ctrl; }
const Eigen::VectorXd& Controller::planned_wrenches() const {
  return state_->command.distribution.wrenches;
}
const Eigen::Matrix<double, 6, 1>& Controller::desired_wrench() const {
  return state_->command.wrench_desired;
}
bool Controller::balancing() const { return state_->controller.balancing(); }
const Eigen::Vector3d& Controller::com() const { return state_->state.p_WCom; }
Eigen::Vector3d Controller::com_target() const { return state_->controller.com_target(); }
Eigen::Vector2d Controller::capture_point() const {
  const control::RobotState& s = state_->state;
  double ground = 0;
  for (const control::ContactState& c : s.contacts) ground += c.p_WC.z();
  if (!s.contacts.empty()) ground /= static_cast<double>(s.contacts.size());
  const double h = s.p_WCom.z() - ground;
  const double w = std::sqrt(state_->model->robot.info().gravity / std::max(h, 1e-6));
  return s.p_WCom.head<2>() + s.v_WCom.head<2>() / w;
}
const std::vector<bool>& Controller::feet_in_contact() const { return state_->in_contact; }
double Controller::compute_us() const { return state_->compute_us; }
const std::string& Controller::preset() const { return state_->controller.preset().name; }

}  // namespace poise
