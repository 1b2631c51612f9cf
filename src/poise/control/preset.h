#pragma once
// Controller presets: a named set of each component's parameters.

#include <optional>
#include <string>
#include <vector>

#include "poise/control/capture_point.h"
#include "poise/control/distributor.h"
#include "poise/control/stepping.h"
#include "poise/control/torque_mapper.h"
#include "poise/control/wrench_law.h"

namespace poise::control {

// A preset is each component's own typed parameters; every field a robot config can set is
// listed, with its unit, range and scaling, in preset_fields.h.
struct Preset {
  std::string name;
  std::string description;
  // a preset built on another (qp-hip on qp): a robot config's overrides of the base apply
  // to it too, before its own ("" = none)
  std::string base;
  ComWrenchGains wrench;  // step 1 (report eq. 3-5)
  // the horizontal COM force by capture-point feedback, replacing K_t and D_t along x and
  // y (none: the report's PD of eq. 3)
  std::optional<CapturePointParams> capture_point;
  // bandwidth of the push observer (push_observer.h), 1/s: the capture-point law moves its
  // centre of pressure to meet the estimated external force (none: no observer)
  std::optional<double> push_observer_gain;
  DistributionParams distribution;  // step 2 (eq. 9-13)
  TorqueMappingParams torques;      // step 3 (eq. 14, or inverse dynamics)
  // take a step when a push makes the robot uncapturable in place (sim/step_planner.h;
  // none: never step)
  std::optional<SteppingParams> stepping;
};

// The presets poise ships: report-pinv, report-qp (both the report's values as printed),
// qp (the default, with the gains tuned on Dodo), qp-hip (qp with the hip strategy) and
// qp-step (qp that steps).
std::vector<Preset> BuiltinPresets();
// The preset of that name in the list; throws std::invalid_argument listing the known names:
// "unknown preset 'x' (known: a, b)".
const Preset& FindPresetIn(const std::vector<Preset>& presets, const std::string& name);
// The built-in preset of that name; throws as FindPresetIn does.
Preset FindBuiltinPreset(const std::string& name);
inline constexpr const char* kDefaultPreset = "qp";

// Throws std::invalid_argument naming the preset and the field when a field is outside
// its range (preset_fields.h) or the method's required weights are missing.
void ValidatePreset(const Preset& preset);

// Throws std::invalid_argument when a gain is too fast for the control tick `timestep` (s):
// the push observer's gain times the timestep above kMaxObserverGainSteps. timestep 0: no
// check.
void ValidatePresetForTimestep(const Preset& preset, double timestep);

}  // namespace poise::control
