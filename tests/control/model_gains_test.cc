// Model-derived default gains: Dodo's quantities give back its tuned gains exactly, and the
// scaling laws hold for a robot of another size.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "poise/control/model_gains.h"

namespace poise::control {
namespace {

// Rounding to 3 significant digits moves a value by at most half a unit of its third
// digit: 0.5e-2 relative (plus rounding of the double itself).
constexpr double kRoundingTolerance = 0.005 + 1e-12;

TEST(ModelGains, DodoGivesItsTunedGains) {
  const Preset base = FindBuiltinPreset(kDefaultPreset);
  const Preset derived = DeriveGains(DodoScale(), base);
  const Preset tuned = DodoTunedGains();
  // exact: the rounding absorbs the reference quantities' 6-digit precision
  EXPECT_EQ(derived.K_t, tuned.K_t);
  EXPECT_EQ(derived.D_t, tuned.D_t);
  EXPECT_EQ(derived.K_r, tuned.K_r);
  EXPECT_EQ(derived.D_r, tuned.D_r);
  EXPECT_EQ(derived.dcm_gain, 40.0);
  EXPECT_EQ(derived.push_observer_gain, 100.0);
  EXPECT_EQ(derived.joint_damping, 0.1);
  EXPECT_EQ(derived.foot_hold_kp, 400.0);
  EXPECT_EQ(derived.foot_hold_kd, 40.0);
  EXPECT_EQ(derived.posture_kp, 100.0);
  EXPECT_EQ(derived.posture_kd, 20.0);
  // fields that are not gains stay the preset's
  EXPECT_EQ(derived.Q, base.Q);
  EXPECT_EQ(derived.sole_margin, base.sole_margin);
}

TEST(ModelGains, ScalingLawsForALargerRobot) {
  ModelScale s = DodoScale();
  s.mass *= 20;                 // 80 kg
  s.com_height *= 2.5;          // w falls by sqrt(2.5)
  s.rotational_inertia *= 100;
  s.leg_inertia *= 50;
  const Preset p = DeriveGains(s, FindBuiltinPreset(kDefaultPreset));
  const Preset t = DodoTunedGains();
  const double rw = 1 / std::sqrt(2.5);
  const auto near = [](double value, double expected) {
    return std::abs(value - expected) <= kRoundingTolerance * std::abs(expected);
  };
  EXPECT_PRED2(near, p.K_t.z(), t.K_t.z() * 20 * rw * rw);
  EXPECT_PRED2(near, p.D_t.z(), t.D_t.z() * 20 * rw);
  EXPECT_PRED2(near, p.K_r.x(), t.K_r.x() * 100 * rw * rw);
  EXPECT_PRED2(near, p.D_r.y(), t.D_r.y() * 100 * rw);
  EXPECT_PRED2(near, p.dcm_gain, t.dcm_gain * rw);
  EXPECT_PRED2(near, p.push_observer_gain, t.push_observer_gain * rw);
  EXPECT_PRED2(near, p.foot_hold_kp, t.foot_hold_kp * rw * rw);
  EXPECT_PRED2(near, p.posture_kd, t.posture_kd * rw);
  EXPECT_PRED2(near, p.joint_damping, t.joint_damping * 50 * rw);
  // and they are not Dodo's
  EXPECT_NE(p.K_t.z(), t.K_t.z());
  EXPECT_NO_THROW(ValidatePreset(p));
}

TEST(ModelGains, RoundsToThreeDigits) {
  EXPECT_EQ(RoundToThreeDigits(123456.0), 123000.0);
  EXPECT_EQ(RoundToThreeDigits(0.0012345), 0.00123);
  EXPECT_EQ(RoundToThreeDigits(-2.345678), -2.35);
  EXPECT_EQ(RoundToThreeDigits(0.1 * (1 + 1e-9)), 0.1);
  EXPECT_EQ(RoundToThreeDigits(0.0), 0.0);
}

TEST(ModelGains, BadQuantitiesAreRefusedByName) {
  const Preset base = FindBuiltinPreset(kDefaultPreset);
  ModelScale s = DodoScale();
  s.com_height = 0;
  try {
    DeriveGains(s, base);
    ADD_FAILURE() << "a zero COM height was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("COM height"), std::string::npos) << e.what();
  }
  s = DodoScale();
  s.mass = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DeriveGains(s, base), std::invalid_argument);
}

TEST(ModelGains, CopiesOnlyTheNamedFields) {
  Preset from = DodoTunedGains();
  Preset to = FindBuiltinPreset(kDefaultPreset);
  to.posture_kp = 7;
  CopyGainFields(from, {"K_t", "dcm_gain"}, &to);
  EXPECT_EQ(to.K_t, from.K_t);
  EXPECT_EQ(to.dcm_gain, from.dcm_gain);
  EXPECT_EQ(to.posture_kp, 7.0);
  EXPECT_THROW(CopyGainFields(from, {"Q"}, &to), std::invalid_argument);
}

}  // namespace
}  // namespace poise::control
