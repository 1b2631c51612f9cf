// The stepping planner's parts (sim/step_planner.h) against their definitions, and qp-step on
// Dodo: a forward push that the ankle strategy cannot stop is stopped by a step.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "poise/sim/push.h"
#include "poise/sim/runner.h"
#include "poise/sim/step_planner.h"
#include "support/dodo.h"

namespace poise::sim {
namespace {

SwingPlan ASwing() {
  SwingPlan p;
  p.start = Eigen::Vector3d(0.01, 0.055, 0.0);
  p.target = Eigen::Vector3d(0.21, 0.10, -0.002);
  p.lift_off = 2.0;
  p.duration = 0.25;
  p.height = 0.03;
  return p;
}

TEST(Swing, StartsAndEndsAtRestWhereItShould) {
  const SwingPlan p = ASwing();
  const SwingPoint a = EvaluateSwing(p, p.lift_off), b = EvaluateSwing(p, p.lift_off + p.duration);
  EXPECT_LT((a.position - p.start).norm(), 1e-12);
  EXPECT_LT((b.position - p.target).norm(), 1e-12);
  EXPECT_LT(a.velocity.norm() + b.velocity.norm(), 1e-12);
  // halfway: half the way (the quintic is symmetric) and the full rise above the line
  const SwingPoint m = EvaluateSwing(p, p.lift_off + 0.5 * p.duration);
  const Eigen::Vector3d line = 0.5 * (p.start + p.target);
  EXPECT_NEAR(m.position.x(), line.x(), 1e-12);
  EXPECT_NEAR(m.position.z() - line.z(), p.height, 1e-12);
}

TEST(Swing, VelocityAndAccelerationAreTheDerivatives) {
  // central differences of a quintic: error ~ h^2 x its third derivative (~1e3 m/s^3 here)
  const SwingPlan p = ASwing();
  const double h = 1e-5;
  for (double s : {0.1, 0.3, 0.5, 0.77, 0.95}) {
    const double t = p.lift_off + s * p.duration;
    const SwingPoint a = EvaluateSwing(p, t - h), m = EvaluateSwing(p, t), b = EvaluateSwing(p, t + h);
    EXPECT_LT((m.velocity - (b.position - a.position) / (2 * h)).norm(), 1e-6) << s;
    EXPECT_LT((m.acceleration - (b.velocity - a.velocity) / (2 * h)).norm(), 1e-4) << s;
  }
}

TEST(CapturePointPrediction, MatchesTheIntegratedPendulum) {
  // x'' = w^2 (x - p) + w^2 a from x0, v0, integrated in 1e-6 s steps (semi-implicit Euler:
  // error ~ dt w^2 x, below 1e-5 m over 0.3 s)
  const double w = 5.0, dt = 0.3;
  const Eigen::Vector2d p(0.08, -0.02), a(0.05, 0.01);
  Eigen::Vector2d x(0.02, 0.0), v(0.4, 0.1);
  const Eigen::Vector2d xi0 = x + v / w;
  const int n = 300000;
  for (int i = 0; i < n; ++i) {
    v += (w * w * (x - p) + w * w * a) * (dt / n);
    x += v * (dt / n);
  }
  EXPECT_LT((PredictCapturePoint(xi0, p, a, w, dt) - (x + v / w)).norm(), 1e-5);
}

TEST(StepTarget, KeepsTheSeparationAndTheReach) {
  const Eigen::Vector2d stance(0.01, -0.055), out = Eigen::Vector2d::UnitY();
  // an aim inside reach and outside the stance leg's side is taken as it is
  EXPECT_LT((StepTarget({0.1, 0.07}, stance, out, 0.11, 0.25) - Eigen::Vector2d(0.1, 0.07)).norm(), 1e-12);
  // an aim towards the stance leg is moved out to the separation
  EXPECT_NEAR(StepTarget({0.1, -0.05}, stance, out, 0.11, 0.25).y(), stance.y() + 0.11, 1e-12);
  // far ahead: pulled back to the reach, keeping the separation
  const Eigen::Vector2d far = StepTarget({0.9, 0.2}, stance, out, 0.11, 0.25);
  EXPECT_NEAR((far - stance).norm(), 0.25, 1e-12);
  EXPECT_GE((far - stance).dot(out), 0.11 - 1e-12);
}

TEST(SwingFoot, TheTrailingOneForwardAndTheOuterOneSideways) {
  const Eigen::Vector2d left(0.01, 0.055), right(0.01, -0.055), y = Eigen::Vector2d::UnitY();
  // after a left step forward, the capture point ahead: the right foot trails
  EXPECT_EQ(ChooseSwingFoot({0.2, 0.09}, right, y, 0.034, {0.3, 0.05}), 1);
  // beyond the right foot's outer side: the right foot
  EXPECT_EQ(ChooseSwingFoot(left, right, y, 0.034, {0.0, -0.1}), 1);
  // beyond the left's: the left
  EXPECT_EQ(ChooseSwingFoot(left, right, y, 0.034, {0.05, 0.1}), 0);
}

TEST(Polygon, DistanceOutsideASquare) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // ccw
  EXPECT_NEAR(DistanceOutside(square, {0.5, 0.5}), -0.5, 1e-12);
  EXPECT_NEAR(DistanceOutside(square, {1.3, 0.5}), 0.3, 1e-12);
  EXPECT_NEAR(DistanceOutside(square, {0.5, -0.2}), 0.2, 1e-12);
}

// 25 N forward for 0.1 s at the COM: 1.1x the ankle-strategy bound on Dodo (22.3 N), which
// qp does not survive (its capacity is 23.3 N); qp-step steps, and stands within 2 steps,
// no leg through the other, the planted feet sliding less than the 1 cm of the recovery
// criterion.
TEST(QpStep, AStepStopsAPushTheAnkleStrategyCannot) {
  RunOptions options;
  options.duration = 5.0;
  options.pushes = {ParsePush("force,dir=x,mag=25,start=2,dur=0.1")};
  const RunSummary flat = Runner(testing::Dodo(), testing::Qp(), options).Run();
  EXPECT_TRUE(flat.fell);
  const RunSummary step =
      Runner(testing::Dodo(), FindPreset(testing::Dodo(), "qp-step"), options).Run();
  EXPECT_FALSE(step.fell);
  EXPECT_TRUE(step.recovered);
  ASSERT_GE(step.steps.size(), 1u);
  EXPECT_LE(step.steps.size(), 2u);
  EXPECT_GT(step.steps[0].touchdown, step.steps[0].lift_off);
  EXPECT_GT(step.steps[0].landed.x() - step.steps[0].start.x(), 0.05);  // forward
  EXPECT_EQ(step.leg_contact_ticks, 0);
  EXPECT_LT(step.max_foot_slip, 0.01);
}

}  // namespace
}  // namespace poise::sim
