#include "poise/sim/runner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "poise/math/rotation.h"

namespace poise::sim {

namespace {

double RadToDeg(double r) { return r * 180.0 / M_PI; }

}  // namespace

Runner::Runner(const mujoco::Robot& robot, const control::Preset& preset, RunOptions options)
    : robot_(robot),
      options_(std::move(options)),
      controller_(robot.info(), preset, robot.config().settle) {
  if (!std::isfinite(options_.duration) || options_.duration <= 0) {
    throw std::invalid_argument("run duration must be finite and > 0");
  }
  const Faults& f = options_.faults;
  ValidateFaults(f);
  if (f.ChangesModel()) sim_model_ = MakeFaultyModel(robot_, f);
  data_ = mujoco::MakeData(model());
  if (f.ChangesEstimate()) estimate_ = mujoco::MakeData(robot_.model());
  delay_line_.assign(f.control_delay + 1, Eigen::VectorXd::Zero(robot_.info().nu));
  for (size_t i = 0; i < options_.pushes.size(); ++i) {
    push_bodies_.push_back(PushBody(options_.pushes[i], "push " + std::to_string(i + 1)));
  }
  scenario_pushes_ = options_.pushes.size();
  const std::vector<control::ContactInfo>& contacts = robot_.info().contacts;
  if (!options_.one_foot.foot.empty()) {
    OneFootStance& o = options_.one_foot;
    ValidateOneFootStance(o);
    std::string known;
    for (size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].name == o.foot) stance_contact_ = static_cast<int>(i);
      known += (i ? ", " : "") + contacts[i].name;
    }
    if (stance_contact_ < 0) {
      throw std::invalid_argument("one-foot stance: no contact named '" + o.foot + "' (known: " +
                                  known + ")");
    }
    ResolveStart(robot_.config().settle.duration, &o);
  }
  planted_.assign(contacts.size(), true);
  state_.Resize(robot_.info());
  command_ = controller_.MakeCommand();
  const Eigen::Index m6 = 6 * static_cast<Eigen::Index>(robot_.info().contacts.size());
  measured_.setZero(m6);
  contact_points_.setZero(m6 / 6);
  contact_positions_.resize(robot_.info().contacts.size());
  Reset();
}

int Runner::PushBody(const Push& p, const std::string& what) const {
  ValidatePush(p, what);
  if (p.body.empty()) return -1;
  const int body = mj_name2id(robot_.model(), mjOBJ_BODY, p.body.c_str());
  if (body <= 0) throw std::invalid_argument(what + ": no body named '" + p.body + "'");
  return body;
}

void Runner::AddPush(const Push& push) {
  const int body = PushBody(push, "push " + std::to_string(options_.pushes.size() + 1));
  options_.pushes.push_back(push);
  push_bodies_.push_back(body);
}

void Runner::SetPerturbation(int body, const Eigen::Vector3d& force_W,
                             const Eigen::Vector3d& torque_W) {
  if (body < 0 || body >= model()->nbody) {
    throw std::invalid_argument("perturbation: no body with id " + std::to_string(body));
  }
  perturbation_body_ = body;
  perturbation_ << force_W, torque_W;
}

void Runner::Reset() {
  options_.pushes.resize(scenario_pushes_);
  push_bodies_.resize(scenario_pushes_);
  perturbation_body_ = 0;
  perturbation_.setZero();
  robot_.ResetToKeyframe(data_.get(), model());
  PlaceOnFloor(robot_, options_.faults, model(), data_.get());
  rng_.seed(options_.faults.seed);
  delay_next_ = 0;
  delay_filled_ = 0;
  targets_captured_ = false;
  controller_.Reset();
  controller_.SetComOffset(Eigen::Vector3d::Zero());
  for (size_t i = 0; i < planted_.size(); ++i) {
    controller_.SetFootReference(static_cast<int>(i), control::FootReference{});
    planted_[i] = true;
  }
  stance_captured_ = false;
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
  const mjModel* m = model();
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
  // the viewer's perturbation, on top of the pushes
  if (perturbation_body_ > 0) {
    for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * perturbation_body_ + k] += perturbation_(k);
  }
}

void Runner::Estimate() {
  const mjModel* m = robot_.model();
  const mjData* d = data_.get();
  mjData* e = estimate_.get();
  const Faults& f = options_.faults;
  e->time = d->time;
  mju_copy(e->qpos, d->qpos, m->nq);
  mju_copy(e->qvel, d->qvel, m->nv);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < robot_.info().nu; ++k) {
    const int j = m->actuator_trnid[2 * robot_.actuator_ids()[k]];
    if (f.joint_position_noise > 0) e->qpos[m->jnt_qposadr[j]] += f.joint_position_noise * normal(rng_);
    if (f.joint_velocity_noise > 0) e->qvel[m->jnt_dofadr[j]] += f.joint_velocity_noise * normal(rng_);
  }
  if (f.base_orientation_noise > 0) {
    const int a = m->jnt_qposadr[m->body_jntadr[robot_.base_body()]] + 3;
    Eigen::Vector3d n;
    for (int k = 0; k < 3; ++k) n(k) = f.base_orientation_noise * normal(rng_);
    Eigen::Quaterniond q(e->qpos[a], e->qpos[a + 1], e->qpos[a + 2], e->qpos[a + 3]);
    if (n.norm() > 0) q = Eigen::Quaterniond(Eigen::AngleAxisd(n.norm(), n.normalized())) * q;
    e->qpos[a] = q.w();
    e->qpos[a + 1] = q.x();
    e->qpos[a + 2] = q.y();
    e->qpos[a + 3] = q.z();
  }
  // kinematics and dynamics of the controller's model at the sensed state
  mj_fwdPosition(m, e);
  mj_fwdVelocity(m, e);
}

