// Runner::Step does not touch the heap once running, with every part of the tick at work:
// noisy sensors on the nominal model, the control delay, pushes, the viewer's perturbation
// and the one-foot contact schedule. This file replaces the global allocation functions
// with counting versions (support/allocation_counter.h), so it is an executable of its own.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "poise/config/robot_config.h"
#include "poise/sim/runner.h"
#include "support/allocation_counter.h"
#include "support/dodo.h"

namespace poise::sim {
namespace {

using testing::AllocationCounter;
using testing::Dodo;

// The default preset: its QP, inverse dynamics (with the Jacobians differenced between
// ticks) and torque map, on top of the runner's parts.
const control::Preset& DefaultPreset() {
  static const control::Preset preset = sim::FindPreset(Dodo(), "qp");
  return preset;
}

// Steps through the settle phase, then counts the allocations of `seconds` s of ticks.
long AllocationsOfSteps(Runner* runner, double seconds) {
  while (runner->data()->time < 0.5) runner->Step();
  const double end = runner->data()->time + seconds;
  AllocationCounter counter;
  while (runner->data()->time < end) runner->Step();
  return counter.Stop();
}

TEST(RunnerAllocations, StepWithFaultsPushesAndAPerturbationDoesNotAllocate) {
  if (!testing::kCountingAllocations) GTEST_SKIP() << testing::kNotCounted;
  RunOptions o;
  o.duration = 10;
  o.faults.joint_position_noise = 0.002;
  o.faults.joint_velocity_noise = 0.02;
  o.faults.base_orientation_noise = 0.002;
  o.faults.payload_mass = 0.5;
  o.faults.control_delay = 3;
  Push push;
  push.magnitude = 5;
  push.start = 0.6;
  push.duration = 0.1;
  o.pushes = {push};
  Runner runner(Dodo(), DefaultPreset(), o);
  runner.SetPerturbation(Dodo().base_body(), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::Zero());
  EXPECT_EQ(AllocationsOfSteps(&runner, 0.5), 0);
  EXPECT_FALSE(runner.metrics().fell());
}

TEST(RunnerAllocations, StepOnTheOneFootScheduleDoesNotAllocate) {
  if (!testing::kCountingAllocations) GTEST_SKIP() << testing::kNotCounted;
  RunOptions o;
  o.duration = 10;
  o.one_foot.foot = "left";
  o.one_foot.start = 0.6;
  o.one_foot.shift = 0.5;
  o.one_foot.ramp = 0.3;
  o.one_foot.lift_time = 0.3;
  o.one_foot.hold = 0.3;
  Runner runner(Dodo(), DefaultPreset(), o);
  // through every phase of the schedule, back to double support
  EXPECT_EQ(AllocationsOfSteps(&runner, runner.options().one_foot.End() - 0.5 + 0.1), 0);
}

}  // namespace
}  // namespace poise::sim
