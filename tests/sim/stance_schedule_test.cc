// The one-foot schedule's timeline and its parser, without a simulation.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "poise/sim/stance_schedule.h"
#include "support/one_foot.h"

namespace poise::sim {
namespace {

OneFootStance Schedule() { return testing::LeftFootSchedule(); }

TEST(StanceSchedule, PhasesInOrder) {
  const OneFootStance s = Schedule();
  EXPECT_DOUBLE_EQ(s.HoldStart(), 1.0 + 1.5 + 0.5 + 0.5);
  EXPECT_DOUBLE_EQ(s.HoldEnd(), s.HoldStart() + 2.0);
  EXPECT_DOUBLE_EQ(s.End(), s.HoldEnd() + 0.5 + 0.5 + 1.5);
  EXPECT_FALSE(Evaluate(s, 0.99).scheduled);
  // mid-shift: both feet carry load, the COM is half way
  StanceSetpoint p = Evaluate(s, 1.75);
  EXPECT_TRUE(p.scheduled);
  EXPECT_NEAR(p.com_share, 0.5, 1e-12);
  EXPECT_EQ(p.load_share, 1.0);
  EXPECT_FALSE(p.lifted);
  // mid-unload
  p = Evaluate(s, 2.75);
  EXPECT_NEAR(p.com_share, 1.0, 1e-12);
  EXPECT_NEAR(p.load_share, 0.5, 1e-12);
  EXPECT_FALSE(p.lifted);
  // hold: up, no load, over the stance foot
  p = Evaluate(s, 4.0);
  EXPECT_TRUE(p.lifted);
  EXPECT_EQ(p.load_share, 0.0);
  EXPECT_NEAR(p.height, 0.03, 1e-12);
  EXPECT_EQ(p.height_rate, 0.0);
  // lowering, then loading, then the COM going back
  p = Evaluate(s, s.HoldEnd() + 0.25);
  EXPECT_TRUE(p.lifted);
  EXPECT_NEAR(p.height, 0.015, 1e-12);
  EXPECT_LT(p.height_rate, 0);
  p = Evaluate(s, s.HoldEnd() + 0.75);
  EXPECT_FALSE(p.lifted);
  EXPECT_NEAR(p.load_share, 0.5, 1e-12);
  EXPECT_NEAR(p.com_share, 1.0, 1e-12);
  p = Evaluate(s, s.End() - 0.75);
  EXPECT_NEAR(p.com_share, 0.5, 1e-12);
  EXPECT_EQ(p.load_share, 1.0);
  EXPECT_FALSE(Evaluate(s, s.End()).scheduled);
}

// Nothing jumps: sampled every 0.1 ms, each value changes by no more than its largest
// rate allows (half cosines: pi/2 over the duration), and the rates are the values'
// derivatives (central differences, error O(dt^2) ~ 1e-6 of the rate).
TEST(StanceSchedule, ContinuousWithConsistentRates) {
  const OneFootStance s = Schedule();
  const double dt = 1e-4;
  const double max_com_rate = M_PI / (2 * s.shift);
  const double max_load_rate = M_PI / (2 * s.ramp);
  const double max_height_rate = s.lift * M_PI / (2 * s.lift_time);
  StanceSetpoint last = Evaluate(s, s.start);
  for (double t = s.start + dt; t < s.End() - dt; t += dt) {
    const StanceSetpoint p = Evaluate(s, t);
    EXPECT_LE(std::abs(p.com_share - last.com_share), max_com_rate * dt * 1.001) << t;
    EXPECT_LE(std::abs(p.load_share - last.load_share), max_load_rate * dt * 1.001) << t;
    EXPECT_LE(std::abs(p.height - last.height), max_height_rate * dt * 1.001) << t;
    // a foot is lifted only with no load, and touches down at zero height
    if (p.lifted) {
      EXPECT_EQ(p.load_share, 0.0) << t;
    } else {
      EXPECT_LT(p.height, 1e-9) << t;
    }
    const StanceSetpoint a = Evaluate(s, t - dt), b = Evaluate(s, t + dt);
    EXPECT_NEAR((b.height - a.height) / (2 * dt), p.height_rate, 1e-5 + 1e-3 * max_height_rate) << t;
    EXPECT_NEAR((b.com_share - a.com_share) / (2 * dt), p.com_share_rate, 1e-3 * max_com_rate) << t;
    last = p;
  }
}

TEST(StanceSchedule, WithoutReturnItEndsInTheHold) {
  OneFootStance s = Schedule();
  s.return_to_double = false;
  EXPECT_DOUBLE_EQ(s.End(), s.HoldEnd());
  EXPECT_TRUE(Evaluate(s, s.HoldEnd() - 1e-6).lifted);
}

TEST(StanceSchedule, ParsesEveryField) {
  const OneFootStance s =
      ParseOneFootStance("right,start=2,shift=1,ramp=0.25,lift=0.05,lift-time=0.4,hold=30,return=no");
  EXPECT_EQ(s.foot, "right");
  EXPECT_EQ(s.start, 2.0);
  EXPECT_EQ(s.shift, 1.0);
  EXPECT_EQ(s.ramp, 0.25);
  EXPECT_EQ(s.lift, 0.05);
  EXPECT_EQ(s.lift_time, 0.4);
  EXPECT_EQ(s.hold, 30.0);
  EXPECT_FALSE(s.return_to_double);
  EXPECT_EQ(ParseOneFootStance("left").foot, "left");
}

TEST(StanceSchedule, RefusesBadSpecsNamingTheField) {
  const struct {
    const char* spec;
    const char* names;
  } cases[] = {
      {"", "contact name"},
      {"hold=3", "contact name"},
      {"left,hold", "not key=value"},
      {"left,hold=-1", "hold"},
      {"left,hold=nan", "hold"},
      {"left,shift=0", "shift"},
      {"left,ramp=inf", "ramp"},
      {"left,lift=0", "lift"},
      {"left,lift=2", "lift"},
      {"left,lift-time=-0.1", "lift-time"},
      {"left,start=-1", "start"},
      {"left,start=x", "start"},
      {"left,return=maybe", "return"},
      {"left,speed=2", "unknown field 'speed'"},
  };
  for (const auto& c : cases) {
    try {
      ParseOneFootStance(c.spec);
      ADD_FAILURE() << "accepted '" << c.spec << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.names), std::string::npos)
          << "'" << c.spec << "': " << e.what();
    }
  }
}

