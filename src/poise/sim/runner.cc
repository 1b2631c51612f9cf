#include "poise/sim/runner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "poise/math/rotation.h"
#include "poise/math/support_polygon.h"
#include "poise/sim/balance_picture.h"

namespace poise::sim {

namespace {

double RadToDeg(double r) { return r * 180.0 / M_PI; }

// MuJoCo's count of the warnings it resets the data for: a position, velocity or
// acceleration that is not finite or too large.
int BadStateWarnings(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQACC].number;
}

}  // namespace

RunOptions Runner::Validated(RunOptions options) {
  if (!std::isfinite(options.duration) || options.duration <= 0 ||
      options.duration > kMaxRunDuration) {
    throw std::invalid_argument(fmt::format("run duration {:g} s: must be > 0 and at most {:g} s",
                                            options.duration, kMaxRunDuration));
  }
  for (size_t k = 0; k < options.pushes.size(); ++k) {
    const Push& p = options.pushes[k];
    if (p.start >= options.duration) {
      throw std::invalid_argument(fmt::format(
          "push {} starts at {:g} s, at or after the end of the {:g} s run", k + 1, p.start,
          options.duration));
    }
    // a push still on at the end leaves no recovery to measure (a sustained push-limit
    // trial ends exactly with its push)
    if (p.end() > options.duration * (1 + 1e-12)) {
      throw std::invalid_argument(fmt::format(
          "push {} ends at {:g} s, after the end of the {:g} s run: shorten its dur= or run "
          "longer (-t)",
          k + 1, p.end(), options.duration));
    }
  }
  ValidateFaults(options.faults);
  return options;
}

// the parts are built in their declaration order: the controller (its preset checked),
// the options, the simulated model and data, then the sensors, the pushes (their bodies
// resolved) and the contact schedule (its foot found)
Runner::Runner(const mujoco::Robot& robot, const control::Preset& preset, RunOptions options)
    : robot_(robot),
      controller_(robot.info(), preset, robot.config().settle),
      options_(Validated(std::move(options))),
      sim_model_(options_.faults.ChangesModel() ? MakeFaultyModel(robot_, options_.faults)
                                                : nullptr),
      data_(mujoco::MakeData(model())),
      sensors_(robot_, options_.faults),
      disturbances_(robot_.model(), robot_.base_body(), options_.pushes),
      scheduler_(robot_.info(), robot_.config().settle.duration, options_.one_foot) {
  if (options_.duration < robot_.info().timestep) {
    throw std::invalid_argument(fmt::format(
        "run duration {:g} s is shorter than one physics step ({:g} s): nothing would run",
        options_.duration, robot_.info().timestep));
  }
  const double dt = robot_.info().timestep;
  for (size_t k = 0; k < options_.pushes.size(); ++k) {
    RequireWholeSteps(options_.pushes[k].duration, dt, fmt::format("push {}", k + 1));
  }
  RequireStepLongPhases(options_.one_foot, dt);
  options_.one_foot = scheduler_.schedule();  // its start resolved
  if (!options_.one_foot.foot.empty() && options_.one_foot.start >= options_.duration) {
    throw std::invalid_argument(fmt::format(
        "the one-foot stance starts at {:g} s, at or after the end of the {:g} s run",
        options_.one_foot.start, options_.duration));
  }
  EnablePresetStepping(controller_.preset(), robot_, !options_.one_foot.foot.empty(), &scheduler_);
  state_.Resize(robot_.info());
  command_ = controller_.MakeCommand();
  const Eigen::Index m6 = 6 * static_cast<Eigen::Index>(robot_.info().contacts.size());
  measured_.setZero(m6);
  contact_points_.setZero(m6 / 6);
  contact_positions_.resize(robot_.info().contacts.size());
  touching_.assign(robot_.info().contacts.size(), true);
  Reset();
}

void Runner::AddPush(const Push& push) {
  disturbances_.Add(push);
  options_.pushes.push_back(push);
}

void Runner::SetPerturbation(int body, const Eigen::Vector3d& force_W,
                             const Eigen::Vector3d& torque_W) {
  disturbances_.SetPerturbation(body, force_W, torque_W);
}

void Runner::Reset() {
  reset_time_ = -1;
  leg_contact_ticks_ = 0;
  swing_scuff_ticks_ = 0;
  // the scenario's pushes only, no perturbation
  disturbances_.Reset();
  options_.pushes.resize(disturbances_.pushes().size());
  // the keyframe, on the (possibly tilted) floor
  robot_.ResetToKeyframe(data_.get(), model());
  {
    const double* xq = data_->xquat + 4 * robot_.base_body();
    keyframe_base_ = Eigen::Quaterniond(xq[0], xq[1], xq[2], xq[3]).normalized();
  }
  PlaceOnFloor(robot_, options_.faults, model(), data_.get());
  sensors_.Reset();
  targets_captured_ = false;
  // the controller settles again, in double support
  controller_.Reset();
  scheduler_.Reset(&controller_);
  command_ = controller_.MakeCommand();
  measured_.setZero();
  const double base_height = data_->xpos[3 * robot_.base_body() + 2];
  metrics_.Reset(robot_.config().name, controller_.preset().name, options_.fall,
                 options_.recovery, options_.pushes, base_height);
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
  // the tilt of the base's keyframe up axis, not of its own z axis: a model's base frame
  // need not be z-up (the product is exact for an identity keyframe orientation)
  t.tilt_from_vertical_deg = RadToDeg(math::TiltAngle(q * keyframe_base_.conjugate()));
  t.base_height = d->xpos[3 * base + 2];
  for (size_t i = 0; i < robot_.contact_sites().size(); ++i) {
    contact_positions_[i] = robot_.ContactPosition(d, static_cast<int>(i));
  }
  t.contact_positions = &contact_positions_;
  t.planted = &scheduler_.planted();
  // (the contact forces of the last step: MeasureContactWrenches after it)
  const double touch = kTouchShare * robot_.info().mass * robot_.info().gravity;
  for (size_t i = 0; i < touching_.size(); ++i) {
    touching_[i] = measured_.segment<3>(6 * static_cast<Eigen::Index>(i)).norm() > touch;
  }
  t.touching = &touching_;
  return t;
}

