// The sensor model's control delay line (sim/sensor_model.h), without a model: the control
// of N ticks ago once the line is full, the first one before.

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "poise/sim/sensor_model.h"

namespace poise::sim {
namespace {

constexpr int kNu = 3;

// A control that tells its tick: (t + 1) * (1, 2, 3), distinct for every tick.
Eigen::VectorXd ControlOfTick(int t) {
  return (t + 1.0) * Eigen::VectorXd::LinSpaced(kNu, 1.0, kNu);
}

TEST(ControlDelay, ZeroTicksAppliesTheNewest) {
  ControlDelay delay(0, kNu);
  EXPECT_EQ(delay.ticks(), 0);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(delay.Push(ControlOfTick(t)), ControlOfTick(t)) << t;
}

TEST(ControlDelay, AppliesTheControlOfNTicksAgoAndTheFirstBeforeTheLineFills) {
  for (int ticks : {1, 3, 5}) {
    SCOPED_TRACE(ticks);
    ControlDelay delay(ticks, kNu);
    EXPECT_EQ(delay.ticks(), ticks);
    for (int t = 0; t < 4 * ticks + 3; ++t) {
      const Eigen::VectorXd applied = delay.Push(ControlOfTick(t));
      // the first control is held until it is `ticks` old
      const int expected = t < ticks ? 0 : t - ticks;
      ASSERT_EQ(applied, ControlOfTick(expected)) << "tick " << t;
    }
  }
}

TEST(ControlDelay, ResetEmptiesTheLine) {
  ControlDelay delay(2, kNu);
  for (int t = 0; t < 7; ++t) delay.Push(ControlOfTick(t));
  delay.Reset();
  // nothing of before the reset comes out: the first new control is held again
  const Eigen::VectorXd first = -ControlOfTick(0);
  EXPECT_EQ(delay.Push(first), first);
  EXPECT_EQ(delay.Push(ControlOfTick(1)), first);
  EXPECT_EQ(delay.Push(ControlOfTick(2)), first);
  EXPECT_EQ(delay.Push(ControlOfTick(3)), ControlOfTick(1));
}

TEST(ControlDelay, RefusesNegativeSizes) {
  EXPECT_THROW(ControlDelay(-1, kNu), std::invalid_argument);
  EXPECT_THROW(ControlDelay(2, -1), std::invalid_argument);
}

}  // namespace
}  // namespace poise::sim
