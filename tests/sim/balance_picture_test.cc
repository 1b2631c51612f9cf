// The numbers a balance picture shows (COM, support polygon, centres of pressure, capture
// point) and the runner's hooks for an interactive viewer (perturbation, live pushes,
// live preset switch).

#include <gtest/gtest.h>

#include <cmath>

#include "poise/math/support_polygon.h"
#include "poise/config/robot_config.h"
#include "poise/sim/balance_picture.h"
#include "poise/sim/push.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "support/dodo.h"

namespace poise::sim {
namespace {

// an exact closed form evaluated in doubles
constexpr double kExact = 1e-12;
// quiet stance: the controller holds the COM to < 0.5 mm (README, QuietStance); 1 mm
constexpr double kQuietComError = 1e-3;
// the summed measured normal force equals m g to < 1e-4 N in quiet stance (Stance tests);
// 1e-2 N leaves room for the settling that is still going on at 1.5 s
constexpr double kWeight = 1e-2;

Runner QuietRunner(double seconds) {
  RunOptions o;
  o.duration = 10;
  Runner r(testing::Dodo(), testing::Qp(), o);
  while (r.data()->time < seconds) r.Step();
  return r;
}

TEST(CapturePoint, ClosedForm) {
  // w = sqrt(9.81 / 0.4); xi = x + v / w
  const Eigen::Vector2d xi = CapturePoint({0.1, -0.2}, {0.3, 0.6}, 0.4, 9.81);
  const double w = std::sqrt(9.81 / 0.4);
  EXPECT_NEAR(xi.x(), 0.1 + 0.3 / w, kExact);
  EXPECT_NEAR(xi.y(), -0.2 + 0.6 / w, kExact);
  // at rest it is the COM projection
  EXPECT_LT((CapturePoint({0.1, 0.2}, {0, 0}, 0.4, 9.81) - Eigen::Vector2d(0.1, 0.2)).norm(),
            kExact);
}

TEST(BalancePicture, QuietStance) {
  const Runner r = QuietRunner(1.5);
  const BalancePicture pic = DescribeBalance(r);
  // both feet touch; the polygon is the hull of 8 sole corners of two parallel soles: 4-8
  // vertices, and its area is at least the two soles' (two rectangles side by side)
  ASSERT_EQ(pic.feet.size(), 2u);
  ASSERT_GE(pic.support_polygon.size(), 4u);
  ASSERT_LE(pic.support_polygon.size(), 8u);
  double area = 0;
  for (size_t i = 0; i < pic.support_polygon.size(); ++i) {
    const Eigen::Vector2d& a = pic.support_polygon[i];
    const Eigen::Vector2d& b = pic.support_polygon[(i + 1) % pic.support_polygon.size()];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  const math::SoleLimits& sole = testing::Dodo().info().contacts[0].sole;
  EXPECT_GT(area, 2 * 4 * sole.half_length * sole.half_width);
  // the COM projection is inside the polygon, on the ground, with the COM above it
  const Eigen::Vector2d com_xy = pic.p_WCom.head<2>();
  EXPECT_GT(math::DistanceToEdge(pic.support_polygon, com_xy, Eigen::Vector2d::UnitX()), 0);
  EXPECT_NEAR(pic.p_WComGround.z(), pic.ground_z, kExact);
  EXPECT_GT(pic.p_WCom.z() - pic.ground_z, 0.3);  // Dodo's COM is 0.378 m up
  EXPECT_LT(pic.com_error.norm(), kQuietComError);
  // each foot's CoP lies on its sole; the measured forces carry the weight
  double fz = 0;
  for (const FootPicture& f : pic.feet) {
    ASSERT_TRUE(f.in_contact);
    ASSERT_TRUE(f.has_cop);
    EXPECT_LE(std::abs(f.p_WCop.x() - f.p_WC.x()), sole.half_length);
    EXPECT_LE(std::abs(f.p_WCop.y() - f.p_WC.y()), sole.half_width);
    EXPECT_NEAR(f.p_WCop.z(), f.p_WC.z(), 1e-3);  // the soles are level to < 1 mm
    fz += f.f_measured_W.z();
    EXPECT_GT(f.f_planned_W.z(), 0);
  }
  const control::RobotInfo& info = testing::Dodo().info();
  EXPECT_NEAR(fz, info.mass * info.gravity, kWeight);
  // qp feeds the capture point back; at rest it sits under the COM (v < 1 mm/s: 0.2 mm)
  ASSERT_TRUE(pic.has_capture_point);
  EXPECT_LT((pic.p_WCapture.head<2>() - com_xy).norm(), 2e-4);
}

TEST(BalancePicture, NoCapturePointWithoutTheLaw) {
  RunOptions o;
  Runner r(testing::Dodo(), sim::FindPreset(testing::Dodo(), "report-pinv"), o);
  for (int i = 0; i < 100; ++i) r.Step();
  EXPECT_FALSE(DescribeBalance(r).has_capture_point);
}

// COM displacement (m) after 0.3 s of a horizontal force at the torso, from rest
double ComShiftUnder(const Eigen::Vector3d& force) {
  Runner r = QuietRunner(1.5);
  const Eigen::Vector3d before = DescribeBalance(r).p_WCom;
  const int torso = r.robot().base_body();
  r.SetPerturbation(torso, force, Eigen::Vector3d::Zero());
  while (r.data()->time < 1.8) r.Step();
  return (DescribeBalance(r).p_WCom - before).dot(force.normalized());
}

TEST(RunnerHooks, PerturbationMovesTheRobot) {
  // 8 N along +y (a third of the 0.1 s bound, but sustained, near its 9.7 N sustained
  // bound): the COM leans with it by millimetres; without it, it stays within 1 mm
  EXPECT_GT(ComShiftUnder(Eigen::Vector3d(0, 8, 0)), 2e-3);
  EXPECT_LT(std::abs(ComShiftUnder(Eigen::Vector3d(0, 1e-9, 0))), kQuietComError);
  Runner r = QuietRunner(0.01);
  EXPECT_THROW(r.SetPerturbation(-1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(r.SetPerturbation(r.model()->nbody, Eigen::Vector3d::Zero(),
                                 Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

TEST(RunnerHooks, AddedPushActsAndResetDropsIt) {
  Runner r = QuietRunner(1.5);
  Push p;
  p.direction = Eigen::Vector3d::UnitX();
  p.magnitude = 10;
  p.start = r.data()->time;
  p.duration = 0.1;
  r.AddPush(p);
  r.Step();
  EXPECT_NEAR(r.push_force().x(), 10.0, kExact);
  EXPECT_EQ(r.options().pushes.size(), 1u);
  r.Reset();
  EXPECT_TRUE(r.options().pushes.empty());
  Push bad = p;
  bad.body = "wing";
  EXPECT_THROW(r.AddPush(bad), std::invalid_argument);
}

TEST(RunnerHooks, PresetSwitchedLiveKeepsStanding) {
  Runner r = QuietRunner(1.5);
  r.controller().SetPreset(sim::FindPreset(testing::Dodo(), "report-pinv"));
  while (r.data()->time < 3.0) r.Step();
  EXPECT_EQ(r.controller().preset().name, "report-pinv");
  EXPECT_FALSE(r.metrics().fell());
  // report-pinv holds quiet stance to 5.3 mm (README); 1 cm
  EXPECT_LT(DescribeBalance(r).com_error.norm(), 1e-2);
}

// qp-step pushed 30 N forward for 0.1 s at 0.7 s (beyond qp's 23.3 N, within qp-step's 0.1 s
// capacity: docs/stepping.md), until dur s
Runner PushedRunner(const std::string& preset, double duration) {
  RunOptions o;
  o.duration = duration;
  o.pushes = {ParsePush("force,dir=x,mag=30,start=0.7,dur=0.1")};
  return Runner(testing::Dodo(), FindPreset(testing::Dodo(), preset), o);
}

// The picture reads the swing foot from the same mjData the scheduler's state came from
// (no faults, no sensor noise) in the tick it lifts off: the same numbers, to rounding.
constexpr double kSameSite = 1e-9;
// The target is aimed within the step reach of the stance contact of the tick it was last
// aimed (the first 70% of the swing); the planted stance foot then still moves a little as
// it takes the whole load: 0.4 mm on this run. 1 mm.
constexpr double kStanceDrift = 1e-3;

TEST(BalancePicture, StepPlanWhileAFootSwings) {
  Runner r = PushedRunner("qp-step", 3);
  const StepPicture quiet = DescribeBalance(r).step;
  EXPECT_TRUE(quiet.stepping);
  EXPECT_FALSE(quiet.in_air);
  EXPECT_EQ(quiet.steps, 0);
  int swing_ticks = 0, halfway_checks = 0;
  bool was_in_air = false;
  Eigen::Vector3d p_WLiftOff = Eigen::Vector3d::Zero();
  BalancePicture pic;
  while (!r.Finished()) {
    r.Step();
    pic = DescribeBalance(r);
    const StepPicture& step = pic.step;
    if (!step.in_air) {
      was_in_air = false;
      continue;
    }
    ++swing_ticks;
    ASSERT_GE(step.swing_foot, 0);
    ASSERT_LE(step.swing_foot, 1);
    const size_t sw = static_cast<size_t>(step.swing_foot), st = 1 - sw;
    if (!was_in_air) p_WLiftOff = pic.feet[sw].p_WC;  // the tick it lifts off
    was_in_air = true;
    // the path: from the lift-off point to the target, kSwingPathPoints of it
    ASSERT_EQ(step.path.size(), static_cast<size_t>(kSwingPathPoints));
    EXPECT_LT((step.path.front() - p_WLiftOff).norm(), kSameSite) << r.data()->time;
    EXPECT_LT((step.path.back().head<2>() - step.target.p_WC.head<2>()).norm(), kExact);
    // the target: a sole of the swing foot's size on the ground, within the stance foot's
    // step reach, the disc centred on that foot
    const math::SoleLimits& sole = testing::Dodo().info().contacts[sw].sole;
    EXPECT_EQ(step.target.half_length, sole.half_length);
    EXPECT_EQ(step.target.half_width, sole.half_width);
    EXPECT_NEAR(step.target.p_WC.z(), pic.ground_z, kExact);
    EXPECT_EQ(step.reach, r.scheduler().step_reach());
    EXPECT_GT(step.reach, 0.2);  // Dodo's crouched reach x 0.8: 0.32 m (robot check)
    EXPECT_LT((step.p_WReachCentre.head<2>() - pic.feet[st].p_WC.head<2>()).norm(), kExact);
    EXPECT_LE((step.target.p_WC.head<2>() - step.p_WReachCentre.head<2>()).norm(),
              step.reach + kStanceDrift)
        << r.data()->time;
    // halfway, the foot is in the air indeed: its reference is at the bump's top, 3 cm
    // (docs/stepping.md) above the line from start to target
    const double s = (r.data()->time - (step.touchdown - r.scheduler().swing().duration)) /
                     r.scheduler().swing().duration;
    if (s >= 0.5 && s < 0.51) {
      ++halfway_checks;
      EXPECT_FALSE(pic.feet[sw].in_contact) << r.data()->time;
      EXPECT_GT(pic.feet[sw].p_WC.z() - pic.feet[st].p_WC.z(), 0.01) << r.data()->time;
      EXPECT_GT(step.touchdown, r.data()->time);
    }
  }
  // it stepped (0.25 s swings of 1 ms ticks) and landed: a footprint for each step, the
  // last one's length from where it started
  EXPECT_GT(swing_ticks, 200);
  EXPECT_GE(halfway_checks, 1);
  const std::vector<StepRecord>& steps = r.scheduler().steps();
  ASSERT_GE(steps.size(), 1u);
  ASSERT_GE(steps.back().touchdown, 0);
  EXPECT_EQ(pic.step.steps, static_cast<int>(steps.size()));
  ASSERT_EQ(pic.step.footprints.size(), steps.size());
  EXPECT_LT((pic.step.footprints.back().p_WC.head<2>() - steps.back().landed).norm(), kExact);
  EXPECT_NEAR(pic.step.last_length, (steps.back().landed - steps.back().start).norm(), kExact);
  EXPECT_GT(pic.step.last_length, 0.05);  // a step, not a shuffle (0.25 m on this run)
}

TEST(BalancePicture, NoStepPlanWithoutStepping) {
  Runner r = PushedRunner("qp", 1.2);
  while (!r.Finished()) {
    r.Step();
    const StepPicture step = DescribeBalance(r).step;
    ASSERT_FALSE(step.stepping);
    ASSERT_FALSE(step.in_air);
    ASSERT_TRUE(step.path.empty());
    ASSERT_TRUE(step.footprints.empty());
    ASSERT_EQ(step.steps, 0);
  }
}

}  // namespace
}  // namespace poise::sim
