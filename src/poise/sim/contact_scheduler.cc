#include "poise/sim/contact_scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "poise/math/support_polygon.h"

namespace poise::sim {

ContactScheduler::ContactScheduler(const control::RobotInfo& info, double settle_duration,
                                   OneFootStance schedule)
    : schedule_(std::move(schedule)),
      weight_(info.mass * info.gravity),
      planted_(info.contacts.size(), true),
      mass_(info.mass),
      gravity_(info.gravity) {
  for (const control::ContactInfo& c : info.contacts) {
    contact_names_.push_back(c.name);
    soles_.push_back(c.sole);
  }
  corners_.reserve(4 * info.contacts.size());
  hull_.reserve(8 * info.contacts.size());
  if (schedule_.foot.empty()) return;
  ValidateOneFootStance(schedule_);
  // the stance foot, by contact name
  std::string known;
  for (size_t i = 0; i < info.contacts.size(); ++i) {
    if (info.contacts[i].name == schedule_.foot) stance_contact_ = static_cast<int>(i);
    known += (i ? ", " : "") + info.contacts[i].name;
  }
  if (stance_contact_ < 0) {
    throw std::invalid_argument("one-foot stance: no contact named '" + schedule_.foot +
                                "' (known: " + known + ")");
  }
  ResolveStart(settle_duration, &schedule_);
}

void ContactScheduler::Reset(control::BalanceController* controller) {
  controller->SetComOffset(Eigen::Vector3d::Zero());
  for (size_t i = 0; i < planted_.size(); ++i) {
    controller->SetFootReference(static_cast<int>(i), control::FootReference{});
    planted_[i] = true;
  }
  shift_captured_ = false;
  swing_reference_ = control::FootReference{};
  phase_ = StepPhase::kStanding;
  swing_contact_ = -1;
  steps_since_rest_ = 0;
  feet_captured_ = false;
  com_shift_.setZero();
  crouch_ = SmoothFollower{};
  relax_[0] = relax_[1] = SmoothFollower{};
  last_time_ = 0;
  steps_.clear();
}

void ContactScheduler::Apply(control::RobotState* state, control::BalanceController* controller,
                             const Eigen::Vector2d& push_estimate) {
  if (stepping_) {
    ApplyStep(state, controller, push_estimate);
    return;
  }
  if (stance_contact_ < 0) return;
  StanceSetpoint sp = Evaluate(schedule_, state->time);
  if (sp.scheduled && !shift_captured_ && controller->balancing()) {
    // the COM target moves over the stance sole's centre
    stance_shift_ = state->contacts[stance_contact_].p_WC.head<2>() -
                    controller->targets().p_WCom.head<2>();
    shift_captured_ = true;
  }
  if (!shift_captured_) sp = StanceSetpoint{};
  controller->SetComOffset(Eigen::Vector3d(sp.com_share * stance_shift_.x(),
                                           sp.com_share * stance_shift_.y(), 0.0));
  // the other feet: rising by the schedule's height, carrying load_share of the weight
  control::FootReference& foot = swing_reference_;
  foot.swing = sp.scheduled && shift_captured_;
  foot.offset = Eigen::Vector3d(0, 0, sp.height);
  foot.velocity = Eigen::Vector3d(0, 0, sp.height_rate);
  for (size_t i = 0; i < state->contacts.size(); ++i) {
    if (static_cast<int>(i) == stance_contact_) continue;
    control::ContactState& c = state->contacts[i];
    c.active = !sp.lifted;  // the MuJoCo adapter leaves the flag to the schedule
    c.max_normal_force =
        sp.load_share >= 1 ? std::numeric_limits<double>::infinity() : sp.load_share * weight_;
    controller->SetFootReference(static_cast<int>(i), foot);
    planted_[i] = !sp.lifted;
  }
}


void ContactScheduler::EnableStepping(const control::SteppingParams& params,
                                      const control::LegGeometry& leg, double com_height,
                                      double sole_margin) {
  if (contact_names_.size() != 2) {
    throw std::invalid_argument("stepping needs a robot with two feet (contacts); this one has " +
                                std::to_string(contact_names_.size()));
  }
  if (stance_contact_ >= 0) {
    throw std::invalid_argument("stepping and a one-foot stance cannot run together");
  }
  const double drop = params.crouch * com_height;
  const double reach = PlannedStepReach(params, leg, com_height);
  if (!std::isfinite(reach) || !(reach > 0)) {
    throw std::invalid_argument("stepping: the leg's step reach must be finite and > 0");
  }
  stepping_ = true;
  // a step's record on a running controller must not touch the heap
  steps_.reserve(kRecordedStepsReserved);
  step_params_ = params;
  reach_ = reach;
  drop_ = drop;
  hip_height_ = leg.hip_height;
  leg_length_ = PlannedLegLength(leg, reach, drop);
  sole_margin_ = sole_margin;
  relax_speed_ = kComRelaxSpeedShare * std::sqrt(gravity_ * com_height);
  relax_accel_ = kComRelaxAccelShare * gravity_;
}

void ContactScheduler::Land(control::RobotState* state, control::BalanceController* controller,
                            const Eigen::Vector2d& xi) {
  const int c = swing_contact_;
  controller->CaptureFoot(c, *state);
  controller->SetFootReference(c, control::FootReference{});
  StepRecord& r = steps_.back();
  r.touchdown = state->time;
  r.landed = state->contacts[c].p_WC.head<2>();
  // the COM target: where the COM can come to rest, the capture point or the new support
  // polygon's point nearest to it (it then moves on to the feet's midpoint, in ApplyStep)
  HullOfSoles(*state);
  com_shift_ = math::NearestPointInPolygon(hull_, xi) - controller->targets().p_WCom.head<2>();
  phase_ = StepPhase::kLoad;
  phase_start_ = state->time;
}

SoleRect ContactScheduler::SoleOf(const control::RobotState& state, int i) const {
  return SoleRectOf(state.contacts[i], soles_[i], sole_margin_);
}

void ContactScheduler::HullOfSoles(const control::RobotState& state) {
  corners_.clear();
  for (int i = 0; i < 2; ++i) AppendCorners(SoleOf(state, i), &corners_);
  math::ConvexHullInto(&corners_, &hull_);
}

Eigen::Vector2d ContactScheduler::AimOf(const control::RobotState& state, int swing,
                                        const Eigen::Vector2d& xi, double w,
                                        const Eigen::Vector2d& push_offset, double dt,
                                        bool closing, Eigen::Vector2d* predicted) const {
  const int st = 1 - swing;
  const SoleRect stance = SoleOf(state, st);
  const Eigen::Vector2d cop = NearestPointOnSole(stance, xi);
  *predicted = PredictCapturePoint(xi, cop, push_offset, w, dt);
  Eigen::Vector2d outward = state.contacts[swing].p_WC.head<2>() - stance.centre;
  const Eigen::Vector2d across(-stance.axis.y(), stance.axis.x());
  outward = outward.dot(across) >= 0 ? across : Eigen::Vector2d(-across);
  // the last step allowed: the capture point at least kAimMarginShare of a sole's half width
  // inside the polygon of the stance and the landed sole, aiming farther out along the line
  // from the stance sole through it, as far as needed (bisection) and the reach allows
  SoleRect landed = SoleOf(state, swing);
  const double margin = kAimMarginShare * std::min(landed.half_width, stance.half_width);
  auto outside = [&](const Eigen::Vector2d& aim) {
    landed.centre = StepTarget(aim, stance.centre, outward, min_separation_, reach_);
    corners_.clear();
    AppendCorners(stance, &corners_);
    AppendCorners(landed, &corners_);
    math::ConvexHullInto(&corners_, &hull_);
    return DistanceOutside(hull_, *predicted) + margin;
  };
  // (not beyond the reach: a step that cannot get there keeps its direction, the one that
  // gains most)
  const Eigen::Vector2d away = *predicted - stance.centre;
  const double room = reach_ - away.norm();
  if (!closing || room <= 0 || outside(*predicted) <= 0) {
    return StepTarget(*predicted, stance.centre, outward, min_separation_, reach_);
  }
  const Eigen::Vector2d u = away.normalized();
  const double along =
      AimDistance([&](double d) { return outside(*predicted + d * u); }, room);
  return StepTarget(*predicted + along * u, stance.centre, outward, min_separation_, reach_);
}

double ContactScheduler::PlanSwingTime(const control::RobotState& state, int swing,
                                       const Eigen::Vector2d& xi, double w,
                                       const Eigen::Vector2d& push_offset, double to_lift_off,
                                       bool closing, Eigen::Vector2d* target,
                                       Eigen::Vector2d* predicted) const {
  const Eigen::Vector2d start = state.contacts[swing].p_WC.head<2>();
  double duration = step_params_.swing_time;
  for (int k = 0; k < kSwingTimePasses; ++k) {
    *target = AimOf(state, swing, xi, w, push_offset,
                    to_lift_off + duration + 0.5 * step_params_.load_time, closing, predicted);
    duration = SwingTime((*target - start).norm(), reach_, step_params_.swing_time);
  }
  return duration;
}

bool ContactScheduler::StepCanCatch(const control::RobotState& state, int swing,
                                    const Eigen::Vector2d& xi, double w,
                                    const Eigen::Vector2d& push_offset) const {
  Eigen::Vector2d predicted;
  SoleRect landed = SoleOf(state, swing);
  PlanSwingTime(state, swing, xi, w, push_offset, step_params_.unload_time,
                steps_since_rest_ + 1 >= step_params_.max_steps, &landed.centre, &predicted);
  // the capture point on the landed sole, or between it and the stance sole
  corners_.clear();
  for (int i = 0; i < 2; ++i) AppendCorners(i == swing ? landed : SoleOf(state, i), &corners_);
  math::ConvexHullInto(&corners_, &hull_);
  return DistanceOutside(hull_, predicted) <= 0;
}

int ContactScheduler::FootToStep(const control::RobotState& state, const Eigen::Vector2d& xi,
                                 double w, const Eigen::Vector2d& push_offset) {
  HullOfSoles(state);
  // while the robot recovers (a step taken, the COM not yet at rest), a foot the COM would
  // come to rest out of one leg's reach of must step too, or its leg ends overstretched:
  // reach / 2 (one leg's share of the planned reach) beyond where the COM stands over the
  // feet's midpoint, half their standing separation to the side. Once at rest the stance
  // holds it: a step then would only be another step after the push, and the COM target
  // moves on to the feet's midpoint anyway.
  int overreached = -1;
  double farthest = std::hypot(0.5 * reach_, 0.5 * min_separation_);
  for (int i = 0; i < 2 && steps_since_rest_ > 0; ++i) {
    const double far = (xi - state.contacts[i].p_WC.head<2>()).norm();
    if (far > farthest) {
      farthest = far;
      overreached = i;
    }
  }
  if (overreached >= 0) return overreached;
  // the capture point close to the edge: the ankle strategy would bring it back too slowly
  // (its centre of pressure at the edge, xi returns at w times its distance inside)
  const double half_width = sole_margin_ * std::max(soles_[0].half_width, soles_[1].half_width);
  const double inside = kStepTriggerShare * sole_margin_ * std::min(soles_[0].half_width, soles_[1].half_width);
  const double outside = DistanceOutside(hull_, xi);
  if (outside <= -inside) return -1;
  // the robot's sideways axis: the soles' mean y axis
  const Eigen::Vector3d y = state.contacts[0].R_WC.col(1) + state.contacts[1].R_WC.col(1);
  Eigen::Vector2d lateral(y.x(), y.y());
  lateral = lateral.norm() > 1e-9 ? Eigen::Vector2d(lateral.normalized()) : Eigen::Vector2d::UnitY();
  int foot = ChooseSwingFoot(state.contacts[0].p_WC.head<2>(),
                             state.contacts[1].p_WC.head<2>(), lateral, half_width, xi);
  // a diagonal push: the foot whose step moves the polygon's edge much farther towards xi
  const Eigen::Vector2d ahead =
      xi - 0.5 * (state.contacts[0].p_WC.head<2>() + state.contacts[1].p_WC.head<2>());
  if (ahead.norm() > 1e-9) {
    const Eigen::Vector2d u = ahead.normalized();
    const SoleRect sole[2] = {SoleOf(state, 0), SoleOf(state, 1)};
    const double chosen = SwingEdgeGain(sole[1 - foot], sole[foot], reach_, u);
    const double other = SwingEdgeGain(sole[foot], sole[1 - foot], reach_, u);
    if (other > kSwingFootGainRatio * chosen) foot = 1 - foot;
  }
  if (outside > kStepTriggerMargin) return foot;
  // still inside: only a step that can catch the capture point (the ankle strategy may still)
  return StepCanCatch(state, foot, xi, w, push_offset) ? foot : -1;
}

void ContactScheduler::ApplyStep(control::RobotState* state, control::BalanceController* controller,
                                 const Eigen::Vector2d& push_estimate) {
  if (!controller->balancing()) return;
  const double t = state->time;
  auto& contacts = state->contacts;
  if (!feet_captured_) {
    feet_mid0_ = 0.5 * (contacts[0].p_WC.head<2>() + contacts[1].p_WC.head<2>());
    min_separation_ = (contacts[0].p_WC.head<2>() - contacts[1].p_WC.head<2>()).norm();
    for (int i = 0; i < 2; ++i) hip_offset_[i] = contacts[i].p_WC.head<2>() - state->p_WCom.head<2>();
    feet_captured_ = true;
  }
  // the pendulum over the loaded feet
  double ground_z = 0;
  int loaded = 0;
  for (const control::ContactState& c : contacts) {
    if (!c.active) continue;
    ground_z += c.p_WC.z();
    ++loaded;
  }
  if (loaded == 0) return;
  ground_z /= loaded;
  const double z = std::max(state->p_WCom.z() - ground_z, 0.05);
  const double w = std::sqrt(gravity_ / z);
  const Eigen::Vector2d xi = state->p_WCom.head<2>() + state->v_WCom.head<2>() / w;
  const Eigen::Vector2d push_offset = push_estimate / (mass_ * w * w);

  // a step may follow a landing at once (the other foot, while the landed one loads)
  if (phase_ == StepPhase::kStanding || phase_ == StepPhase::kLoad) {
    const int landed = phase_ == StepPhase::kLoad ? swing_contact_ : -1;
    if (steps_since_rest_ > 0 && state->v_WCom.head<2>().norm() < kRestSpeed) steps_since_rest_ = 0;
    if (steps_since_rest_ < step_params_.max_steps) {
      const int chosen = FootToStep(*state, xi, w, push_offset);
      if (chosen >= 0 && chosen != landed) {
        swing_contact_ = chosen;
        StepRecord r;
        r.foot = contact_names_[swing_contact_];
        r.trigger = t;
        r.start = contacts[swing_contact_].p_WC.head<2>();
        steps_.push_back(r);
        ++steps_since_rest_;
        phase_ = StepPhase::kUnload;
        phase_start_ = t;
      }
    }
  }
  if (phase_ == StepPhase::kUnload && t - phase_start_ >= step_params_.unload_time) {
    swing_plan_.start = contacts[swing_contact_].p_WC;
    swing_plan_.target = swing_plan_.start;
    swing_plan_.lift_off = t;
    Eigen::Vector2d target, predicted;
    swing_plan_.duration =
        PlanSwingTime(*state, swing_contact_, xi, w, push_offset, 0.0,
                      steps_since_rest_ >= step_params_.max_steps, &target, &predicted);
    if (steps_since_rest_ >= 2) {
      // a later step whose capture point the stance sole holds need not race it
      corners_.clear();
      AppendCorners(SoleOf(*state, 1 - swing_contact_), &corners_);
      math::ConvexHullInto(&corners_, &hull_);
      if (DistanceOutside(hull_, xi) <= 0) swing_plan_.duration *= kHeldSwingSlowdown;
    }
    swing_plan_.height = step_params_.step_height;
    steps_.back().lift_off = t;
    phase_ = StepPhase::kSwing;
  }
  const int sw = swing_contact_, st = 1 - swing_contact_;
  if (phase_ == StepPhase::kSwing) {
    const double s = (t - swing_plan_.lift_off) / swing_plan_.duration;
    if (s < kReplanShare) {
      // aim at the capture point predicted halfway through the landed foot's load ramp
      // (until then the centre of pressure stays on the stance sole, and xi runs on)
      Eigen::Vector2d predicted;
      const Eigen::Vector2d target = AimOf(*state, sw, xi, w, push_offset,
                                           swing_plan_.lift_off + swing_plan_.duration - t +
                                               0.5 * step_params_.load_time,
                                           steps_since_rest_ >= step_params_.max_steps, &predicted);
      swing_plan_.target = Eigen::Vector3d(target.x(), target.y(),
                                           contacts[st].p_WC.z() - kLandingDepth);
      steps_.back().target = target;
    }
    const bool down = s >= 1 || (s >= kEarliestTouchdownShare &&
                                 contacts[sw].p_WC.z() - contacts[st].p_WC.z() < 1e-3);
    if (down) Land(state, controller, xi);
  }
  if (phase_ == StepPhase::kLoad && t - phase_start_ >= step_params_.load_time) {
    phase_ = StepPhase::kStanding;
  }

  // the COM target: over the feet's midpoint, lowered while a step is under way
  const double dt = state->time - last_time_;
  last_time_ = state->time;
  const Eigen::Vector2d mid_shift = 0.5 * (contacts[0].p_WC.head<2>() + contacts[1].p_WC.head<2>()) -
                                    feet_mid0_;
  // (each axis a SmoothFollower, its speed and acceleration fed forward; held while a foot
  // steps)
  Eigen::Vector3d v_shift = Eigen::Vector3d::Zero(), a_shift = Eigen::Vector3d::Zero();
  if (steps_.size() > 0 && phase_ == StepPhase::kStanding) {
    for (int k = 0; k < 2; ++k) {
      relax_[k].Step(mid_shift(k), dt, relax_accel_, relax_speed_);
      com_shift_(k) = relax_[k].value;
      v_shift(k) = relax_[k].speed;
      a_shift(k) = relax_[k].acceleration;
    }
  } else {
    for (int k = 0; k < 2; ++k) relax_[k] = SmoothFollower{com_shift_(k), 0, 0};
  }
  // (at rest: only as high as lets both legs reach their feet from where the COM comes to
  // rest, its target, each hip taken where it stood relative to the COM; not from where the
  // COM is: a push the ankles take moves it for a while, and the legs' stretch then would
  // lower the COM while the capture point sits at the polygon's edge)
  double drop = drop_;
  if (steps_since_rest_ == 0) {
    drop = 0;
    const Eigen::Vector2d rest = controller->targets().p_WCom.head<2>() + com_shift_;
    for (int i = 0; i < 2; ++i) {
      const double span = (contacts[i].p_WC.head<2>() - rest - hip_offset_[i]).norm();
      drop = std::max(drop, RestDrop(hip_height_, leg_length_, span, drop_));
    }
  }
  const double want = -drop;
  // down with at most kCrouchAccelShare g, up again slowly (kRiseShare): a quick rise jolts
  // the base, and a tilt it leaves in double support is not corrected
  const double accel = kCrouchAccelShare * gravity_;
  const double speed = want < crouch_.value ? std::numeric_limits<double>::infinity()
                                            : drop_ / (kRiseShare * step_params_.swing_time);
  crouch_.Step(want, dt, accel, speed);
  controller->SetComOffset(Eigen::Vector3d(com_shift_.x(), com_shift_.y(), crouch_.value),
                           Eigen::Vector3d(v_shift.x(), v_shift.y(), crouch_.speed),
                           Eigen::Vector3d(a_shift.x(), a_shift.y(), crouch_.acceleration));

  // the swing foot's part: load limit, contact, reference
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    contacts[i].active = true;
    contacts[i].max_normal_force = inf;
    planted_[i] = true;
  }
  if (phase_ == StepPhase::kStanding) return;
  control::ContactState& c = contacts[sw];
  if (phase_ == StepPhase::kUnload) {
    const double share = 1.0 - std::clamp((t - phase_start_) / step_params_.unload_time, 0.0, 1.0);
    c.max_normal_force = share * weight_;
  } else if (phase_ == StepPhase::kLoad) {
    c.max_normal_force =
        std::clamp((t - phase_start_) / step_params_.load_time, 0.0, 1.0) * weight_;
  } else {
    c.active = false;
    planted_[sw] = false;
    const SwingPoint p = EvaluateSwing(swing_plan_, t);
    swing_reference_.swing = true;
    swing_reference_.offset = p.position - controller->foot_hold_position(sw);
    swing_reference_.velocity = p.velocity;
    swing_reference_.acceleration = p.acceleration;
    controller->SetFootReference(sw, swing_reference_);
  }
}

void EnablePresetStepping(const control::Preset& preset, const mujoco::Robot& robot,
                          bool with_one_foot, ContactScheduler* scheduler) {
  if (!preset.stepping) return;
  if (with_one_foot) {
    throw std::invalid_argument("preset '" + preset.name +
                                "' steps: it cannot stand on one foot (--one-foot)");
  }
  if (!(robot.leg().length > 0)) {
    throw std::invalid_argument("preset '" + preset.name +
                                "' steps, but the robot's legs have no hip pitch joint to step with");
  }
  scheduler->EnableStepping(*preset.stepping, robot.leg(), robot.scale().com_height,
                            preset.distribution.sole_margin);
}

}  // namespace poise::sim
