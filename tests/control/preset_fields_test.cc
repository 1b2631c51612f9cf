// The table of preset fields (preset_fields.h): every row reaches its own parameter and
// only it, off is off, and the checks and formats say what the rows declare.

#include "poise/control/preset_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "poise/control/model_gains.h"
#include "poise/control/preset.h"

namespace poise::control {
namespace {

// A value of the field's size and type, inside its range and unlike any built-in value.
Eigen::VectorXd Probe(const PresetField& f) {
  Eigen::VectorXd v(f.size());
  switch (f.type) {
    case FieldType::kFlag:
      v.setConstant(0);
      break;
    case FieldType::kChoice:
      v.setConstant(static_cast<double>(f.choices.size() - 1));
      break;
    case FieldType::kCount:
      v.setConstant(7);
      break;
    default:
      for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = 0.123 + 0.01 * static_cast<double>(i);
  }
  return v;
}

TEST(PresetFields, NamesAreUniqueAndEveryRowSaysWhereItLives) {
  std::set<std::string> names;
  for (const PresetField& f : PresetFields()) {
    EXPECT_TRUE(names.insert(f.name).second) << "repeated " << f.name;
    EXPECT_FALSE(f.component.empty()) << f.name;
    EXPECT_FALSE(f.help.empty()) << f.name;
    EXPECT_TRUE(f.get && f.set) << f.name;
    EXPECT_EQ(FindPresetField(f.name), &f);
    if (f.type == FieldType::kChoice) {
      EXPECT_GE(f.choices.size(), 2u) << f.name;
    }
  }
  EXPECT_EQ(FindPresetField("no_such_field"), nullptr);
}

// Setting one field through the table changes that field and no other (on a preset that
// has every feature on: qp-hip, stepping as qp-step does).
TEST(PresetFields, EachRowSetsItsOwnParameterOnly) {
  Preset base = FindBuiltinPreset("qp-hip");
  base.stepping = SteppingParams{};
  for (const PresetField& f : PresetFields()) {
    SCOPED_TRACE(f.name);
    Preset p = base;
    Eigen::VectorXd v = Probe(f);
    const auto before = f.get(base);
    // a flag or a choice: the other value
    if (f.type == FieldType::kFlag && before && (*before)(0) == 0) v.setConstant(1);
    if (f.type == FieldType::kChoice && before && (*before)(0) == v(0)) v.setConstant(0);
    ASSERT_NE(before, std::optional<Eigen::VectorXd>(v)) << "the probe must differ";
    f.set(v, &p);
    ASSERT_TRUE(f.get(p).has_value());
    EXPECT_EQ(*f.get(p), v);
    for (const PresetField& other : PresetFields()) {
      if (&other == &f) continue;
      EXPECT_EQ(other.get(p), other.get(base)) << other.name << " changed with " << f.name;
    }
  }
}

TEST(PresetFields, OptionalFeaturesAreOffInTheType) {
  const Preset pinv = FindBuiltinPreset("report-pinv");
  EXPECT_FALSE(pinv.capture_point.has_value());
  EXPECT_FALSE(pinv.push_observer_gain.has_value());
  EXPECT_FALSE(FindPresetField("dcm_gain")->get(pinv).has_value());
  EXPECT_FALSE(FindPresetField("hip_reach")->get(pinv).has_value());
  EXPECT_EQ(FormatFieldValue(*FindPresetField("dcm_gain"), std::nullopt), "off");
  // turning the capture-point law off takes the hip strategy with it
  Preset hip = FindBuiltinPreset("qp-hip");
  ASSERT_TRUE(hip.capture_point && hip.capture_point->hip);
  FindPresetField("dcm_gain")->set(std::nullopt, &hip);
  EXPECT_FALSE(hip.capture_point.has_value());
  // a hip strategy needs the law; its tilt needs the strategy
  Eigen::VectorXd reach(1);
  reach << 0.02;
  EXPECT_THROW(FindPresetField("hip_reach")->set(reach, &hip), std::invalid_argument);
  Preset qp = FindBuiltinPreset("qp");
  EXPECT_THROW(FindPresetField("hip_max_tilt")->set(reach, &qp), std::invalid_argument);
  FindPresetField("hip_reach")->set(reach, &qp);
  ASSERT_TRUE(qp.capture_point->hip.has_value());
  EXPECT_EQ(qp.capture_point->hip->max_tilt, HipStrategy{}.max_tilt);
}

TEST(PresetFields, RangesAreCheckedEntryByEntry) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PresetField& K_t = *FindPresetField("K_t");
  EXPECT_EQ(CheckFieldValue(K_t, Eigen::Vector3d(1, 0, 2)), "");
  EXPECT_EQ(CheckFieldValue(K_t, Eigen::Vector3d(1, -5, 2)), "[1] = -5 must be finite and >= 0");
  EXPECT_NE(CheckFieldValue(K_t, Eigen::Vector3d(1, 2, nan)), "");
  EXPECT_NE(CheckFieldValue(K_t, Eigen::VectorXd::Ones(2)), "");  // wrong size
  const PresetField& margin = *FindPresetField("sole_margin");
  EXPECT_TRUE(ValueInRange(margin, 1.0));
  EXPECT_FALSE(ValueInRange(margin, 0.0));
  EXPECT_FALSE(ValueInRange(margin, 1.0001));
  const PresetField& dcm = *FindPresetField("dcm_gain");
  EXPECT_FALSE(ValueInRange(dcm, 0.0));  // off, not zero, turns it off
  const PresetField& n = *FindPresetField("qp_max_iterations");
  EXPECT_TRUE(ValueInRange(n, 3));
  EXPECT_FALSE(ValueInRange(n, 2.5));
  const PresetField& mapping = *FindPresetField("torque_mapping");
  EXPECT_TRUE(ValueInRange(mapping, 1));
  EXPECT_FALSE(ValueInRange(mapping, 2));
}

TEST(PresetFields, ValuesFormatAsAConfigWritesThem) {
  const Preset qp = FindBuiltinPreset("qp");
  EXPECT_EQ(FormatFieldValue(*FindPresetField("K_t"), FindPresetField("K_t")->get(qp)),
            "[100 100 3000]");
  EXPECT_EQ(FormatFieldValue(*FindPresetField("K_r"), FindPresetField("K_r")->get(qp)), "20");
  EXPECT_EQ(FormatFieldValue(*FindPresetField("torque_limits"),
                             FindPresetField("torque_limits")->get(qp)),
            "true");
  EXPECT_EQ(
      FormatFieldValue(*FindPresetField("distribution"), FindPresetField("distribution")->get(qp)),
      "sole-qp");
}

// The derived gains are exactly the rows that scale with the model.
TEST(PresetFields, DerivedGainsAreTheScaledRows) {
  std::vector<std::string> scaled;
  for (const PresetField& f : PresetFields()) {
    if (f.scaling != GainScaling::kNone) scaled.push_back(f.name);
  }
  EXPECT_EQ(DerivedGainFields(), scaled);
  EXPECT_EQ(scaled, (std::vector<std::string>{"K_t", "D_t", "K_r", "D_r", "dcm_gain",
                                              "push_observer_gain", "acceleration_weight",
                                              "joint_damping", "foot_hold_kp",
                                              "foot_hold_kd", "posture_kp", "posture_kd",
                                              "swing_time", "step_height", "unload_time",
                                              "load_time"}));
  // a share and a count do not scale with a robot's size
  EXPECT_EQ(FindPresetField("crouch")->scaling, GainScaling::kNone);
  EXPECT_EQ(FindPresetField("max_steps")->scaling, GainScaling::kNone);
}

// swing_time switches stepping: off turns it off, a value turns it on with the other
// fields at Dodo's values; the other stepping fields need it on and say so.
TEST(PresetFields, SwingTimeSwitchesStepping) {
  Eigen::VectorXd x(1);
  x << 0.4;
  Preset qp = FindBuiltinPreset("qp");
  ASSERT_FALSE(qp.stepping.has_value());
  for (const char* name : {"step_height", "unload_time", "load_time", "max_steps", "crouch"}) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(FindPresetField(name)->get(qp).has_value());
    try {
      FindPresetField(name)->set(x, &qp);
      ADD_FAILURE() << "set on a preset that does not step";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("stepping is off"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(qp.stepping.has_value());
  }
  FindPresetField("swing_time")->set(x, &qp);
  ASSERT_TRUE(qp.stepping.has_value());
  EXPECT_EQ(qp.stepping->swing_time, 0.4);
  EXPECT_EQ(qp.stepping->step_height, SteppingParams{}.step_height);
  EXPECT_EQ(qp.stepping->max_steps, SteppingParams{}.max_steps);
  // now the others may be set; a count is stored as the whole number it is
  x << 3;
  FindPresetField("max_steps")->set(x, &qp);
  EXPECT_EQ(qp.stepping->max_steps, 3);
  // only swing_time may be off: off elsewhere is refused while stepping is on
  EXPECT_FALSE(FindPresetField("step_height")->optional);
  EXPECT_THROW(FindPresetField("step_height")->set(std::nullopt, &qp), std::invalid_argument);
  FindPresetField("swing_time")->set(std::nullopt, &qp);
  EXPECT_FALSE(qp.stepping.has_value());
}

// The stepping ranges: times and height > 0, max_steps a whole number >= 1, crouch in
// [0, 1) (no crouch is allowed; a COM lowered by its whole height is not).
TEST(PresetFields, SteppingRanges) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const char* name : {"swing_time", "step_height", "unload_time", "load_time"}) {
    SCOPED_TRACE(name);
    const PresetField& f = *FindPresetField(name);
    EXPECT_TRUE(ValueInRange(f, 1e-3));
    EXPECT_FALSE(ValueInRange(f, 0.0));
    EXPECT_FALSE(ValueInRange(f, -0.1));
    EXPECT_FALSE(ValueInRange(f, nan));
  }
  const PresetField& n = *FindPresetField("max_steps");
  EXPECT_TRUE(ValueInRange(n, 1));
  EXPECT_FALSE(ValueInRange(n, 0));
  EXPECT_FALSE(ValueInRange(n, 2.5));
  const PresetField& crouch = *FindPresetField("crouch");
  EXPECT_TRUE(ValueInRange(crouch, 0.0));
  EXPECT_TRUE(ValueInRange(crouch, 0.99));
  EXPECT_FALSE(ValueInRange(crouch, 1.0));
  EXPECT_FALSE(ValueInRange(crouch, -0.01));
  EXPECT_EQ(CheckFieldValue(crouch, Eigen::VectorXd::Constant(1, 1.0)), " = 1 must be in [0, 1)");
}

