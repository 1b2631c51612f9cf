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
  EXPECT_EQ(derived.wrench.K_t, tuned.wrench.K_t);
  EXPECT_EQ(derived.wrench.D_t, tuned.wrench.D_t);
  EXPECT_EQ(derived.wrench.K_r, tuned.wrench.K_r);
  EXPECT_EQ(derived.wrench.D_r, tuned.wrench.D_r);
  EXPECT_EQ(derived.capture_point->gain, 40.0);
  EXPECT_EQ(*derived.push_observer_gain, 100.0);
  EXPECT_EQ(derived.torques.joint_damping, 0.1);
  EXPECT_EQ(derived.torques.inverse_dynamics.foot_hold_kp, 400.0);
  EXPECT_EQ(derived.torques.inverse_dynamics.foot_hold_kd, 40.0);
  EXPECT_EQ(derived.torques.inverse_dynamics.posture_kp, 100.0);
  EXPECT_EQ(derived.torques.inverse_dynamics.posture_kd, 20.0);
  // fields that are not gains stay the preset's
  EXPECT_EQ(derived.distribution.Q, base.distribution.Q);
  EXPECT_EQ(derived.distribution.sole_margin, base.distribution.sole_margin);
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
  EXPECT_PRED2(near, p.wrench.K_t.z(), t.wrench.K_t.z() * 20 * rw * rw);
  EXPECT_PRED2(near, p.wrench.D_t.z(), t.wrench.D_t.z() * 20 * rw);
  EXPECT_PRED2(near, p.wrench.K_r.x(), t.wrench.K_r.x() * 100 * rw * rw);
  EXPECT_PRED2(near, p.wrench.D_r.y(), t.wrench.D_r.y() * 100 * rw);
  EXPECT_PRED2(near, p.capture_point->gain, t.capture_point->gain * rw);
  EXPECT_PRED2(near, *p.push_observer_gain, *t.push_observer_gain * rw);
  EXPECT_PRED2(near, p.torques.inverse_dynamics.foot_hold_kp, t.torques.inverse_dynamics.foot_hold_kp * rw * rw);
  EXPECT_PRED2(near, p.torques.inverse_dynamics.posture_kd, t.torques.inverse_dynamics.posture_kd * rw);
  EXPECT_PRED2(near, p.torques.joint_damping, t.torques.joint_damping * 50 * rw);
  // and they are not Dodo's
  EXPECT_NE(p.wrench.K_t.z(), t.wrench.K_t.z());
  EXPECT_NO_THROW(ValidatePreset(p));
}

// Dodo is the reference of the scaling: its stepping values come back as qp-step's
// constants exactly, and qp, which does not step, is not made to.
TEST(ModelGains, DodoGivesItsSteppingValues) {
  const Preset derived = DeriveGains(DodoScale(), FindBuiltinPreset("qp-step"));
  ASSERT_TRUE(derived.stepping.has_value());
  const SteppingParams dodo;
  EXPECT_EQ(derived.stepping->swing_time, dodo.swing_time);
  EXPECT_EQ(derived.stepping->step_height, dodo.step_height);
  EXPECT_EQ(derived.stepping->unload_time, dodo.unload_time);
  EXPECT_EQ(derived.stepping->load_time, dodo.load_time);
  EXPECT_EQ(derived.stepping->max_steps, dodo.max_steps);
  EXPECT_EQ(derived.stepping->crouch, dodo.crouch);
  EXPECT_FALSE(DeriveGains(DodoScale(), FindBuiltinPreset(kDefaultPreset)).stepping.has_value());
}

// The times scale as 1/w, the height as h. Gravity a quarter of Dodo's at Dodo's height
// halves w alone: the times double (0.25 -> 0.5 s: exact after rounding to 3 digits), the
// height stays. A COM 4 times as high halves w too and quadruples the height. The crouch
// (a share) and max_steps (a count) never scale.
TEST(ModelGains, SteppingTimesScaleAsOneOverWAndTheHeightAsH) {
  const Preset step = FindBuiltinPreset("qp-step");
  const SteppingParams dodo;
  ModelScale low_gravity = DodoScale();
  low_gravity.gravity /= 4;
  const SteppingParams a = *DeriveGains(low_gravity, step).stepping;
  EXPECT_EQ(a.swing_time, 2 * dodo.swing_time);
  EXPECT_EQ(a.unload_time, 2 * dodo.unload_time);
  EXPECT_EQ(a.load_time, 2 * dodo.load_time);
  EXPECT_EQ(a.step_height, dodo.step_height);
  EXPECT_EQ(a.crouch, dodo.crouch);
  EXPECT_EQ(a.max_steps, dodo.max_steps);
  ModelScale tall = DodoScale();
  tall.com_height *= 4;
  const SteppingParams b = *DeriveGains(tall, step).stepping;
  EXPECT_EQ(b.swing_time, 0.5);
  EXPECT_EQ(b.load_time, 0.1);
  EXPECT_EQ(b.step_height, 0.12);
  EXPECT_EQ(b.crouch, dodo.crouch);
  EXPECT_EQ(b.max_steps, dodo.max_steps);
  EXPECT_NO_THROW(ValidatePreset(DeriveGains(tall, step)));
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
  to.torques.inverse_dynamics.posture_kp = 7;
  CopyGainFields(from, {"K_t", "dcm_gain"}, &to);
  EXPECT_EQ(to.wrench.K_t, from.wrench.K_t);
  EXPECT_EQ(to.capture_point->gain, from.capture_point->gain);
  EXPECT_EQ(to.torques.inverse_dynamics.posture_kp, 7.0);
  EXPECT_THROW(CopyGainFields(from, {"Q"}, &to), std::invalid_argument);
}

}  // namespace
}  // namespace poise::control
