#include "poise/sim/metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace poise::sim {

void MetricsTracker::Reset(const std::string& robot, const std::string& preset,
                           const FallCriteria& fall, const RecoveryCriteria& recovery,
                           const std::vector<Push>& pushes, double standing_base_height) {
  summary_ = RunSummary{};
  summary_.robot = robot;
  summary_.preset = preset;
  summary_.pushes = pushes;
  summary_.fall_criteria = fall;
  summary_.recovery_criteria = recovery;
  standing_height_ = standing_base_height;
  last_push_end_ = 0;
  for (const Push& p : pushes) last_push_end_ = std::max(last_push_end_, p.end());
  last_unrecovered_time_ = -1;
  started_ = false;
  contact_start_.clear();
  compute_sum_ = 0;
  balance_ticks_ = 0;
}

void MetricsTracker::Add(const Tick& t) {
  RunSummary& s = summary_;
  ++s.ticks;
  s.sim_time = t.time;
  // fall: base too low or tilted too far, at any time
  if (!s.fell && (t.base_height < s.fall_criteria.height_ratio * standing_height_ ||
                  t.tilt_from_vertical_deg > s.fall_criteria.max_tilt_deg)) {
    s.fell = true;
    s.fall_time = t.time;
  }
  s.invalid_states += t.invalid_state ? 1 : 0;
  if (!t.balancing) return;

  if (!started_) {
    contact_start_ = *t.contact_positions;
    was_planted_.assign(contact_start_.size(), true);
    awaiting_touch_.assign(contact_start_.size(), false);
    started_ = true;
  }
  const double err = t.com_error.norm();
  s.max_com_error = std::max(s.max_com_error, err);
  s.final_com_error = err;
  s.max_tilt_deg = std::max(s.max_tilt_deg, t.tilt_from_target_deg);
  for (size_t i = 0; i < contact_start_.size(); ++i) {
    const bool planted = !t.planted || (*t.planted)[i];
    if (planted && !was_planted_[i]) awaiting_touch_[i] = true;
    if (planted && awaiting_touch_[i]) {
      // planted again (a step, or a lowered foot): its slip counts from where it touched down
      contact_start_[i] = (*t.contact_positions)[i];
      awaiting_touch_[i] = t.touching && !(*t.touching)[i];
    }
    was_planted_[i] = planted;
    const Eigen::Vector3d d = (*t.contact_positions)[i] - contact_start_[i];
    if (!planted) {
      s.max_lifted_rise = std::max(s.max_lifted_rise, d.z());
      continue;
    }
    s.max_foot_slip = std::max(s.max_foot_slip, d.head<2>().norm());
    s.max_foot_lift = std::max(s.max_foot_lift, d.z());
  }
  s.solver_failures += t.solver_failed ? 1 : 0;
  s.saturated_ticks += t.saturated > 0 ? 1 : 0;
  s.max_force_residual = std::max(s.max_force_residual, t.force_residual);
  s.max_cone_violation = std::max(s.max_cone_violation, t.cone_violation);
  compute_sum_ += t.compute_us;
  ++balance_ticks_;
  s.max_compute_us = std::max(s.max_compute_us, t.compute_us);
  // recovery: every tick from some time after the last push must be within bounds
  if (t.time >= last_push_end_) {
    const bool ok = err <= s.recovery_criteria.com_error &&
                    t.tilt_from_target_deg <= s.recovery_criteria.tilt_deg;
    if (!ok) last_unrecovered_time_ = t.time;
  } else {
    last_unrecovered_time_ = t.time;
  }
}

RunSummary MetricsTracker::Summary() const {
  RunSummary s = summary_;
  // mean over the ticks that computed a balance command
  s.mean_compute_us = balance_ticks_ > 0 ? compute_sum_ / balance_ticks_ : 0;
  const bool past_pushes = s.sim_time >= last_push_end_;
  const bool ok_at_end = started_ && last_unrecovered_time_ < s.sim_time;
  s.recovered = !s.fell && past_pushes && ok_at_end;
  if (s.recovered) {
    s.recovery_time = std::max(0.0, last_unrecovered_time_ - last_push_end_);
  }
  return s;
}

namespace {

nlohmann::ordered_json PushJson(const Push& p) {
  return {{"kind", ToString(p.kind)},
          {"direction", {p.direction.x(), p.direction.y(), p.direction.z()}},
          {"magnitude", p.magnitude},
          {"start", p.start},
          {"duration", p.duration},
          {"body", p.body.empty() ? "(whole-body COM)" : p.body}};
}

}  // namespace

