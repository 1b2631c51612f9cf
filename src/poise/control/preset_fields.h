#pragma once
// Every preset field a robot config can set, in one table: its name (the YAML key), unit,
// the component whose parameters hold it, its type and range, whether it is optional (a
// feature that can be off) and how model_gains.h scales it with a robot's size. The robot
// config parser, ValidatePreset(), the derived gains and `poise presets` all read this
// table: a new field of a component's parameter struct needs only its row here.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/control/preset.h"

namespace poise::control {

enum class FieldType {
  kNumber,   // one real number
  kVector3,  // three numbers (a config may give one for every axis)
  kVector6,  // six numbers (likewise)
  kCount,    // a whole number
  kFlag,     // true or false (stored as 1 or 0)
  kChoice,   // one of PresetField::choices (stored as its index)
};

enum class FieldRange {
  kNonNegative,  // finite, >= 0
  kPositive,     // finite, > 0
  kShare,        // in (0, 1]
  kPartShare,    // in [0, 1): a share that may be none but never the whole (the crouch: a
                 // COM lowered by all of its height is on the floor)
};

// How a gain scales from Dodo's tuned value to a robot of mass m, COM height h, rotational
// inertia I, leg joint inertia L and natural frequency w = sqrt(g / h), as ratios to
// Dodo's (model_gains.h).
enum class GainScaling {
  kNone,              // not derived from the model
  kMassStiffness,     // x m w^2
  kMassDamping,       // x m w
  kInertiaStiffness,  // x I w^2
  kInertiaDamping,    // x I w
  kRate,              // x w
  kRateSquared,       // x w^2
  kLegDamping,        // x L w
  kInertiaSquared,    // x I^2
  kTime,              // x 1/w: a pendulum of height h falls in a time ~ 1/w, so a step that
                      // must land before the COM has gone too far takes that long
  kLength,            // x h: a step's clearance scales with the leg, whose length is ~ h
};

struct PresetField {
  std::string name;       // the robot config's key, e.g. "K_t"
  std::string unit;       // SI; empty for a pure number, a flag or a choice
  std::string component;  // whose parameters hold it, e.g. "capture point"
  std::string help;       // one line
  FieldType type = FieldType::kNumber;
  FieldRange range = FieldRange::kNonNegative;
  GainScaling scaling = GainScaling::kNone;
  bool optional = false;             // may be "off" (the feature it sets is not used)
  std::vector<std::string> choices;  // kChoice: the names, in the enum's order
  // The value as 1, 3 or 6 numbers; none when the field's feature is off.
  std::function<std::optional<Eigen::VectorXd>(const Preset&)> get;
  // Sets the value (none: turns the feature off). Throws std::invalid_argument when the
  // preset has no place for it (a hip strategy without the capture-point law).
  std::function<void(const std::optional<Eigen::VectorXd>&, Preset*)> set;

  // How many numbers the value has: 1, 3 or 6.
  int size() const;
};

// The table, in the order fields are applied and listed.
const std::vector<PresetField>& PresetFields();
// The field of that name, or null.
const PresetField* FindPresetField(const std::string& name);

// Whether one entry of the field's value is inside its range (and, for flags, choices and
// counts, a valid one).
bool ValueInRange(const PresetField& f, double x);
// Empty when v (of f.size() numbers) is inside f's range; otherwise the reason, starting
// with the entry and its value: "[1] = -5 must be finite and >= 0".
std::string CheckFieldValue(const PresetField& f, const Eigen::VectorXd& v);
// The value as a config would write it: "40", "[100 100 3000]", "true", "sole-qp", "off".
std::string FormatFieldValue(const PresetField& f, const std::optional<Eigen::VectorXd>& v);
// The shortest decimal that reads back as x ("1.0000001", not the "1" of six digits): the
// value a message about a range shows.
std::string ExactNumber(double x);
// "finite, >= 0", "> 0", "in (0, 1]", "true or false", "one of pinv, report-qp, sole-qp".
std::string DescribeRange(const PresetField& f);

}  // namespace poise::control