void Runner::ApplySchedule() {
  if (stance_contact_ < 0) return;
  const OneFootStance& o = options_.one_foot;
  StanceSetpoint sp = Evaluate(o, state_.time);
  if (sp.scheduled && !stance_captured_ && controller_.balancing()) {
    // the COM target moves over the stance sole's centre
    stance_shift_ = state_.contacts[stance_contact_].p_WC.head<2>() -
                    controller_.targets().p_WCom.head<2>();
    stance_captured_ = true;
  }
  if (!stance_captured_) sp = StanceSetpoint{};
  const double weight = robot_.info().mass * robot_.info().gravity;
  controller_.SetComOffset(Eigen::Vector3d(sp.com_share * stance_shift_.x(),
                                           sp.com_share * stance_shift_.y(), 0.0));
  control::FootReference foot;
  foot.swing = sp.scheduled && stance_captured_;
  foot.offset = Eigen::Vector3d(0, 0, sp.height);
  foot.velocity = Eigen::Vector3d(0, 0, sp.height_rate);
  for (size_t i = 0; i < state_.contacts.size(); ++i) {
    if (static_cast<int>(i) == stance_contact_) continue;
    control::ContactState& c = state_.contacts[i];
    c.active = !sp.lifted;  // the MuJoCo adapter leaves the flag to the schedule
    c.max_normal_force =
        sp.load_share >= 1 ? std::numeric_limits<double>::infinity() : sp.load_share * weight;
    controller_.SetFootReference(static_cast<int>(i), foot);
    planted_[i] = !sp.lifted;
  }
}

const Eigen::VectorXd& Runner::DelayedControl() {
  const int n = static_cast<int>(delay_line_.size());
  delay_line_[delay_next_] = command_.ctrl;
  const int newest = delay_next_;
  delay_next_ = (delay_next_ + 1) % n;
  delay_filled_ = std::min(delay_filled_ + 1, n);
  // the oldest command held: control_delay ticks old once the line is full
  return delay_line_[(newest - (delay_filled_ - 1) + n) % n];
}

MetricsTracker::Tick Runner::TrueTick() {
  // the metrics see the simulation, not the controller's (possibly faulty) estimate
  const mjData* d = data_.get();
  const int base = robot_.base_body();
  const Eigen::Vector3d com(d->subtree_com + 3 * base);
  const Eigen::Quaterniond q(d->xquat[4 * base], d->xquat[4 * base + 1], d->xquat[4 * base + 2],
                             d->xquat[4 * base + 3]);
  const bool balancing = command_.phase == control::Phase::kBalance;
  if (balancing && !targets_captured_) {
    true_com_target_ = com;
    true_base_target_ = q;
    targets_captured_ = true;
  }
  MetricsTracker::Tick t;
  t.time = d->time;
  t.balancing = balancing;
  // the schedule's COM offset moves the true target as it moves the controller's
  t.com_error = targets_captured_
                    ? Eigen::Vector3d(true_com_target_ + controller_.com_offset() - com)
                    : Eigen::Vector3d::Zero();
  t.tilt_from_target_deg =
      targets_captured_ ? RadToDeg(q.normalized().angularDistance(true_base_target_.normalized())) : 0.0;
  t.tilt_from_vertical_deg = RadToDeg(math::TiltAngle(q));
  t.base_height = d->xpos[3 * base + 2];
  for (size_t i = 0; i < robot_.contact_sites().size(); ++i) {
    contact_positions_[i] = robot_.ContactPosition(d, static_cast<int>(i));
  }
  t.contact_positions = &contact_positions_;
  t.planted = &planted_;
  return t;
}

void Runner::Step() {
  const mjModel* m = model();
  mjData* d = data_.get();
  // positions and velocities of this tick
  mj_step1(m, d);
  if (estimate_) {
    Estimate();
    robot_.ExtractState(estimate_.get(), &state_);
  } else {
    robot_.ExtractState(d, &state_);
  }
  ApplySchedule();
  controller_.Compute(state_, &command_);
  if (options_.faults.control_delay > 0) {
    robot_.ApplyControls(DelayedControl(), d);
  } else {
    robot_.ApplyControls(command_, d);
  }
  // metrics of this tick's state (before integration), then the push and the step
  MetricsTracker::Tick t = TrueTick();
  ApplyPushes();
  // accelerations, contact forces, integration
  mj_step2(m, d);
  robot_.MeasureContactWrenches(d, &measured_, &contact_points_);

  t.solver_failed = command_.status == control::ControlStatus::kSolverFailed;
  t.invalid_state = command_.status == control::ControlStatus::kInvalidState;
  t.saturated = command_.saturated;
  t.force_residual = command_.distribution.force_residual;
  t.cone_violation = command_.cone_violation;
  t.compute_us = command_.compute_us;
  metrics_.Add(t);
}

bool Runner::Finished() const {
  if (options_.stop_on_fall && metrics_.fell()) return true;
  return data_->time >= options_.duration - 0.5 * model()->opt.timestep;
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