void Runner::Step() {
  const mjModel* m = model();
  mjData* d = data_.get();
  // MuJoCo's checks reset the data in mj_step1 (a bad position or velocity) or mj_step2 (a
  // bad acceleration): either way the time at the end is not after this one
  const double before = d->time;
  const int bad_before = BadStateWarnings(d);
  // positions and velocities of this tick
  mj_step1(m, d);
  // what the controller senses, which feet carry load, its command, the control applied
  robot_.ExtractState(sensors_.Sense(d), &state_);
  // the feet's ground forces of the last step (the simulator's force sensors), for the
  // push observer
  state_.has_measured_ground_force = true;
  state_.measured_ground_force = mujoco::Robot::TotalForce(measured_);
  scheduler_.Apply(&state_, &controller_, command_.push_estimate);
  controller_.Compute(state_, &command_);
  robot_.ApplyControls(sensors_.Actuate(command_.ctrl), d);
  // metrics of this tick's state (before integration), then the push and the step
  MetricsTracker::Tick t = TrueTick();
  disturbances_.Apply(d);
  // accelerations, contact forces, integration
  mj_step2(m, d);
  // MuJoCo resets its data after an instability (time back to 0): the run cannot go on
  // (a reset at the first step keeps the time at 0 < dt: MuJoCo's warnings tell it too)
  bool finite = d->time > before && BadStateWarnings(d) == bad_before;
  for (int i = 0; i < m->nq && finite; ++i) finite = std::isfinite(d->qpos[i]);
  for (int i = 0; i < m->nv && finite; ++i) finite = std::isfinite(d->qvel[i]);
  if (!finite && reset_time_ < 0) reset_time_ = before;
  if (robot_.LegContacts(d) > 0) ++leg_contact_ticks_;
  robot_.MeasureContactWrenches(d, &measured_, &contact_points_);
  if (scheduler_.swinging()) {
    // the swinging foot on the ground while its reference rises more than kScuffRiseShare of
    // the step height: a scuff
    const SwingPlan& plan = scheduler_.swing();
    const double rise = SwingRiseShare((before - plan.lift_off) / plan.duration);
    const auto c = static_cast<Eigen::Index>(scheduler_.swing_contact());
    const double touch = kTouchShare * robot_.info().mass * robot_.info().gravity;
    if (rise > kScuffRiseShare && measured_.segment<3>(6 * c).norm() > touch) {
      ++swing_scuff_ticks_;
    }
  }

  t.solver_failed = command_.status == control::ControlStatus::kSolverFailed;
  t.invalid_state = command_.status == control::ControlStatus::kInvalidState;
  t.saturated = command_.saturated;
  t.force_residual = command_.distribution.force_residual;
  t.cone_violation = command_.cone_violation;
  t.compute_us = command_.compute_us;
  metrics_.Add(t);
}

bool Runner::Finished() const {
  if (reset_time_ >= 0) return true;
  if (options_.stop_on_fall && metrics_.fell()) return true;
  return data_->time >= options_.duration - 0.5 * model()->opt.timestep;
}

RunSummary Runner::Summary() const {
  MetricsTracker copy = metrics_;
  int warnings = 0;
  for (int i = 0; i < mjNWARNING; ++i) warnings += data_->warning[i].number;
  copy.SetMujocoWarnings(warnings);
  RunSummary s = copy.Summary();
  s.sim_time = reset_time_ >= 0 ? reset_time_ : data_->time;  // the start of the last tick
  s.simulation_reset_time = reset_time_;
  s.leg_contact_ticks = leg_contact_ticks_;
  s.swing_scuff_ticks = swing_scuff_ticks_;
  s.faults = options_.faults.Any() ? ToString(options_.faults) : "";
  s.one_foot = options_.one_foot;
  s.steps = scheduler_.steps();
  // at rest, and where: the COM's speed and the capture point against the soles that touch
  s.final_com_speed = state_.v_WCom.head<2>().norm();
  std::vector<Eigen::Vector2d> corners, hull;
  double ground = 0;
  for (size_t i = 0; i < state_.contacts.size(); ++i) {
    if (contact_points_.size() <= static_cast<Eigen::Index>(i) || contact_points_(i) == 0) continue;
    const control::ContactState& c = state_.contacts[i];
    math::AppendSoleCorners(robot_.info().contacts[i].sole, c.p_WC, c.R_WC, 1.0, &corners);
    ground += c.p_WC.z();
  }
  if (corners.empty()) {
    s.final_capture_margin = -std::numeric_limits<double>::infinity();
  } else {
    ground /= static_cast<double>(corners.size() / 4);
    const Eigen::Vector2d xi = CapturePoint(state_.p_WCom.head<2>(), state_.v_WCom.head<2>(),
                                            state_.p_WCom.z() - ground, robot_.info().gravity);
    math::ConvexHullInto(&corners, &hull);
    s.final_capture_margin = -DistanceOutside(hull, xi);
  }
  return s;
}

}  // namespace poise::sim
