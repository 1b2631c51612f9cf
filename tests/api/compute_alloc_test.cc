// Controller::Compute does not touch the heap: Dodo driven through the facade in its own
// simulation, with the default preset and with qp-step through a step. This file replaces
// the global allocation functions with counting versions (support/allocation_counter.h), so
// it is an executable of its own.

#include <gtest/gtest.h>

#include <string>

#include <Eigen/Core>

#include "poise/api/controller.h"
#include "poise/sim/disturbances.h"
#include "poise/sim/push.h"
#include "support/allocation_counter.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise {
namespace {

// The heap allocations of Compute over ticks [from, to) s of a run with one push, the
// simulation's own steps not counted.
long ComputeAllocations(const std::string& preset, const std::string& push_spec, double from,
                        double to, int* steps_seen) {
  const mujoco::Robot& robot = testing::Dodo();
  const mjModel* m = robot.model();
  ControllerOptions options;
  options.preset = preset;
  Controller c(Robot(testing::DodoConfig()), options);
  mujoco::DataPtr data = mujoco::MakeData(m);
  mjData* d = data.get();
  robot.ResetToKeyframe(d, m);
  sim::Disturbances push(m, robot.base_body(), {sim::ParsePush(push_spec)});
  Eigen::VectorXd tau(robot.info().nu);
  long allocations = 0;
  bool lifted = false;
  while (d->time < to) {
    const Eigen::Map<const Eigen::VectorXd> q(d->qpos, m->nq), v(d->qvel, m->nv);
    if (d->time >= from) {
      testing::AllocationCounter counter;
      c.Compute(d->time, q, v, tau);
      allocations += counter.Stop();
    } else {
      c.Compute(d->time, q, v, tau);
    }
    bool both = true;
    for (bool f : c.feet_in_contact()) both = both && f;
    lifted = lifted || !both;
    mj_step1(m, d);
    robot.ApplyControls(c.ctrl(), d);
    push.Apply(d);
    mj_step2(m, d);
  }
  *steps_seen = lifted ? 1 : 0;
  return allocations;
}

TEST(ComputeAllocations, TheDefaultPresetUnderAPushDoesNotAllocate) {
  if (!testing::kCountingAllocations) GTEST_SKIP() << testing::kNotCounted;
  int lifted = 0;
  EXPECT_EQ(ComputeAllocations("qp", "force,dir=x,mag=10,start=0.6,dur=0.1", 0.5, 1.5, &lifted), 0);
}

TEST(ComputeAllocations, AStepDoesNotAllocate) {
  if (!testing::kCountingAllocations) GTEST_SKIP() << testing::kNotCounted;
  int lifted = 0;
  // 25 N forward for 0.1 s: beyond the ankles, qp-step lifts a foot and steps
  EXPECT_EQ(ComputeAllocations("qp-step", "force,dir=x,mag=25,start=0.6,dur=0.1", 0.5, 2.0, &lifted), 0);
  EXPECT_EQ(lifted, 1);
}

}  // namespace
}  // namespace poise
