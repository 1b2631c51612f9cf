#pragma once
// Push capacity: the largest push a robot recovers from, found by simulation, next to the
// physical bound it could at best reach.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/control/preset.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/faults.h"
#include "poise/sim/push.h"
#include "poise/sim/stance_geometry.h"
#include "poise/sim/stance_schedule.h"
#include "poise/sim/step_planner.h"

namespace poise::sim {

// --- the search, independent of any simulation --------------------------------------

struct CapacitySearchOptions {
  double step = 1.0;        // scan step (> 0), e.g. 5% of the bound
  double resolution = 0.2;  // final bracket width (> 0, <= step), e.g. 1% of the bound
  double max_magnitude = 100.0;  // scan no further than this
};

struct CapacitySearchResult {
  double capacity = 0;      // largest magnitude below which every tested magnitude recovered
  double first_failure = -1;  // smallest magnitude tested that failed, or -1
  bool bracketed = false;   // false if every magnitude up to max_magnitude recovered
  std::vector<std::pair<double, bool>> tested;  // (magnitude, recovered) in test order
};

// Recovery is not monotone in the magnitude (a controller can survive 30 N and fail at
// 20 N), so plain bisection can overstate the capacity. This scans upward in steps, then
// bisects inside the first failing step: every magnitude tested below the reported
// capacity recovered. Throws std::invalid_argument for bad options.
CapacitySearchResult FindCapacity(const std::function<bool(double)>& recovers,
                                  const CapacitySearchOptions& options);
// The most scan steps FindCapacity takes (max_magnitude / step); more is refused.
inline constexpr int kMaxCapacityScanSteps = 100000;

// --- one push trial in MuJoCo --------------------------------------------------------

// What counts as recovering from a push (stated in --help and in every JSON output).
struct TrialCriteria {
  double quiet = 0.5;           // s of quiet balancing between settling and the push
  double window = 3.0;          // s after the push's end to be back within bounds
  double com_error = 0.02;      // m from the COM target
  double tilt_deg = 5.0;        // degrees of base rotation from its target (upright)
  double max_slip = 0.01;       // m a foot may slide
  double max_lift = 0.01;       // m a foot may rise
  double sustained_hold = 4.0;  // s a sustained push is held (the run then ends)
  // a preset that steps (qp-step) recovers by the stepping criterion instead of com_error and
  // tilt_deg: no fall, the planted feet sliding at most max_slip, no contact between the legs,
  // at most max_steps steps, and at the end of the window the COM slower than rest_speed
  // with the capture point inside the polygon of the soles on the ground
  double rest_speed = 0.02;     // m/s
  int max_steps = 2;
};

// The longest push a search takes, s: past the sustained trial's 4 s hold a push is
// sustained, and every trial simulates it whole.
inline constexpr double kMaxSearchPushDuration = 60.0;
// A push duration as the commands take it: "0.1" -> 0.1 s, "sustained" (or "inf") ->
// math::kSustained; throws std::invalid_argument naming the text otherwise (not a number,
// <= 0 or above kMaxSearchPushDuration).
double ParseDuration(const std::string& text);

struct PushTrial {
  PushKind kind = PushKind::kForce;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit, in W
  double duration = 0.1;   // s, or math::kSustained
  std::string body;        // empty: whole-body COM (force) / base (torque)
  Faults faults;           // the scenario's faults (none by default)
  // push while standing on this foot (its schedule's hold is stretched to cover the push
  // and the recovery window, and it does not return to double support); none by default
  OneFootStance one_foot;
};

struct TrialOutcome {
  bool recovered = false;
  bool fell = false;
  double max_slip = 0, max_lift = 0;  // m
  double peak_tilt_deg = 0;           // base rotation from its target, whole run
  double max_cone_violation = 0;      // see RunSummary
  int saturated_ticks = 0;
  std::string failure;                // why it did not recover ("" if it did)
  bool before_push = false;           // it fell (or went unstable) before the push began
  double push_start = 0;              // s of simulated time
  std::vector<StepRecord> steps;      // the steps taken (a stepping preset)
};

// Simulates settle, quiet stance (on one foot: after the schedule has lifted the other
// foot), the push at `magnitude`, and the recovery window.
// A sustained push is held until the run ends; it is recovered if the robot stands with
// feet in place and the base within tilt_deg (the COM may lean into the push).
TrialOutcome RunPushTrial(const mujoco::Robot& robot, const control::Preset& preset,
                          const PushTrial& trial, double magnitude, const TrialCriteria& criteria);

// --- the whole measurement ------------------------------------------------------------

struct PushLimitOptions {
  double step_fraction = 0.05;        // scan step as a share of the bound
  double resolution_fraction = 0.01;  // resolution as a share of the bound
  double max_factor = 3.0;            // scan up to this multiple of the bound
  TrialCriteria criteria;
};

struct PushLimitResult {
  std::string robot, preset;
  PushTrial trial;
  double capacity = 0;        // N or N m
  double impulse = 0;         // capacity x duration, N s (0 for sustained or torques)
  double bound = 0;           // the physical bound for this push
  double share = 0;           // capacity / bound
  bool bracketed = true;
  bool above_bound = false;   // capacity > bound: needs angular momentum, or a bug
  double peak_tilt_deg = 0;   // base rotation during the largest recovered push
  double first_failure = -1;  // smallest magnitude that failed (-1: none did)
  std::string limited_by;     // why it failed ("a foot slid 12.3 mm", "fell at 1.2 s", ...)
  // false when a trial fell before its push: the robot does not stand in this scenario
  // (its faults, its stance), and the capacity means nothing
  bool stands = true;
  // A stepping preset's force push with a duration: the one-step bound
  // (math::StepStrategyLever) of the better of the two feet's steps, each with its edge gain
  // l (SwingEdgeGain at the reach the preset plans within, PlannedStepReach: measured from
  // the legs, at the height the robot steps at) and the lever s the other sole alone lacks
  // (StanceEdgeLoss), at the lift-off and touchdown times t_lo and t_td the controller itself
  // took, after the push's onset, in the largest push it recovered from; never below the
  // ankle bound. step_bound 0: no step was taken there.
  bool stepping = false;
  double step_reach = 0;      // m, between the sole centres
  double step_edge_gain = 0;    // m, l (math::OneStep::gain) of the step the bound takes
  double stance_edge_loss = 0;  // m, s (math::OneStep::stance_loss) of that step
  std::string bound_swing_foot;  // the contact that step swings (empty: no step taken)
  double lift_off = -1;         // s after the push's onset, t_lo (-1: no step)
  double touchdown = -1;        // s after the push's onset, t_td (-1: no step)
  int steps = 0;              // taken in that push
  double step_length = 0;     // m, the first step's
  double step_bound = 0;      // N
  double step_share = 0;      // capacity / step_bound
  int simulations = 0;
  SettledStance stance;
  PushLimitOptions options;
};

// Measures the capacity of one push kind, direction and duration. Throws
// std::invalid_argument for a bad trial (zero duration, non-unit direction, a torque axis
// neither horizontal nor vertical, an unknown body) or options.
PushLimitResult MeasurePushLimit(const mujoco::Robot& robot, const control::Preset& preset,
                                 const PushTrial& trial, const PushLimitOptions& options);
// The same, with the stance already measured (for sweeps).
PushLimitResult MeasurePushLimit(const mujoco::Robot& robot, const control::Preset& preset,
                                 const PushTrial& trial, const PushLimitOptions& options,
                                 const SettledStance& stance);

std::string ToJson(const PushLimitResult& r);
std::string ToText(const PushLimitResult& r);

}  // namespace poise::sim
