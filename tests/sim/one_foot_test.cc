// Single support on Dodo: shift the weight, unload and lift a foot, stand on the other for
// 30 s, put it down and shift back; and pushes while on one foot.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "poise/sim/push_limit.h"
#include "poise/sim/runner.h"
#include "support/dodo.h"

namespace poise::sim {
namespace {

using testing::Dodo;
using testing::Qp;

// A plan outside its cone or a torque beyond its limit is a defect, not a tolerance: the
// QP meets its rows to ~1e-9 (its feasibility tolerance), and a clamped torque is counted.
constexpr double kConeTolerance = 1e-9;
// The lifted foot rises by the schedule's 30 mm; the foot hold (kp 400, kd 40, with the
// rate fed forward) tracks it to within a few mm, and a foot that did not lift would stay
// at 0.
constexpr double kLift = 0.03;
constexpr double kLiftTolerance = 0.005;  // m
// The planted foot must not creep: 1 mm over 36 s is a tenth of the push trials' 1 cm slip
// limit (measured: 0.5 mm, the settle phase's own motion).
constexpr double kMaxPlantedSlip = 0.001;  // m

struct OneFootRun {
  RunSummary summary;
  double max_swing_load_excess = 0;  // planned normal force above the schedule's limit, N
  double max_swing_load_step = 0;    // largest tick-to-tick change of it, N
  double max_lifted_measured = 0;    // MuJoCo's normal force on the lifted foot, N
};

OneFootRun StandOnOneFoot(const std::string& foot, double hold) {
  RunOptions options;
  options.one_foot.foot = foot;
  options.one_foot.hold = hold;
  OneFootRun out;
  {
    // the schedule's own length, with its start resolved by the runner
    OneFootStance s = options.one_foot;
    ResolveStart(Dodo().config().settle.duration, &s);
    options.duration = s.End() + 1.0;
  }
  Runner runner(Dodo(), Qp(), options);
  const int swing = foot == "left" ? 1 : 0;
  const OneFootStance& s = runner.options().one_foot;
  double previous = -1;
  out.summary = runner.Run([&](const Runner& r) {
    const control::ContactState& c = r.state().contacts[swing];
    const Eigen::Vector3d n = c.R_WC.col(2);
    const double planned = n.dot(r.command().distribution.wrenches.segment<3>(6 * swing));
    if (std::isfinite(c.max_normal_force)) {
      out.max_swing_load_excess = std::max(out.max_swing_load_excess, planned - c.max_normal_force);
    }
    if (previous >= 0) out.max_swing_load_step = std::max(out.max_swing_load_step, std::abs(planned - previous));
    if (r.command().phase == control::Phase::kBalance) previous = planned;
    // well inside the hold (the foot is up)
    if (r.state().time > s.HoldStart() && r.state().time < s.HoldEnd()) {
      out.max_lifted_measured = std::max(out.max_lifted_measured, r.measured_wrenches()(6 * swing + 2));
    }
  });
  return out;
}

void ExpectStoodOnOneFoot(const OneFootRun& run) {
  const RunSummary& s = run.summary;
  EXPECT_FALSE(s.fell);
  EXPECT_TRUE(s.recovered) << "final COM error " << s.final_com_error;
  EXPECT_NEAR(s.max_lifted_rise, kLift, kLiftTolerance);
  EXPECT_LT(s.max_foot_slip, kMaxPlantedSlip);
  EXPECT_LT(s.max_foot_lift, kMaxPlantedSlip);
  EXPECT_EQ(s.solver_failures, 0);
  EXPECT_EQ(s.saturated_ticks, 0);
  EXPECT_LE(s.max_cone_violation, kConeTolerance);
  // the plan never loads the lifting foot beyond the ramp, and the air carries nothing
  EXPECT_LE(run.max_swing_load_excess, 1e-6);
  EXPECT_EQ(run.max_lifted_measured, 0.0);
  // ramped, not switched: the limit falls by at most m g pi / (2 ramp) dt = 0.12 N per tick
  // (0.5 s ramp); the plan follows it, so a step of 1 N (2.5% of the weight) would be a jump
  EXPECT_LT(run.max_swing_load_step, 1.0);
}

TEST(OneFoot, StandsThirtySecondsOnTheLeftFootAndReturns) {
  ExpectStoodOnOneFoot(StandOnOneFoot("left", 30.0));
}

TEST(OneFoot, StandsThirtySecondsOnTheRightFootAndReturns) {
  ExpectStoodOnOneFoot(StandOnOneFoot("right", 30.0));
}

// Pushes at half of the one-foot polygon's ankle-strategy bound (the floor), in
// four directions and two durations, on each foot.
TEST(OneFoot, RecoversFromHalfTheOneFootBound) {
  for (const std::string foot : {"left", "right"}) {
    OneFootStance stance;
    stance.foot = foot;
    const SettledStance settled = MeasureSettledStance(Dodo(), Qp(), 0.5, stance);
    const Eigen::Vector3d directions[] = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                          Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)};
    for (const Eigen::Vector3d& dir : directions) {
      for (double duration : {0.1, 1.0}) {
        PushTrial trial;
        trial.direction = dir;
        trial.duration = duration;
        trial.one_foot = stance;
        const double bound = settled.ForceBound(dir, duration);
        const TrialOutcome o = RunPushTrial(Dodo(), Qp(), trial, 0.5 * bound, TrialCriteria{});
        EXPECT_TRUE(o.recovered) << foot << " dir " << dir.transpose() << " " << duration
                                 << " s: " << o.failure;
        EXPECT_LE(o.max_cone_violation, kConeTolerance);
        EXPECT_EQ(o.saturated_ticks, 0);
      }
    }
  }
}

// The one-foot support polygon is one sole: its bound is far below the two-foot one
// sideways (the COM sits over the sole's centre, 37.5 mm from its edge, instead of between
// the feet) -- a check that the bound is the one-foot polygon's and not the stance's.
TEST(OneFoot, BoundIsTheOneFootPolygons) {
  OneFootStance stance;
  stance.foot = "left";
  const SettledStance one = MeasureSettledStance(Dodo(), Qp(), 0.5, stance);
  const SettledStance two = MeasureSettledStance(Dodo(), Qp(), 0.5);
  // sole 0.150 x 0.075 m: half width 37.5 mm from the sole centre
  EXPECT_NEAR(one.EdgeDistance(Eigen::Vector2d::UnitY()), 0.0375, 0.005);
  EXPECT_NEAR(one.EdgeDistance(-Eigen::Vector2d::UnitY()), 0.0375, 0.005);
  EXPECT_NEAR(one.EdgeDistance(Eigen::Vector2d::UnitX()), 0.075, 0.005);
  EXPECT_GT(two.EdgeDistance(Eigen::Vector2d::UnitY()), 2 * one.EdgeDistance(Eigen::Vector2d::UnitY()));
}

}  // namespace
}  // namespace poise::sim
