#include "poise/sim/runner.h"

#include <cmath>
#include <stdexcept>

#include "poise/math/rotation.h"

namespace poise::sim {

namespace {

double RadToDeg(double r) { return r * 180.0 / M_PI; }

}  // namespace

Runner::Runner(const mujoco::Robot& robot, const control::Preset& preset, RunOptions options)
    : robot_(robot),
      options_(std::move(options)),
      data_(mujoco::MakeData(robot.model())),
      controller_(robot.info(), preset, robot.config().settle) {
  if (!std::isfinite(options_.duration) || options_.duration <= 0) {
    throw std::invalid_argument("run duration must be finite and > 0");
  }
  const mjModel* m = robot_.model();
  for (size_t i = 0; i < options_.pushes.size(); ++i) {
    const Push& p = options_.pushes[i];
    const std::string what = "push " + std::to_string(i + 1);
    ValidatePush(p, what);
    int body = -1;
    if (!p.body.empty()) {
      body = mj_name2id(m, mjOBJ_BODY, p.body.c_str());
      if (body <= 0) throw std::invalid_argument(what + ": no body named '" + p.body + "'");
    }
    push_bodies_.push_back(body);
  }
  state_.Resize(robot_.info());
  command_ = controller_.MakeCommand();
  const Eigen::Index m6 = 6 * static_cast<Eigen::Index>(robot_.info().contacts.size());
  measured_.setZero(m6);
  contact_points_.setZero(m6 / 6);
  contact_positions_.resize(robot_.info().contacts.size());
  Reset();
}

void Runner::Reset() {
  robot_.ResetToKeyframe(data_.get());
  controller_.Reset();
  command_ = controller_.MakeCommand();
  measured_.setZero();
  push_force_.setZero();
  push_torque_.setZero();
  const double base_height = data_->xpos[3 * robot_.base_body() + 2];
  metrics_.Reset(robot_.config().name, controller_.preset().name, options_.fall,
                 options_.recovery, options_.pushes, base_height);
}

void Runner::ApplyPushes() {
  mjData* d = data_.get();
  const mjModel* m = robot_.model();
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  push_force_.setZero();
  push_torque_.setZero();
  const int base = robot_.base_body();
  for (size_t i = 0; i < options_.pushes.size(); ++i) {
    const Push& p = options_.pushes[i];
    if (!p.ActiveAt(d->time)) continue;
    const int body = push_bodies_[i] >= 0 ? push_bodies_[i] : base;
    double* frc = d->xfrc_applied + 6 * body;
    const Eigen::Vector3d v = p.vector();
    if (p.kind == PushKind::kForce) {
      // xfrc_applied acts at the body's COM; a force at the whole-body COM adds the
      // moment (p_Com - p_BodyCom) x f about it
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      if (push_bodies_[i] < 0) {
        const Eigen::Vector3d p_com(d->subtree_com + 3 * base);
        const Eigen::Vector3d p_body(d->xipos + 3 * body);
        moment = (p_com - p_body).cross(v);
      }
      for (int k = 0; k < 3; ++k) {
        frc[k] += v(k);
        frc[3 + k] += moment(k);
      }
      push_force_ += v;
    } else {
      for (int k = 0; k < 3; ++k) frc[3 + k] += v(k);
      push_torque_ += v;
    }
  }
}

void Runner::Step() {
  const mjModel* m = robot_.model();
  mjData* d = data_.get();
  // positions and velocities of this tick
  mj_step1(m, d);
  robot_.ExtractState(d, &state_);
  controller_.Compute(state_, &command_);
  robot_.ApplyControls(command_, d);
  ApplyPushes();
  // accelerations, contact forces, integration
  mj_step2(m, d);
  robot_.MeasureContactWrenches(d, &measured_, &contact_points_);

  // metrics, from the state the controller saw this tick
  MetricsTracker::Tick t;
  t.time = state_.time;
  t.balancing = command_.phase == control::Phase::kBalance;
  const control::BalanceTargets& target = controller_.targets();
  t.com_error = target.p_WCom - state_.p_WCom;
  t.tilt_from_target_deg =
      RadToDeg(state_.q_WB.normalized().angularDistance(target.q_WB.normalized()));
  t.tilt_from_vertical_deg = RadToDeg(math::TiltAngle(state_.q_WB));
  t.base_height = d->xpos[3 * robot_.base_body() + 2];
  for (size_t i = 0; i < state_.contacts.size(); ++i) {
    contact_positions_[i] = state_.contacts[i].p_WC;
  }
  t.contact_positions = &contact_positions_;
  t.solver_failed = command_.status == control::ControlStatus::kSolverFailed;
  t.invalid_state = command_.status == control::ControlStatus::kInvalidState;
  t.saturated = command_.saturated;
  t.force_residual = command_.distribution.force_residual;
  t.compute_us = command_.compute_us;
  metrics_.Add(t);
}

bool Runner::Finished() const {
  if (options_.stop_on_fall && metrics_.fell()) return true;
  return data_->time >= options_.duration - 0.5 * robot_.model()->opt.timestep;
}

RunSummary Runner::Summary() const {
  MetricsTracker copy = metrics_;
  int warnings = 0;
  for (int i = 0; i < mjNWARNING; ++i) warnings += data_->warning[i].number;
  copy.SetMujocoWarnings(warnings);
  RunSummary s = copy.Summary();
  s.sim_time = data_->time;  // the tracker saw the start of the last tick
  return s;
}

}  // namespace poise::sim
