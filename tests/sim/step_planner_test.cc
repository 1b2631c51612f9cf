// The stepping planner's parts (sim/step_planner.h) against their definitions, and qp-step on
// Dodo: a forward push that the ankle strategy cannot stop is stopped by a step.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "poise/control/stepping.h"
#include "poise/math/push_bounds.h"
#include "poise/math/support_polygon.h"
#include "poise/sim/push.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/runner.h"
#include "poise/sim/step_planner.h"
#include "support/dodo.h"
#include "support/straight_dodo.h"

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

// A swing's time: the quintic's peak horizontal acceleration (10 / sqrt(3) d / T^2, found
// here by sampling the swing) stays at that of a full-reach step in the nominal time, so a
// step over a quarter of the reach takes half the time, only down to kMinSwingShare of it.
TEST(SwingTime, ShortStepsAreQuickWithTheFullReachsPeakAcceleration) {
  const double reach = 0.32, nominal = 0.25;
  auto peak = [](double travel, double duration) {
    SwingPlan p;
    p.target = Eigen::Vector3d(travel, 0, 0);
    p.duration = duration;
    double a = 0;
    for (int k = 0; k <= 1000; ++k) {
      a = std::max(a, std::abs(EvaluateSwing(p, duration * k / 1000.0).acceleration.x()));
    }
    return a;
  };
  EXPECT_DOUBLE_EQ(SwingTime(reach, reach, nominal), nominal);
  EXPECT_DOUBLE_EQ(SwingTime(2 * reach, reach, nominal), nominal);  // never slower
  const double full = peak(reach, nominal);
  for (double share : {0.6, 0.8, 0.95}) {
    const double t = SwingTime(share * reach, reach, nominal);
    EXPECT_NEAR(t, nominal * std::sqrt(share), 1e-12) << share;
    // (sampled to 1/1000 of the swing: the peak's estimate is within 1e-5 of it)
    EXPECT_NEAR(peak(share * reach, t) / full, 1.0, 1e-4) << share;
  }
  EXPECT_DOUBLE_EQ(SwingTime(0.25 * reach, reach, nominal), kMinSwingShare * nominal);
  EXPECT_DOUBLE_EQ(SwingTime(0.0, reach, nominal), kMinSwingShare * nominal);
}

// At rest each leg is kept no more stretched than on a full planned step: the hip as high
// as that length allows over a foot out to the side, never above the standing height and
// never below the crouch.
TEST(RestDrop, TheHipComesDownOnlyAsFarAsTheLegNeeds) {
  control::LegGeometry leg;
  leg.length = 0.39;
  leg.hip_height = 0.36;
  const double reach = 0.32, crouch = 0.03;
  const double length = PlannedLegLength(leg, reach, crouch);
  EXPECT_NEAR(length, std::hypot(0.16, 0.33), 1e-15);
  // under the hip: no drop (the planned length is longer than the standing hip height)
  EXPECT_EQ(RestDrop(leg.hip_height, length, 0.0, crouch), 0.0);
  // out to the side: the hip at the height where the leg has exactly the planned length
  const double span = 0.14;
  const double drop = RestDrop(leg.hip_height, length, span, crouch);
  EXPECT_GT(drop, 0.0);
  EXPECT_NEAR(std::hypot(span, leg.hip_height - drop), length, 1e-12);
  // farther out than the crouch can serve, or out of reach: the crouch
  EXPECT_EQ(RestDrop(leg.hip_height, length, 0.2, crouch), crouch);
  EXPECT_EQ(RestDrop(leg.hip_height, length, length, crouch), crouch);
  EXPECT_EQ(RestDrop(leg.hip_height, length, 2 * length, crouch), crouch);
}