// A phase shorter than a physics step falls between two ticks: the COM would jump over the
// foot, or the foot never rise. One step exactly passes, as does a fraction over it (the
// schedule is sampled at every tick); hold may be 0; no stance asked for passes.
TEST(StanceSchedule, PhasesLastAtLeastOnePhysicsStep) {
  constexpr double kTimestep = 0.001;
  EXPECT_NO_THROW(RequireStepLongPhases(Schedule(), kTimestep));
  EXPECT_NO_THROW(RequireStepLongPhases(OneFootStance{}, kTimestep));
  OneFootStance s = Schedule();
  s.shift = s.ramp = s.lift_time = kTimestep;
  s.hold = 0;
  EXPECT_NO_THROW(RequireStepLongPhases(s, kTimestep));
  s.lift_time = 1.5 * kTimestep;
  EXPECT_NO_THROW(RequireStepLongPhases(s, kTimestep));
  const std::pair<const char*, double OneFootStance::*> phases[] = {
      {"shift", &OneFootStance::shift},
      {"ramp", &OneFootStance::ramp},
      {"lift-time", &OneFootStance::lift_time}};
  for (const auto& [field, member] : phases) {
    OneFootStance t = Schedule();
    t.*member = 1e-9;
    try {
      RequireStepLongPhases(t, kTimestep);
      ADD_FAILURE() << field << " of 1e-9 s passed";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(field) +
                                           " 1e-09 s is shorter than one physics step (0.001 s)"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(StanceSchedule, StartDefaultsAfterTheSettlePhaseAndNotInsideIt) {
  OneFootStance s = Schedule();
  s.start = -1;
  ResolveStart(0.2, &s);
  EXPECT_DOUBLE_EQ(s.start, 0.7);
  s.start = 0.1;
  EXPECT_THROW(ResolveStart(0.2, &s), std::invalid_argument);
}

}  // namespace
}  // namespace poise::sim
