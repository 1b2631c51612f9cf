// The library facade (poise/api/controller.h): what a Robot says of itself, bad inputs as
// statuses or errors that name them, and a loop closed through Controller::Compute that
// reproduces `poise run` tick for tick.

#include "poise/api/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "poise/sim/disturbances.h"
#include "poise/sim/faults.h"
#include "poise/sim/runner.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise {
namespace {

ControllerOptions Options(const std::string& preset, const std::string& one_foot = "") {
  ControllerOptions o;
  o.preset = preset;
  o.one_foot = one_foot;
  return o;
}

const Robot& DodoRobot() {
  static const Robot robot(testing::DodoConfig());
  return robot;
}

TEST(ApiRobot, DescribesItsStateAndActuators) {
  const Robot& r = DodoRobot();
  EXPECT_EQ(r.name(), "dodo");
  // a free base and 12 hinges
  EXPECT_EQ(r.nq(), 19);
  EXPECT_EQ(r.nv(), 18);
  EXPECT_EQ(r.nu(), 12);
  ASSERT_EQ(static_cast<int>(r.position_names().size()), r.nq());
  ASSERT_EQ(static_cast<int>(r.velocity_names().size()), r.nv());
  EXPECT_EQ(static_cast<int>(r.actuator_names().size()), r.nu());
  // the free joint's quaternion comes w first, after the position
  EXPECT_NE(r.position_names()[3].find(":qw"), std::string::npos) << r.position_names()[3];
  EXPECT_NE(r.velocity_names()[3].find(":wx"), std::string::npos) << r.velocity_names()[3];
  ASSERT_EQ(r.contact_names().size(), 2u);
  EXPECT_EQ(r.contact_names()[0], "left");
  EXPECT_EQ(r.standing_q().size(), r.nq());
  EXPECT_NEAR(r.standing_q().segment<4>(3).norm(), 1.0, 1e-9);
  EXPECT_GT(r.timestep(), 0);
  EXPECT_NEAR(r.mass(), 4.02, 0.01);  // docs/model.md
  bool has_step = false;
  for (const std::string& p : r.preset_names()) has_step = has_step || p == "qp-step";
  EXPECT_TRUE(has_step);
}

TEST(ApiRobot, AMissingConfigIsAnErrorNamingIt) {
  try {
    Robot r("/nonexistent/robot.yaml");
    FAIL() << "loaded a missing config";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos) << e.what();
  }
}

TEST(ApiController, AnUnknownPresetOrScheduleIsAnErrorNamingIt) {
  try {
    Controller c(DodoRobot(), Options("no-such-preset"));
    FAIL() << "built an unknown preset";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-preset"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Controller(DodoRobot(), Options("qp", "middle")), std::exception);
  EXPECT_THROW(Controller(DodoRobot(), Options("qp-step", "left")),
               std::invalid_argument);
}

// Wrong sizes, non-finite numbers and a time that does not advance are statuses with zero
// torques, never a throw; the next good tick computes again.
TEST(ApiController, BadStatesAreStatusesWithZeroTorques) {
  const Robot& r = DodoRobot();
  Controller c(r);
  const Eigen::VectorXd q = r.standing_q();
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(r.nv());
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(r.nu(), 7.0);
  Eigen::VectorXd short_q = q.head(r.nq() - 1);
  EXPECT_EQ(c.Compute(0.0, short_q, v, tau), Status::kWrongSize);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(r.nu()));
  Eigen::VectorXd long_tau(r.nu() + 1);
  EXPECT_EQ(c.Compute(0.0, q, v, long_tau), Status::kWrongSize);
  Eigen::VectorXd bad_v = v;
  bad_v(7) = std::numeric_limits<double>::quiet_NaN();
  tau.setConstant(7.0);
  EXPECT_EQ(c.Compute(0.0, q, bad_v, tau), Status::kNotFinite);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(r.nu()));
  EXPECT_EQ(c.Compute(std::numeric_limits<double>::infinity(), q, v, tau), Status::kNotFinite);
  EXPECT_EQ(c.Compute(0.0, q, v, tau), Status::kOk);
  EXPECT_TRUE(tau.allFinite());
  EXPECT_EQ(c.Compute(0.0, q, v, tau), Status::kTimeNotAdvancing);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(r.nu()));
  EXPECT_EQ(c.Compute(-1.0, q, v, tau), Status::kTimeNotAdvancing);
  EXPECT_EQ(c.Compute(r.timestep(), q, v, tau), Status::kOk);
  c.Reset();  // a new run may start its clock again
  EXPECT_EQ(c.Compute(0.0, q, v, tau), Status::kOk);
}

// Dodo driven through the facade, step by step, in a MuJoCo simulation of its own model set
// up as `poise run` sets up its own (keyframe, floor, the push at the base's COM), gives the
// same controls at every tick as the Runner and the same final state: the facade is the
// controller inside `poise run`, not a look-alike. Exact equality: the same arithmetic in the
// same order.
TEST(ApiController, ClosingTheLoopReproducesPoiseRunTickForTick) {
  const mujoco::Robot& robot = testing::Dodo();
  // 15 N for 0.1 s the ankles take; 25 N they do not (its bound is 22.3 N) and qp-step steps
  for (const auto& [preset, push_spec] :
       {std::pair<std::string, std::string>{"qp", "force,dir=x,mag=15,start=1.5,dur=0.1"},
        {"qp-step", "force,dir=x,mag=25,start=1.5,dur=0.1"}}) {
    sim::RunOptions options;
    options.duration = 3.0;
    options.pushes = {sim::ParsePush(push_spec)};
    sim::Runner runner(robot, sim::FindPreset(robot, preset), options);

    Controller c(DodoRobot(), Options(preset));
    const mjModel* m = robot.model();
    mujoco::DataPtr data = mujoco::MakeData(m);
    mjData* d = data.get();
    robot.ResetToKeyframe(d, m);
    sim::PlaceOnFloor(robot, sim::Faults{}, m, d);
    sim::Disturbances push(m, robot.base_body(), options.pushes);
    Eigen::VectorXd tau(robot.info().nu), wrenches(6 * robot.info().contacts.size());
    Eigen::Vector3d ground = Eigen::Vector3d::Zero();
    int ticks = 0, differing = 0;
    while (!runner.Finished()) {
      runner.Step();
      // the state as the last step left it, as another simulator would hand it over (mj_step1
      // normalizes the base quaternion in place: normalizing it twice may move it by an ulp)
      const Status s = c.Compute(d->time, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq),
                                 Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv), tau, &ground);
      ASSERT_EQ(s, Status::kOk) << preset << " at t = " << d->time;
      mj_step1(m, d);
      robot.ApplyControls(c.ctrl(), d);
      push.Apply(d);
      mj_step2(m, d);
      robot.MeasureContactWrenches(d, &wrenches);
      ground.setZero();
      for (size_t i = 0; i < robot.info().contacts.size(); ++i) {
        ground += wrenches.segment<3>(6 * static_cast<Eigen::Index>(i));
      }
      differing += c.ctrl() == runner.command().ctrl ? 0 : 1;
      ++ticks;
    }
    EXPECT_GT(ticks, 1000);
    EXPECT_EQ(differing, 0) << preset;
    const mjData* rd = runner.data();
    for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], rd->qpos[i]) << preset << " qpos " << i;
    EXPECT_FALSE(runner.Summary().fell) << preset;
    EXPECT_TRUE(c.balancing());
    if (preset == "qp-step") {
      EXPECT_FALSE(runner.scheduler().steps().empty());
    }
  }
}

}  // namespace
}  // namespace poise
