// Never a NaN: a broken state, a QP the solver gives up on, both feet unloaded, a state
// MuJoCo itself rejects: every applied control is finite, the status says what happened,
// the run's summary counts it, nothing crashes.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "poise/sim/runner.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise::sim {
namespace {

using testing::Dodo;
using testing::Qp;

bool AppliedControlsFinite(const Runner& r) {
  for (int a = 0; a < r.model()->nu; ++a) {
    if (!std::isfinite(r.data()->ctrl[a])) return false;
  }
  return r.command().ctrl.allFinite() && r.command().tau.allFinite();
}

// An upward push of three times the weight lifts Dodo off the floor: the desired vertical
// force turns negative, which no unilateral contact can give. The sole cones are
// homogeneous (zero is always feasible), so the QP still solves: no pulling wrench, finite
// torques, and the robot lands or falls without a NaN.
TEST(NeverNaN, BothFeetUnloadedByAnUpwardPush) {
  RunOptions o;
  o.duration = 3.0;
  o.stop_on_fall = false;
  Push p;
  p.direction = Eigen::Vector3d::UnitZ();
  p.magnitude = 3.0 * Dodo().info().mass * Dodo().info().gravity;
  p.start = 1.0;
  p.duration = 0.15;
  o.pushes = {p};
  Runner runner(Dodo(), Qp(), o);
  bool airborne = false;
  double min_planned_fz = 0;
  runner.Run([&](const Runner& r) {
    ASSERT_TRUE(AppliedControlsFinite(r)) << "t = " << r.state().time;
    if (r.contact_points().sum() == 0 && r.state().time > p.start) airborne = true;
    // the normal force in each contact frame (the feet may end up tilted or upside down)
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d normal = r.state().contacts[i].R_WC.col(2);
      min_planned_fz = std::min(min_planned_fz,
                                normal.dot(r.command().distribution.wrenches.segment<3>(6 * i)));
    }
  });
  EXPECT_TRUE(airborne);  // the push did lift the robot
  // the plan never asks the ground to pull: the normal force along each sole's normal is
  // >= 0 up to the QP's feasibility tolerance
  EXPECT_GE(min_planned_fz, -1e-6);
  EXPECT_EQ(runner.Summary().solver_failures, 0);
  EXPECT_EQ(runner.Summary().invalid_states, 0);
}

// A solver allowed a single active-set change cannot finish the QPs of a push: those ticks
// keep the previous wrenches, report solver-failed, and the summary counts them.
TEST(NeverNaN, SolverIterationLimitIsReportedAndTheTorquesStayFinite) {
  control::Preset preset = Qp();
  preset.distribution.max_iterations = 1;
  RunOptions o;
  o.duration = 2.0;
  o.stop_on_fall = false;
  Push p;
  p.direction = Eigen::Vector3d::UnitY();
  p.magnitude = 15.0;
  p.start = 1.0;
  p.duration = 0.1;
  o.pushes = {p};
  Runner runner(Dodo(), preset, o);
  int limited = 0;
  runner.Run([&](const Runner& r) {
    ASSERT_TRUE(AppliedControlsFinite(r)) << "t = " << r.state().time;
    if (r.command().distribution.qp_status == qp::Status::kIterationLimit) {
      ++limited;
      EXPECT_EQ(r.command().status, control::ControlStatus::kSolverFailed);
    }
  });
  EXPECT_GT(limited, 0);
  EXPECT_EQ(runner.Summary().solver_failures, limited);
}

// A NaN velocity in the simulation: MuJoCo's own check (in mj_step1) resets the data and
// warns; the controls stay finite, the summary counts the warning, and the run ends at the
// tick of the reset.
TEST(NeverNaN, NaNInTheSimulationIsCaughtAndCounted) {
  RunOptions o;
  o.duration = 1.5;
  o.stop_on_fall = false;
  Runner runner(Dodo(), Qp(), o);
  bool poisoned = false;
  int ticks = 0;
  while (!runner.Finished() && ticks < 5000) {
    if (!poisoned && runner.data()->time > 1.0) {
      runner.mutable_data()->qvel[3] = std::numeric_limits<double>::quiet_NaN();
      poisoned = true;
    }
    runner.Step();
    ++ticks;
    ASSERT_TRUE(AppliedControlsFinite(runner)) << "tick " << ticks;
  }
  EXPECT_TRUE(poisoned);
  EXPECT_GT(runner.Summary().mujoco_warnings, 0);
  // the reset ends the run at once: time went back to 0, nothing after it is the same run
  EXPECT_TRUE(runner.Finished());
  EXPECT_NEAR(runner.Summary().simulation_reset_time, 1.0, 2 * Dodo().info().timestep);
  EXPECT_LE(ticks, 1003);
}

// A push far past anything physical (1e9 N, which the command line refuses as impossible,
// but the library lets through): MuJoCo's check resets the simulation at the push's first
// step; the run stops there, says when, and its controls stay finite.
TEST(NeverNaN, AnUnstableSimulationEndsTheRunAndSaysWhen) {
  RunOptions o;
  o.duration = 3.0;
  Push p;
  p.direction = Eigen::Vector3d::UnitX();
  p.magnitude = 1e9;
  p.start = 0.5;
  p.duration = 0.1;
  o.pushes = {p};
  Runner runner(Dodo(), Qp(), o);
  const RunSummary s = runner.Run();
  EXPECT_TRUE(AppliedControlsFinite(runner));
  // reset within the push's first two steps (one step for the force to act, one to see it)
  EXPECT_GE(s.simulation_reset_time, p.start);
  EXPECT_LE(s.simulation_reset_time, p.start + 2 * Dodo().info().timestep);
  EXPECT_GT(s.mujoco_warnings, 0);
}

}  // namespace
}  // namespace poise::sim