// ValidatePreset names the preset and the stepping field out of range.
TEST(PresetFields, ValidatePresetRefusesBadSteppingByName) {
  const Preset step = FindBuiltinPreset("qp-step");
  EXPECT_NO_THROW(ValidatePreset(step));
  const auto message = [&step](void (*edit)(SteppingParams*)) {
    Preset p = step;
    edit(&*p.stepping);
    try {
      ValidatePreset(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([](SteppingParams* s) { s->crouch = 1; }),
            "preset 'qp-step': crouch = 1 must be in [0, 1)");
  EXPECT_EQ(message([](SteppingParams* s) { s->max_steps = 0; }),
            "preset 'qp-step': max_steps = 0 must be a whole number in [1, 100000]");
  EXPECT_EQ(message([](SteppingParams* s) { s->unload_time = -0.02; }),
            "preset 'qp-step': unload_time = -0.02 must be finite and > 0");
  EXPECT_EQ(message([](SteppingParams* s) { s->swing_time = std::nan(""); }),
            "preset 'qp-step': swing_time = nan must be finite and > 0");
  EXPECT_EQ(message([](SteppingParams* s) { s->crouch = 0; }), "accepted");
}

TEST(PresetFields, EveryBuiltinPresetIsInsideEveryRange) {
  for (const Preset& p : BuiltinPresets()) {
    SCOPED_TRACE(p.name);
    for (const PresetField& f : PresetFields()) {
      const auto v = f.get(p);
      if (v) {
        EXPECT_EQ(CheckFieldValue(f, *v), "") << f.name;
      }
    }
    EXPECT_NO_THROW(ValidatePreset(p));
  }
}

}  // namespace
}  // namespace poise::control