std::string ToJson(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["robot"] = s.robot;
  j["preset"] = s.preset;
  j["sim_time_s"] = s.sim_time;
  j["ticks"] = s.ticks;
  j["fell"] = s.fell;
  j["fall_time_s"] = s.fell ? nlohmann::json(s.fall_time) : nlohmann::json(nullptr);
  j["recovered"] = s.recovered;
  j["recovery_time_s"] =
      s.recovered ? nlohmann::json(s.recovery_time) : nlohmann::json(nullptr);
  j["max_com_error_m"] = s.max_com_error;
  j["final_com_error_m"] = s.final_com_error;
  j["final_com_speed_mps"] = s.final_com_speed;
  j["final_capture_margin_m"] = std::isfinite(s.final_capture_margin)
                                    ? nlohmann::json(s.final_capture_margin)
                                    : nlohmann::json(nullptr);
  j["max_tilt_deg"] = s.max_tilt_deg;
  j["max_foot_slip_m"] = s.max_foot_slip;
  j["max_foot_lift_m"] = s.max_foot_lift;
  j["max_lifted_foot_rise_m"] = s.max_lifted_rise;
  j["solver_failures"] = s.solver_failures;
  j["invalid_states"] = s.invalid_states;
  j["saturated_ticks"] = s.saturated_ticks;
  j["max_force_residual_N"] = s.max_force_residual;
  j["max_cone_violation"] = s.max_cone_violation;
  j["mean_control_us"] = s.mean_compute_us;
  j["max_control_us"] = s.max_compute_us;
  j["mujoco_warnings"] = s.mujoco_warnings;
  j["leg_contact_ticks"] = s.leg_contact_ticks;
  j["swing_scuff_ticks"] = s.swing_scuff_ticks;
  j["simulation_reset_s"] = s.simulation_reset_time >= 0 ? nlohmann::json(s.simulation_reset_time)
                                                         : nlohmann::json(nullptr);
  j["pushes"] = nlohmann::ordered_json::array();
  for (const Push& p : s.pushes) j["pushes"].push_back(PushJson(p));
  // what else made the scenario: a faulted or one-foot run's summary says so
  j["faults"] = s.faults.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(s.faults);
  if (s.one_foot.foot.empty()) {
    j["one_foot"] = nullptr;
  } else {
    const OneFootStance& f = s.one_foot;
    j["one_foot"] = {{"foot", f.foot},          {"start_s", f.start},     {"shift_s", f.shift},
                     {"ramp_s", f.ramp},        {"lift_m", f.lift},       {"lift_time_s", f.lift_time},
                     {"hold_s", f.hold},        {"return", f.return_to_double}};
  }
  j["steps"] = nlohmann::ordered_json::array();
  for (const StepRecord& r : s.steps) {
    j["steps"].push_back({{"foot", r.foot},
                          {"trigger_s", r.trigger},
                          {"lift_off_s", r.lift_off},
                          {"touchdown_s", r.touchdown >= 0 ? nlohmann::ordered_json(r.touchdown)
                                                           : nlohmann::ordered_json(nullptr)},
                          {"start_m", {r.start.x(), r.start.y()}},
                          {"landed_m", {r.landed.x(), r.landed.y()}},
                          {"length_m", r.touchdown >= 0 ? (r.landed - r.start).norm() : 0.0}});
  }
  j["criteria"] = {
      {"fall", {{"base_height_ratio", s.fall_criteria.height_ratio},
                {"max_tilt_deg", s.fall_criteria.max_tilt_deg}}},
      {"recovery", {{"com_error_m", s.recovery_criteria.com_error},
                    {"tilt_deg", s.recovery_criteria.tilt_deg}}}};
  // a name that is not UTF-8 (a model's body) is written with U+FFFD, not thrown at
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string ToText(const RunSummary& s) {
  std::string out = fmt::format("robot {}  preset {}  simulated {:.3f} s ({} ticks)\n", s.robot,
                                s.preset, s.sim_time, s.ticks);
  for (const Push& p : s.pushes) {
    out += fmt::format("push: {} {:.1f} {} along ({:.2f}, {:.2f}, {:.2f}) at {:.3f} s for {:.3f} s\n",
                       ToString(p.kind), p.magnitude, p.kind == PushKind::kForce ? "N" : "N m",
                       p.direction.x(), p.direction.y(), p.direction.z(), p.start, p.duration);
  }
  if (s.simulation_reset_time >= 0) {
    out += fmt::format(
        "result: SIMULATION UNSTABLE at {:.3f} s (MuJoCo reset its data or the state stopped "
        "being finite); the run stopped there\n",
        s.simulation_reset_time);
  } else if (s.fell) {
    out += fmt::format("result: FELL at {:.3f} s\n", s.fall_time);
  } else if (s.recovered && s.pushes.empty()) {
    out += "result: stood\n";
  } else if (s.recovered) {
    out += fmt::format("result: stood; recovered {:.3f} s after the last push\n", s.recovery_time);
  } else {
    out += "result: stood, but not back within the recovery bounds by the end\n";
  }
  out += fmt::format(
      "COM error: max {:.1f} mm, final {:.1f} mm; base rotation from its target max {:.2f} deg; foot slip max {:.1f} mm, "
      "lift max {:.1f} mm\n",
      1e3 * s.max_com_error, 1e3 * s.final_com_error, s.max_tilt_deg, 1e3 * s.max_foot_slip,
      1e3 * s.max_foot_lift);
  if (s.max_lifted_rise > 0 && s.steps.empty()) {
    out += fmt::format("one foot: the lifted foot rose {:.1f} mm\n", 1e3 * s.max_lifted_rise);
  }
  for (const StepRecord& r : s.steps) {
    if (r.touchdown >= 0) {
      out += fmt::format(
          "step: {} foot, capture point out at {:.3f} s, lift-off {:.3f} s, touchdown {:.3f} s, "
          "{:.3f} m from ({:.3f}, {:.3f}) to ({:.3f}, {:.3f})\n",
          r.foot, r.trigger, r.lift_off, r.touchdown, (r.landed - r.start).norm(), r.start.x(),
          r.start.y(), r.landed.x(), r.landed.y());
    } else {
      out += fmt::format("step: {} foot, capture point out at {:.3f} s, still in the air at the end\n",
                         r.foot, r.trigger);
    }
  }
  out += fmt::format(
      "control: {:.1f} us mean, {:.1f} us max per tick; solver failures {}; saturated ticks {}; "
      "largest sole-cone violation of a plan {:.2g}; MuJoCo warnings {}\n",
      s.mean_compute_us, s.max_compute_us, s.solver_failures, s.saturated_ticks,
      s.max_cone_violation, s.mujoco_warnings);
  return out;
}

}  // namespace poise::sim
