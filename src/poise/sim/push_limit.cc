#include "poise/sim/push_limit.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "poise/sim/runner.h"

namespace poise::sim {

double ParseDuration(const std::string& text) {
  if (text == "sustained" || text == "inf") return math::kSustained;
  const std::string what = "duration '" + text + "'";
  const double v = ParseNumber(text, what);
  if (!std::isfinite(v) || v <= 0 || v > kMaxSearchPushDuration) {
    throw std::invalid_argument(fmt::format(
        "duration '{}': expected seconds > 0 and at most {:g} (longer is 'sustained')", text,
        kMaxSearchPushDuration));
  }
  return v;
}

CapacitySearchResult FindCapacity(const std::function<bool(double)>& recovers,
                                  const CapacitySearchOptions& o) {
  if (!(o.step > 0) || !(o.resolution > 0) || o.resolution > o.step || !(o.max_magnitude > 0) ||
      !std::isfinite(o.step + o.resolution + o.max_magnitude)) {
    throw std::invalid_argument("capacity search: need 0 < resolution <= step and max > 0");
  }
  if (o.max_magnitude / o.step > kMaxCapacityScanSteps) {
    throw std::invalid_argument("capacity search: more than " +
                                std::to_string(kMaxCapacityScanSteps) + " scan steps");
  }
  CapacitySearchResult r;
  auto test = [&](double magnitude) {
    const bool ok = recovers(magnitude);
    r.tested.emplace_back(magnitude, ok);
    return ok;
  };
  // scan upward in steps until the first failure
  double lo = 0, hi = -1;
  const int steps = static_cast<int>(std::floor(o.max_magnitude / o.step + 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double magnitude = k * o.step;
    if (test(magnitude)) {
      lo = magnitude;
    } else {
      hi = magnitude;
      break;
    }
  }
  if (hi < 0) {
    r.capacity = lo;
    r.bracketed = false;
    return r;
  }
  // bisect inside the failing step: lo recovered, hi failed
  while (hi - lo > o.resolution) {
    const double mid = 0.5 * (lo + hi);
    if (test(mid)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  r.capacity = lo;
  r.first_failure = hi;
  r.bracketed = true;
  return r;
}

namespace {

void ValidateTrial(const mujoco::Robot& robot, const PushTrial& t) {
  if (!t.direction.allFinite() || std::abs(t.direction.norm() - 1.0) > 1e-9) {
    throw std::invalid_argument("push direction must be a unit vector, got norm " +
                                std::to_string(t.direction.norm()));
  }
  if (!(t.duration > 0)) {
    throw std::invalid_argument("push duration must be > 0 s (or sustained), got " +
                                std::to_string(t.duration));
  }
  RequireWholeSteps(t.duration, robot.info().timestep, "the push");
  if (!t.body.empty()) {
    const int body = mj_name2id(robot.model(), mjOBJ_BODY, t.body.c_str());
    if (body < 0) throw std::invalid_argument("no body named '" + t.body + "' to push");
    if (body == 0) throw std::invalid_argument("cannot push the world body");
  }
}

// Why a stepping run did not recover by the stepping criterion (TrialCriteria), or "".
std::string SteppingFailure(const RunSummary& s, const TrialCriteria& c, double push_start) {
  if (s.leg_contact_ticks > 0) {
    return fmt::format("the legs touched each other ({} ticks)", s.leg_contact_ticks);
  }
  int steps = 0;
  for (const StepRecord& r : s.steps) steps += r.trigger >= push_start ? 1 : 0;
  if (steps > c.max_steps) return fmt::format("took {} steps", steps);
  if (s.final_com_speed >= c.rest_speed || !(s.final_capture_margin >= 0)) {
    return fmt::format(
        "not at rest {:.1f} s after the push (COM at {:.1f} cm/s, the capture point {:.1f} mm "
        "{} the feet's polygon)",
        c.window, 1e2 * s.final_com_speed, 1e3 * std::abs(s.final_capture_margin),
        s.final_capture_margin >= 0 ? "inside" : "outside");
  }
  return "";
}

}  // namespace

TrialOutcome RunPushTrial(const mujoco::Robot& robot, const control::Preset& preset,
                          const PushTrial& trial, double magnitude, const TrialCriteria& c) {
  ValidateTrial(robot, trial);
  const bool sustained = std::isinf(trial.duration);
  Push push;
  push.kind = trial.kind;
  push.direction = trial.direction;
  push.magnitude = magnitude;
  push.start = robot.config().settle.duration + c.quiet;
  push.duration = sustained ? c.sustained_hold : trial.duration;
  push.body = trial.body;

  RunOptions options;
  if (!trial.one_foot.foot.empty()) {
    // on one foot: push `quiet` s into the hold, which lasts to the end of the run
    options.one_foot = EndingInTheHold(trial.one_foot, robot.config().settle.duration);
    push.start = options.one_foot.HoldStart() + c.quiet;
  }
  options.pushes = {push};
  options.duration = push.end() + (sustained ? 0.0 : c.window);
  if (!trial.one_foot.foot.empty()) {
    options.one_foot.hold = options.duration - options.one_foot.HoldStart();
  }
  options.recovery.com_error = c.com_error;
  options.recovery.tilt_deg = c.tilt_deg;
  options.faults = trial.faults;
  Runner runner(robot, preset, options);
  const RunSummary s = runner.Run();

  TrialOutcome out;
  out.fell = s.fell;
  out.max_slip = s.max_foot_slip;
  out.max_lift = s.max_foot_lift;
  out.peak_tilt_deg = s.max_tilt_deg;
  out.max_cone_violation = s.max_cone_violation;
  out.saturated_ticks = s.saturated_ticks;
  const double end_time = s.simulation_reset_time >= 0 ? s.simulation_reset_time : s.fall_time;
  out.before_push = (s.simulation_reset_time >= 0 || s.fell) && end_time < push.start;
  const std::string before =
      out.before_push ? fmt::format(", before the push (at {:.3f} s)", push.start) : "";
  if (s.simulation_reset_time >= 0) {
    out.fell = true;
    out.failure =
        fmt::format("the simulation went unstable at {:.3f} s{}", s.simulation_reset_time, before);
  } else if (s.fell) {
    out.failure = fmt::format("fell at {:.3f} s{}", s.fall_time, before);
  } else if (s.max_foot_slip > c.max_slip) {
    out.failure = fmt::format("a foot slid {:.1f} mm", 1e3 * s.max_foot_slip);
  } else if (s.max_foot_lift > c.max_lift) {
    out.failure = fmt::format("a foot lifted {:.1f} mm", 1e3 * s.max_foot_lift);
  } else if (preset.stepping && !sustained) {
    out.failure = SteppingFailure(s, c, push.start);
  } else if (sustained && s.max_tilt_deg > c.tilt_deg) {
    out.failure = fmt::format("the base turned {:.1f} deg", s.max_tilt_deg);
  } else if (!sustained && !s.recovered) {
    out.failure = fmt::format("not back within {:.0f} mm and {:.0f} deg {:.1f} s after the push",
                              1e3 * c.com_error, c.tilt_deg, c.window);
  }
  out.recovered = out.failure.empty();
  out.push_start = push.start;
  out.steps = s.steps;
  return out;
}

namespace {

// The one-step bound of PushLimitResult, from the settled stance's feet and the outcome of
// the largest push recovered.
void StepBound(const mujoco::Robot& robot, const control::SteppingParams& params,
               const PushTrial& trial, const TrialOutcome& o, PushLimitResult* r) {
  r->stepping = true;
  r->step_reach = PlannedStepReach(params, robot.leg(), robot.scale().com_height);
  const SettledStance& stance = r->stance;
  if (!stance.statics || stance.statics->state.contacts.size() != 2) return;
  SoleRect feet[2];
  for (int i = 0; i < 2; ++i) {
    feet[i] = SoleRectOf(stance.statics->state.contacts[i], stance.statics->info.contacts[i].sole);
  }
  // what a step of either foot gives, the other holding the centre of pressure in the swing
  const Eigen::Vector2d h = trial.direction.head<2>();
  const Eigen::Vector2d u = h.normalized();
  math::OneStep step[2];
  for (int k = 0; k < 2; ++k) {
    step[k].gain = SwingEdgeGain(feet[k], feet[1 - k], r->step_reach, u);
    step[k].stance_loss = StanceEdgeLoss(feet[k], feet[1 - k], u);
  }
  r->step_edge_gain = std::max(step[0].gain, step[1].gain);
  // the first step after the push's onset, and how many followed
  for (const StepRecord& s : o.steps) {
    if (s.trigger < o.push_start) continue;
    if (r->steps++ == 0 && s.touchdown >= 0) {
      r->lift_off = s.lift_off - o.push_start;
      r->touchdown = s.touchdown - o.push_start;
      r->step_length = (s.landed - s.start).norm();
    }
  }
  if (r->touchdown < 0) return;
  // the ankle bound's lever, friction- and actuation-capped as there, grown by the better of
  // the two steps at the controller's own timing; no step at all gives the ankle bound
  const double lever = std::min(stance.EdgeDistance(h), stance.mu * stance.geometry.com_height) *
                       stance.ActuationShare(h);
  double d1[2];
  for (int k = 0; k < 2; ++k) {
    step[k].lift_off = r->lift_off;
    step[k].touchdown = r->touchdown;
    d1[k] = math::StepStrategyLever(stance.geometry, lever, step[k]);
  }
  const int k = d1[1] > d1[0] ? 1 : 0;
  r->step_edge_gain = step[k].gain;
  r->stance_edge_loss = step[k].stance_loss;
  r->bound_swing_foot = stance.statics->info.contacts[1 - k].name;
  const double best = std::max(lever, d1[k]);
  r->step_bound = math::AnkleStrategyForceBound(stance.geometry, best, trial.duration) / h.norm();
  r->step_share = r->step_bound > 0 ? r->capacity / r->step_bound : 0.0;
}

}  // namespace

PushLimitResult MeasurePushLimit(const mujoco::Robot& robot, const control::Preset& preset,
                                 const PushTrial& trial, const PushLimitOptions& options) {
  ValidateTrial(robot, trial);
  return MeasurePushLimit(robot, preset, trial, options,
                          MeasureSettledStance(robot, preset, options.criteria.quiet, trial.one_foot));
}

PushLimitResult MeasurePushLimit(const mujoco::Robot& robot, const control::Preset& preset,
                                 const PushTrial& trial, const PushLimitOptions& options,
                                 const SettledStance& stance) {
  ValidateTrial(robot, trial);
  PushLimitResult r;
  r.robot = robot.config().name;
  r.preset = preset.name;
  r.trial = trial;
  r.options = options;
  r.stance = stance;
  r.bound = trial.kind == PushKind::kForce ? stance.ForceBound(trial.direction, trial.duration)
                                           : stance.TorqueBound(trial.direction);
  if (!(r.bound > 0)) {
    throw std::invalid_argument(
        trial.kind == PushKind::kForce
            ? "no bound for this force direction (it must have a horizontal part)"
            : "no bound for a torque about this axis (it must be horizontal or vertical)");
  }
  CapacitySearchOptions search;
  search.step = options.step_fraction * r.bound;
  search.resolution = options.resolution_fraction * r.bound;
  search.max_magnitude = options.max_factor * r.bound;
  std::map<double, double> peak_tilt;
  std::map<double, std::string> failure;
  std::map<double, TrialOutcome> outcome;  // a stepping preset's, for its touchdown time
  const CapacitySearchResult found = FindCapacity(
      [&](double magnitude) {
        const TrialOutcome o = RunPushTrial(robot, preset, trial, magnitude, options.criteria);
        peak_tilt[magnitude] = o.peak_tilt_deg;
        failure[magnitude] = o.failure;
        if (o.before_push) r.stands = false;
        if (preset.stepping) outcome[magnitude] = o;
        return o.recovered;
      },
      search);
  r.first_failure = found.first_failure;
  if (failure.count(found.first_failure)) r.limited_by = failure[found.first_failure];
  r.capacity = found.capacity;
  r.bracketed = found.bracketed;
  r.simulations = static_cast<int>(found.tested.size());
  r.share = r.capacity / r.bound;
  r.above_bound = r.capacity > r.bound;
  r.impulse = (trial.kind == PushKind::kForce && std::isfinite(trial.duration))
                  ? r.capacity * trial.duration
                  : 0.0;
  if (peak_tilt.count(r.capacity)) r.peak_tilt_deg = peak_tilt[r.capacity];
  if (preset.stepping && trial.kind == PushKind::kForce && std::isfinite(trial.duration) &&
      outcome.count(r.capacity)) {
    StepBound(robot, *preset.stepping, trial, outcome[r.capacity], &r);
  }
  return r;
}

std::string ToJson(const PushLimitResult& r) {
  nlohmann::ordered_json j;
  const bool force = r.trial.kind == PushKind::kForce;
  j["robot"] = r.robot;
  j["preset"] = r.preset;
  j["kind"] = ToString(r.trial.kind);
  j["direction"] = {r.trial.direction.x(), r.trial.direction.y(), r.trial.direction.z()};
  j["duration_s"] = std::isinf(r.trial.duration) ? nlohmann::ordered_json("sustained")
                                                 : nlohmann::ordered_json(r.trial.duration);
  j["applied_at"] = r.trial.body.empty() ? (force ? "whole-body COM" : "base") : r.trial.body;
  j["faults"] = ToString(r.trial.faults);
  j["capacity"] = r.capacity;
  j["unit"] = force ? "N" : "N m";
  j["impulse_Ns"] = r.impulse;
  j["bound"] = r.bound;
  j["bound_kind"] = force ? "ankle strategy (LIP, CoP at the polygon edge), friction-capped"
                          : "static (CoP at the polygon edge)";
  j["capacity_over_bound"] = r.share;
  j["above_bound"] = r.above_bound;
  j["peak_base_rotation_deg"] = r.peak_tilt_deg;
  j["bracketed"] = r.bracketed;
  j["first_failure"] =
      r.first_failure >= 0 ? nlohmann::ordered_json(r.first_failure) : nlohmann::ordered_json();
  j["stands"] = r.stands;
  if (r.stepping) {
    j["stepping"] = {
        {"bound", r.step_bound > 0 ? nlohmann::ordered_json(r.step_bound) : nlohmann::ordered_json()},
        {"bound_kind",
         "one step (N-step capturability, N = 1): ankle lever d + l e^(-w t_td) - "
         "s (e^(-w t_lo) - e^(-w t_td))"},
        {"capacity_over_bound",
         r.step_bound > 0 ? nlohmann::ordered_json(r.step_share) : nlohmann::ordered_json()},
        {"steps", r.steps},
        {"touchdown_after_onset_s",
         r.touchdown >= 0 ? nlohmann::ordered_json(r.touchdown) : nlohmann::ordered_json()},
        {"first_step_length_m", r.step_length},
        {"step_reach_m", r.step_reach},
        {"lift_off_after_onset_s",
         r.touchdown >= 0 ? nlohmann::ordered_json(r.lift_off) : nlohmann::ordered_json()},
        {"bound_swing_foot", r.bound_swing_foot.empty() ? nlohmann::ordered_json()
                                                        : nlohmann::ordered_json(r.bound_swing_foot)},
        {"edge_gain_m", r.step_edge_gain},
        {"stance_edge_loss_m", r.stance_edge_loss}};
  }
  j["limited_by"] = r.limited_by;
  j["simulations"] = r.simulations;
  j["stance"] = {{"mass_kg", r.stance.geometry.mass},
                 {"com_height_m", r.stance.geometry.com_height},
                 {"edge_distance_m", force ? r.stance.EdgeDistance(r.trial.direction.head<2>())
                                           : r.stance.EdgeDistance(r.trial.direction.cross(
                                                 Eigen::Vector3d::UnitZ()).head<2>())},
                 {"mu", r.stance.mu},
                 {"contact_points", r.stance.contact_points}};
  const TrialCriteria& c = r.options.criteria;
  j["criteria"] = {{"fall", "base below 60% of standing height or tilted past 45 deg"},
                   {"max_foot_slip_m", c.max_slip},
                   {"max_foot_lift_m", c.max_lift},
                   {"recovery_window_s", c.window},
                   {"com_error_m", c.com_error},
                   {"base_tilt_deg", c.tilt_deg},
                   {"quiet_before_push_s", c.quiet},
                   {"sustained_hold_s", c.sustained_hold},
                   {"stepping_rest_speed_mps", c.rest_speed},
                   {"stepping_max_steps", c.max_steps},
                   {"scan_step_of_bound", r.options.step_fraction},
                   {"resolution_of_bound", r.options.resolution_fraction}};
  // a name that is not UTF-8 (a model's body) is written with U+FFFD, not thrown at
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string ToText(const PushLimitResult& r) {
  const bool force = r.trial.kind == PushKind::kForce;
  const std::string unit = force ? "N" : "N m";
  const std::string duration =
      std::isinf(r.trial.duration) ? "sustained" : fmt::format("{:g} s", r.trial.duration);
  std::string out = fmt::format(
      "{} {}: {} along ({:.2f}, {:.2f}, {:.2f}), {}: capacity {:.2f} {} = {:.0f}% of the "
      "{} bound {:.2f} {} ({} simulations)",
      r.robot, r.preset, ToString(r.trial.kind), r.trial.direction.x(), r.trial.direction.y(),
      r.trial.direction.z(), duration, r.capacity, unit, 100 * r.share,
      force ? "ankle-strategy" : "static", r.bound, unit, r.simulations);
  if (r.impulse > 0) out += fmt::format(", impulse {:.3f} N s", r.impulse);
  if (r.stepping && r.step_bound > 0) {
    out += fmt::format(
        "; {:.0f}% of the one-step bound {:.2f} {} ({} step{}, the first touching down {:.3f} s "
        "after the onset, {:.3f} m long; a step of the {} foot moves the polygon's edge {:.3f} m",
        100 * r.step_share, r.step_bound, unit, r.steps, r.steps == 1 ? "" : "s", r.touchdown,
        r.step_length, r.bound_swing_foot, r.step_edge_gain);
    if (r.stance_edge_loss >= 5e-4) {
      out += fmt::format(", the stance sole's edge {:.3f} m short of it from the lift-off at {:.3f} s",
                         r.stance_edge_loss, r.lift_off);
    }
    out += ")";
  } else if (r.stepping) {
    out += "; no step in the largest push recovered";
  }
  if (r.trial.faults.Any()) out += "; faults: " + ToString(r.trial.faults);
  if (!r.bracketed) out += "; every tested magnitude recovered (not bracketed)";
  if (r.first_failure >= 0) {
    out += fmt::format("; at {:.2f} {} {}", r.first_failure, unit, r.limited_by);
  }
  if (!r.stands) out += "; DOES NOT STAND: a trial fell before its push, no capacity to measure";
  if (r.stepping && r.step_bound > 0) {
    // above the ankle bound is what a step is for; above the one-step bound is not
    if (r.capacity > r.step_bound) {
      out += fmt::format("; ABOVE the one-step bound, peak base rotation {:.1f} deg", r.peak_tilt_deg);
    }
  } else if (r.above_bound) {
    out += fmt::format("; ABOVE the bound, peak base rotation {:.1f} deg", r.peak_tilt_deg);
  }
  return out + "\n";
}

}  // namespace poise::sim