// The closing step's aim along its line: where the gap closes, to the bisection's
// resolution (room / 2^kAimBisections, never short of it); and when it never closes, the
// shortest aim that is within kAimGainTolerance of the least gap, not the line's end.
TEST(AimDistance, WhereTheGapClosesOrTheShortestThatGainsMost) {
  const double room = 0.2;
  const double resolution = room / (1 << kAimBisections);
  const double d = AimDistance([](double x) { return 0.05 - x; }, room);
  EXPECT_GE(d, 0.05);
  EXPECT_LE(d, 0.05 + resolution);
  // a gap no step along the line shrinks (a capture point beyond the stance sole's side)
  EXPECT_EQ(AimDistance([](double) { return 0.03; }, room), 0.0);
  // one that shrinks by 5 cm up to half the line and no more: half the line, not its end
  EXPECT_NEAR(AimDistance([](double x) { return 0.1 - 0.5 * std::min(x, 0.1); }, room), 0.1,
              1e-12);
  // a gain below the tolerance is not worth the longer step
  EXPECT_EQ(AimDistance([](double x) { return 0.03 - 0.004 * x; }, room), 0.0);
}

// The crouch's follower: from rest to rest on the goal, never accelerating harder than asked,
// never past the goal, and about as quick as the continuous bang-bang profile 2 sqrt(d / a)
// (a tick's lag at the switch and one at the end: within 3 ticks); going back up, never
// faster than its speed cap.
TEST(SmoothFollower, GoesToRestOnTheGoalWithinItsAccelerationAndSpeed) {
  const double dt = 0.002, a = 0.2 * 9.81, d = 0.03;
  SmoothFollower f;
  double t = 0, lowest = 0;
  while ((f.value != -d || f.speed != 0) && t < 1.0) {
    f.Step(-d, dt, a, std::numeric_limits<double>::infinity());
    t += dt;
    EXPECT_LE(std::abs(f.acceleration), a) << t;
    lowest = std::min(lowest, f.value);
  }
  EXPECT_EQ(f.value, -d);
  EXPECT_EQ(f.speed, 0.0);
  EXPECT_GE(lowest, -d);  // no overshoot
  EXPECT_NEAR(t, 2 * std::sqrt(d / a), 3 * dt);
  const double cap = d / 0.5;
  double fastest = 0;
  for (int k = 0; k < 2000 && f.value != 0; ++k) {
    f.Step(0, dt, a, cap);
    fastest = std::max(fastest, f.speed);
    EXPECT_LE(f.value, 0.0);
  }
  EXPECT_EQ(f.value, 0.0);
  EXPECT_LE(fastest, cap + a * dt);  // one tick of acceleration at most past the cap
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

TEST(SwingFoot, TheOneOnTheCapturePointsSideWhenItIsMostlySideways) {
  const Eigen::Vector2d left(0.01, 0.055), right(0.01, -0.055), y = Eigen::Vector2d::UnitY();
  // inside the feet's outer edges, 4 cm to the left and 1 cm ahead: the left foot (the
  // trailing one along xi's direction would be the right foot, which would cross over)
  EXPECT_EQ(ChooseSwingFoot(left, right, y, 0.034, {0.02, 0.04}), 0);
  // 4 cm ahead and 1 cm to the left: a forward step of the foot farther behind along xi's
  // direction: with the feet level the right one, which leaves the stance on xi's side
  EXPECT_EQ(ChooseSwingFoot(left, right, y, 0.034, {0.05, 0.01}), 1);
  // the left foot 4 cm behind the right: the left one
  EXPECT_EQ(ChooseSwingFoot({-0.03, 0.055}, right, y, 0.034, {0.05, 0.01}), 0);
}

// Dodo's leg (robot check): 0.436 m from the hip pitch to the sole, the hip 0.417 m up.
TEST(StepReach, GrowsAsTheHipsComeDown) {
  const control::LegGeometry leg{0.436, 0.417};
  EXPECT_NEAR(control::StepReach(leg, 0.0), 2 * std::sqrt(0.436 * 0.436 - 0.417 * 0.417), 1e-12);
  EXPECT_NEAR(control::StepReach(leg, 0.0), 0.2547, 1e-4);
  // 3 cm lower (qp-step's crouch on Dodo): 0.404 m
  EXPECT_NEAR(control::StepReach(leg, 0.03), 2 * std::sqrt(0.436 * 0.436 - 0.387 * 0.387), 1e-12);
  EXPECT_GT(control::StepReach(leg, 0.03), 1.5 * control::StepReach(leg, 0.0));
  // a straight leg at the standing height (Talos' keyframe) reaches only once crouched
  const control::LegGeometry straight{0.811, 0.811};
  EXPECT_EQ(control::StepReach(straight, 0.0), 0.0);
  EXPECT_NEAR(control::StepReach(straight, 0.075), 2 * std::sqrt(0.811 * 0.811 - 0.736 * 0.736), 1e-12);
  // hips above the leg's length: no reach, not a NaN
  EXPECT_EQ(control::StepReach({0.4, 0.5}, 0.0), 0.0);
}

TEST(Polygon, NearestPointOfASquare) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // ccw
  EXPECT_TRUE(math::NearestPointInPolygon(square, {0.3, 0.6}).isApprox(Eigen::Vector2d(0.3, 0.6)));
  EXPECT_TRUE(math::NearestPointInPolygon(square, {1.5, 0.6}).isApprox(Eigen::Vector2d(1.0, 0.6)));
  EXPECT_TRUE(math::NearestPointInPolygon(square, {-1, -2}).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(math::NearestPointInPolygon(square, {0.5, 1.25}).isApprox(Eigen::Vector2d(0.5, 1.0)));
  // a segment, and nothing
  const std::vector<Eigen::Vector2d> segment = {{0, 0}, {2, 0}};
  EXPECT_TRUE(math::NearestPointInPolygon(segment, {1, 1}).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(math::NearestPointInPolygon({}, {3, 4}).isApprox(Eigen::Vector2d(3, 4)));
}

// Two 0.15 x 0.075 m soles 0.11 m apart side by side.
void SideBySide(SoleRect* left, SoleRect* right) {
  left->centre = {0.0, 0.055};
  right->centre = {0.0, -0.055};
  for (SoleRect* s : {left, right}) {
    s->half_length = 0.075;
    s->half_width = 0.0375;
  }
}

// Side by side, a reach of 0.25 m between the sole centres.
TEST(StepEdgeGain, TheReachLeftBesideTheStandingSeparation) {
  SoleRect left, right;
  SideBySide(&left, &right);
  // forward: a foot stays 0.11 m beside the other, so it lands sqrt(0.25^2 - 0.11^2) ahead
  EXPECT_NEAR(StepEdgeGain(left, right, 0.25, {1, 0}), std::sqrt(0.25 * 0.25 - 0.11 * 0.11), 1e-12);
  EXPECT_NEAR(StepEdgeGain(left, right, 0.25, {-1, 0}), std::sqrt(0.25 * 0.25 - 0.11 * 0.11), 1e-12);
  // sideways: the whole reach out from the stance foot, less the 0.11 m it already stood out
  EXPECT_NEAR(StepEdgeGain(left, right, 0.25, {0, 1}), 0.25 - 0.11, 1e-12);
  // a reach shorter than the separation: no step moves the edge
  EXPECT_NEAR(StepEdgeGain(left, right, 0.05, {1, 0}), 0.0, 1e-12);
}

// The same soles: which foot's step gains how much, and what the staying sole alone lacks.
TEST(SwingEdgeGain, EachFootsStepAndTheLeverItsStanceLoses) {
  SoleRect left, right;
  SideBySide(&left, &right);
  // forward either foot gains as much, and either sole reaches the front edge alone
  const double ahead = std::sqrt(0.25 * 0.25 - 0.11 * 0.11);
  EXPECT_NEAR(SwingEdgeGain(right, left, 0.25, {1, 0}), ahead, 1e-12);
  EXPECT_NEAR(SwingEdgeGain(left, right, 0.25, {1, 0}), ahead, 1e-12);
  EXPECT_NEAR(StanceEdgeLoss(right, left, {1, 0}), 0.0, 1e-12);
  EXPECT_NEAR(StanceEdgeLoss(left, right, {1, 0}), 0.0, 1e-12);
  // to the left: the left foot steps out (the right one may not cross), and the right sole
  // alone lacks the 0.11 m the left one stood out; the left sole alone lacks nothing
  EXPECT_NEAR(SwingEdgeGain(right, left, 0.25, {0, 1}), 0.25 - 0.11, 1e-12);
  EXPECT_NEAR(SwingEdgeGain(left, right, 0.25, {0, 1}), 0.0, 1e-12);
  EXPECT_NEAR(StanceEdgeLoss(right, left, {0, 1}), 0.11, 1e-12);
  EXPECT_NEAR(StanceEdgeLoss(left, right, {0, 1}), 0.0, 1e-12);
  // back and to the left (135 deg): the left foot steps along it at the whole reach, less
  // the 0.11 m sin 45 it stood ahead along it; the right one back beside the left
  const Eigen::Vector2d u = Eigen::Vector2d(-1, 1).normalized();
  const double k = std::sqrt(0.5);
  EXPECT_NEAR(SwingEdgeGain(right, left, 0.25, u), 0.25 - 0.11 * k, 1e-12);
  EXPECT_NEAR(SwingEdgeGain(left, right, 0.25, u), (ahead - 0.11) * k, 1e-12);
  EXPECT_NEAR(StanceEdgeLoss(right, left, u), 0.11 * k, 1e-12);
  EXPECT_NEAR(StanceEdgeLoss(left, right, u), 0.0, 1e-12);
  // StepEdgeGain is the larger of the two feet's
  EXPECT_NEAR(StepEdgeGain(left, right, 0.25, u), 0.25 - 0.11 * k, 1e-12);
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
  EXPECT_EQ(step.swing_scuff_ticks, 0);
  EXPECT_LT(step.max_foot_slip, 0.01);
}

// The scuff count sees a swing that does not clear the ground: the same push with the swing's
// rise cut from 3 cm to 0.2 mm (the sole drags through the middle of the swing).
TEST(QpStep, ASwingThatHardlyRisesScuffs) {
  RunOptions options;
  options.duration = 3.0;
  options.pushes = {ParsePush("force,dir=x,mag=25,start=2,dur=0.1")};
  control::Preset low = FindPreset(testing::Dodo(), "qp-step");
  low.stepping->step_height = 0.0002;
  const RunSummary s = Runner(testing::Dodo(), low, options).Run();
  ASSERT_GE(s.steps.size(), 1u);
  EXPECT_GT(s.swing_scuff_ticks, 0);  // 16 measured
}

// A push the ankles take (back and to the left, 0.02 s at 100 N: qp's capacity there is
// 105 N) moves the COM for half a second with no step; the COM target's height stays the
// standing one (the rest height's leg spans are taken from where the COM comes to rest, not
// from where the push has moved it: from there the far leg stretched, the target came down
// 3.6 mm at 100 N and 7 mm at 104 N while the capture point sat at the polygon's edge, and
// it fell at 104 N, which qp survives).
TEST(QpStep, APushTheAnklesTakeLeavesTheComTargetsHeight) {
  RunOptions options;
  options.duration = 4.0;
  options.pushes = {ParsePush("force,dir=112.5deg,mag=100,start=2,dur=0.02")};
  const mujoco::Robot& robot = testing::Dodo();
  Runner runner(robot, FindPreset(robot, "qp-step"), options);
  double lowest = 0;
  const RunSummary s = runner.Run([&](const Runner& r) {
    if (!r.controller().balancing()) return;
    lowest = std::min(lowest, r.controller().com_target().z() - r.controller().targets().p_WCom.z());
  });
  EXPECT_FALSE(s.fell);
  EXPECT_TRUE(s.recovered);
  EXPECT_TRUE(s.steps.empty());
  EXPECT_GT(lowest, -1e-9);
}

// Once the steps have landed the COM target moves on from where the COM could come to rest
// to over the feet's midpoint: its horizontal offset's speed and acceleration, fed forward,
// stay within kComRelaxSpeedShare sqrt(g h) and kComRelaxAccelShare g (a tick's rounding
// over), and 5 s on it is over the midpoint (to 1 mm, a few ticks of the follower's last
// creep) and at rest.
TEST(QpStep, TheComTargetMovesOnToTheFeetsMidpointWithinItsBounds) {
  RunOptions options;
  options.duration = 7.0;
  options.pushes = {ParsePush("force,dir=x,mag=30,start=2,dur=0.1")};
  const mujoco::Robot& robot = testing::Dodo();
  Runner runner(robot, FindPreset(robot, "qp-step"), options);
  const double g = robot.scale().gravity, h = robot.scale().com_height;
  double top_speed = 0, top_accel = 0;
  Eigen::Vector2d mid0 = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const RunSummary s = runner.Run([&](const Runner& r) {
    const auto& c = r.state().contacts;
    if (r.controller().balancing() && std::isnan(mid0.x())) {
      mid0 = 0.5 * (c[0].p_WC.head<2>() + c[1].p_WC.head<2>());
    }
    const Eigen::Vector3d& v = r.controller().com_offset_velocity();
    const Eigen::Vector3d& a = r.controller().com_offset_acceleration();
    top_speed = std::max({top_speed, std::abs(v.x()), std::abs(v.y())});
    top_accel = std::max({top_accel, std::abs(a.x()), std::abs(a.y())});
  });
  ASSERT_FALSE(s.fell);
  ASSERT_GE(s.steps.size(), 1u);
  EXPECT_GT(top_speed, 0.5 * kComRelaxSpeedShare * std::sqrt(g * h));  // it did move
  EXPECT_LE(top_speed, kComRelaxSpeedShare * std::sqrt(g * h) * (1 + 1e-9));
  EXPECT_LE(top_accel, kComRelaxAccelShare * g * (1 + 1e-9));
  // the captured target moved as the feet's midpoint moved
  const control::RobotState& st = runner.state();
  const Eigen::Vector2d mid = 0.5 * (st.contacts[0].p_WC.head<2>() + st.contacts[1].p_WC.head<2>());
  const Eigen::Vector2d want = runner.controller().targets().p_WCom.head<2>() + (mid - mid0);
  EXPECT_LT((runner.controller().com_target().head<2>() - want).norm(), 1e-3);
  EXPECT_LT(st.v_WCom.head<2>().norm(), 0.02);
}

// The floor on Dodo: 0.1 s pushes at 1.4x the ankle-strategy bound forward and
// backward are survived by the push trial's own criteria (no fall, planted feet sliding at
// most 1 cm, back within bounds 3 s after the push); qp does not survive them. Measured
// capacities: 1.56x forward, 1.83x backward (docs/stepping.md), so 1.4x leaves 10% and 30%.
TEST(QpStep, SurvivesOnePointFourTimesTheAnkleBoundForwardAndBackward) {
  const mujoco::Robot& robot = testing::Dodo();
  const control::Preset step = FindPreset(robot, "qp-step");
  const SettledStance stance = MeasureSettledStance(robot, step, TrialCriteria{}.quiet, {});
  for (const double sign : {1.0, -1.0}) {
    PushTrial trial;
    trial.direction = Eigen::Vector3d(sign, 0, 0);
    trial.duration = 0.1;
    const double bound = stance.ForceBound(trial.direction, trial.duration);
    const TrialOutcome flat = RunPushTrial(robot, testing::Qp(), trial, 1.4 * bound, TrialCriteria{});
    EXPECT_FALSE(flat.recovered) << sign;
    const TrialOutcome stepped = RunPushTrial(robot, step, trial, 1.4 * bound, TrialCriteria{});
    EXPECT_TRUE(stepped.recovered) << sign << ": " << stepped.failure;
  }
}

// A robot whose keyframe stands on straight legs (singular: mujoco/leg_bend.h) is bent before
// it balances, and steps as a bent one does: Dodo with its knees at their stops recovers from
// a 0.1 s push at 1.4x its ankle bound forward (measured: 1.54x; 1.04x without the bend,
// when neither the hips nor a lifted foot could move vertically).
TEST(QpStep, AStraightLeggedKeyframeStillSteps) {
  const mujoco::Robot robot(config::LoadRobotConfig(testing::StraightLeggedDodoConfig()));
  ASSERT_GT(robot.leg_bend().drop, 0.0);
  const control::Preset step = FindPreset(robot, "qp-step");
  const SettledStance stance = MeasureSettledStance(robot, step, TrialCriteria{}.quiet, {});
  PushTrial trial;
  trial.direction = Eigen::Vector3d::UnitX();
  trial.duration = 0.1;
  const double bound = stance.ForceBound(trial.direction, trial.duration);
  const TrialOutcome stepped = RunPushTrial(robot, step, trial, 1.4 * bound, TrialCriteria{});
  EXPECT_TRUE(stepped.recovered) << stepped.failure;
}

// The stepping bound as push-limit reports it, and its honesty: forward, Dodo recovers from
// at least 80% of the one-step bound (the floor; 91% measured), and a push at 1.5x
// that bound is not survived (if it were, the bound would be no bound).
TEST(QpStep, TheOneStepBoundIsReachedAndNotBeatenByHalf) {
  const mujoco::Robot& robot = testing::Dodo();
  const control::Preset step = FindPreset(robot, "qp-step");
  PushTrial trial;
  trial.duration = 0.1;
  const PushLimitResult r = MeasurePushLimit(robot, step, trial, PushLimitOptions{});
  ASSERT_TRUE(r.stepping);
  ASSERT_GT(r.step_bound, r.bound);
  EXPECT_GE(r.steps, 1);
  EXPECT_LE(r.steps, 2);
  // the touchdown after the push's onset: trigger, unload 0.02 s and swing 0.25 s at least
  EXPECT_GT(r.touchdown, 0.27);
  EXPECT_LT(r.touchdown, 0.5);
  EXPECT_NEAR(r.step_reach, PlannedStepReach(*step.stepping, robot.leg(), robot.scale().com_height), 1e-12);
  // Dodo: 80% of 0.404 m (its hips 3 cm low), more than the 0.256 m straight at standing height
  EXPECT_NEAR(r.step_reach, 0.8 * 0.404, 0.002);
  // forward the feet stand side by side: either sole alone reaches the front edge
  EXPECT_LT(r.stance_edge_loss, 1e-3);
  EXPECT_GT(r.lift_off, 0.0);
  EXPECT_LT(r.lift_off, r.touchdown);
  EXPECT_FALSE(r.bound_swing_foot.empty());
  EXPECT_GE(r.capacity, 0.8 * r.step_bound);
  EXPECT_FALSE(RunPushTrial(robot, step, trial, 1.5 * r.step_bound, TrialCriteria{}).recovered);
}

// Back and to the left (135 deg) the left foot's step would move the polygon's edge farther
// (0.245 m against 0.137 m for the right foot's), but leaves the right sole, 0.078 m short of
// the edge along the push, to hold the centre of pressure in the swing: the bound is the
// right foot's step, below what the left one's gain would give with the double-support
// lever held throughout, and above the ankle bound. Dodo recovers from at least 80% of it
// (86% measured) and not from 1.5 times it.
TEST(QpStep, TheOneStepBoundOnADiagonalHoldsTheStanceSoleAlone) {
  const mujoco::Robot& robot = testing::Dodo();
  const control::Preset step = FindPreset(robot, "qp-step");
  PushTrial trial;
  trial.duration = 0.1;
  trial.direction = Eigen::Vector3d(-1, 1, 0).normalized();
  const PushLimitResult r = MeasurePushLimit(robot, step, trial, PushLimitOptions{});
  ASSERT_GT(r.touchdown, 0.0);
  EXPECT_EQ(r.bound_swing_foot, "right");
  EXPECT_NEAR(r.stance_edge_loss, 0.0, 1e-3);
  EXPECT_NEAR(r.step_edge_gain, 0.137, 0.005);
  // the left foot's gain with the lever of both soles held through the swing
  const Eigen::Vector2d u = trial.direction.head<2>();
  const auto& c = r.stance.statics->state.contacts;
  const auto& info = r.stance.statics->info.contacts;
  const double left_gain = SwingEdgeGain(SoleRectOf(c[1], info[1].sole), SoleRectOf(c[0], info[0].sole),
                                         r.step_reach, u);
  EXPECT_NEAR(left_gain, 0.245, 0.005);
  const double lever = r.bound * (1 - std::exp(-math::PendulumFrequency(r.stance.geometry) * 0.1)) /
                       (r.stance.geometry.mass * std::pow(math::PendulumFrequency(r.stance.geometry), 2));
  const double optimistic =
      math::StepStrategyForceBound(r.stance.geometry, lever, left_gain, r.touchdown, trial.duration);
  EXPECT_LT(r.step_bound, 0.9 * optimistic);
  EXPECT_GT(r.step_bound, r.bound);
  EXPECT_GE(r.capacity, 0.8 * r.step_bound);
  EXPECT_FALSE(RunPushTrial(robot, step, trial, 1.5 * r.step_bound, TrialCriteria{}).recovered);
}

}  // namespace
}  // namespace poise::sim
