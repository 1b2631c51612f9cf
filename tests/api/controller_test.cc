// The library facade (poise/api/controller.h): what a Robot says of itself, bad inputs as
// statuses or errors that name them, and a loop closed through Controller::Compute that
// reproduces `poise run` tick for tick.

#include "poise/api/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "poise/api/simulation.h"
#include "poise/api/studies.h"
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

// Dodo driven through the facade, step by step, in poise::Simulation (its own MuJoCo data,
// set up as `poise run` sets up its own: keyframe, floor, the push at the base's COM), gives
// the same controls at every tick as the Runner and the same final state: the facade is the
// controller inside `poise run`, not a look-alike. Exact equality: the same arithmetic in the
// same order.
// A loop closed through the facade against `poise run`'s own: every tick's controls and the
// final state bit-identical, pushed within the ankles' reach (qp) and beyond it (qp-step
// steps). from_simulation: the controller reads poise's Simulation where its step left it
// (Compute(sim, tau)); else the state as arrays (Compute(t, q, v, tau, &ground_force)).
void ExpectLoopReproducesPoiseRun(bool from_simulation) {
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
    Simulation sim(DodoRobot(), {push_spec});
    Eigen::VectorXd tau(DodoRobot().nu());
    int ticks = 0, differing = 0;
    while (!runner.Finished()) {
      runner.Step();
      const Status s = from_simulation
                           ? c.Compute(sim, tau)
                           : c.Compute(sim.time(), sim.q(), sim.v(), tau, &sim.ground_force());
      ASSERT_EQ(s, Status::kOk) << preset << " at t = " << sim.time();
      sim.Step(tau);  // Dodo's gears are 1: tau and the controls are the same numbers
      differing += c.ctrl() == runner.command().ctrl ? 0 : 1;
      ++ticks;
    }
    EXPECT_GT(ticks, 1000);
    EXPECT_EQ(differing, 0) << preset;
    const mjData* rd = runner.data();
    for (int i = 0; i < sim.q().size(); ++i) {
      EXPECT_EQ(sim.q()(i), rd->qpos[i]) << preset << " qpos " << i;
    }
    EXPECT_EQ(sim.time(), rd->time);
    EXPECT_FALSE(runner.Summary().fell) << preset;
    EXPECT_TRUE(c.balancing());
    if (preset == "qp-step") {
      EXPECT_FALSE(runner.scheduler().steps().empty());
    }
  }
}

TEST(ApiController, ClosingTheLoopReproducesPoiseRunTickForTick) {
  ExpectLoopReproducesPoiseRun(false);
}

TEST(ApiController, ClosingTheLoopOnASimulationReproducesPoiseRunTickForTick) {
  ExpectLoopReproducesPoiseRun(true);
}

// Compute(sim): a simulation of another Robot handle (even of the same config: another
// model) is refused with zero torques; the time of a simulation not stepped since the last
// tick does not advance.
TEST(ApiController, ASimulationOfAnotherRobotOrNotSteppedIsRefused) {
  const Robot other(testing::DodoConfig());
  Simulation foreign(other);
  Controller c(DodoRobot());
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(DodoRobot().nu(), 1.0);
  EXPECT_EQ(c.Compute(foreign, tau), Status::kOtherRobot);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(DodoRobot().nu()));
  Simulation sim(DodoRobot());
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(c.Compute(sim, tau), Status::kOk);
    sim.Step(tau);
  }
  ASSERT_EQ(c.Compute(sim, tau), Status::kOk);
  EXPECT_GT(tau.norm(), 1.0);  // holding Dodo up (0.1 s into the settle ramp): N m at the knees
  EXPECT_EQ(c.Compute(sim, tau), Status::kTimeNotAdvancing);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(DodoRobot().nu()));
  Eigen::VectorXd short_tau(3);
  sim.Step(Eigen::VectorXd::Zero(DodoRobot().nu()));
  EXPECT_EQ(c.Compute(sim, short_tau), Status::kWrongSize);
}

// A push the loop knows of goes straight into the capture-point law: on Dodo standing still,
// told of a 6 N push along +y, the controller plans the ground to push back with 6 N along
// -y at once (the law's feed-forward, f_ground = -f_push at rest); the push observer, with
// no motion to infer a push from, had planned none. Cleared, it is the observer's again.
TEST(ApiController, AKnownPushIsMetAtOnce) {
  const Robot& r = DodoRobot();
  const Eigen::VectorXd q = r.standing_q(), v = Eigen::VectorXd::Zero(r.nv());
  Eigen::VectorXd tau(r.nu());
  const auto ground_fy = [&](const Controller& c) {
    double fy = 0;
    for (size_t i = 0; i < r.contact_names().size(); ++i) {
      fy += c.planned_wrenches()(6 * static_cast<Eigen::Index>(i) + 1);
    }
    return fy;
  };
  Controller c(r);
  int k = 0;
  for (; k < 500; ++k) c.Compute(k * r.timestep(), q, v, tau);  // settled and balancing
  ASSERT_TRUE(c.balancing());
  EXPECT_NEAR(ground_fy(c), 0.0, 0.05);
  ASSERT_TRUE(c.SetPushEstimate(Eigen::Vector2d(0, 6)));
  ASSERT_EQ(c.Compute(k++ * r.timestep(), q, v, tau), Status::kOk);
  EXPECT_EQ(c.push_estimate(), Eigen::Vector2d(0, 6));
  EXPECT_NEAR(ground_fy(c), -6.0, 0.3);  // the QP's force tracking, to 5%
  // cleared, the estimate is the observer's again: it read the planned -6 N that moved
  // nothing as a push of +6 N, one tick of its low-pass in, K dt = 100 1/s x 1 ms of it
  c.ClearPushEstimate();
  ASSERT_EQ(c.Compute(k++ * r.timestep(), q, v, tau), Status::kOk);
  EXPECT_NEAR(c.push_estimate().y(), 0.1 * 6.0, 0.05);
  EXPECT_NEAR(ground_fy(c), -c.push_estimate().y(), 0.05);
  EXPECT_FALSE(c.SetPushEstimate(Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0)));
}

TEST(ApiSimulation, RefusesTorquesOfTheWrongSizeOrNotFinite) {
  Simulation sim(DodoRobot());
  EXPECT_THROW(sim.Step(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(DodoRobot().nu());
  tau(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sim.Step(tau), std::invalid_argument);
  EXPECT_EQ(sim.time(), 0.0);  // nothing stepped
  EXPECT_THROW(Simulation(DodoRobot(), {"force,dir=x,mag=-3"}), std::invalid_argument);
}

// The run summary as a library call is the one `poise run --summary` writes.
TEST(ApiStudies, RunSummaryJsonIsTheCommandLinesSummary) {
  RunRequest request;
  request.preset = "qp";
  request.duration = 2.0;
  request.pushes = {"force,dir=y,mag=10,start=1,dur=0.1"};
  sim::RunOptions options;
  options.duration = 2.0;
  options.pushes = {sim::ParsePush(request.pushes[0])};
  sim::Runner runner(testing::Dodo(), testing::Qp(), options);
  // the wall-time figures differ between any two runs; everything else is the same
  const auto without_timing = [](const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    j.erase("mean_control_us");
    j.erase("max_control_us");
    return j;
  };
  const nlohmann::json expected = without_timing(sim::ToJson(runner.Run()));
  EXPECT_EQ(without_timing(RunSummaryJson(DodoRobot(), request)), expected);
  EXPECT_TRUE(expected.at("recovered").get<bool>());
  request.faults = {"no-such-fault=1"};
  EXPECT_THROW(RunSummaryJson(DodoRobot(), request), std::invalid_argument);
}

TEST(ApiStudies, APushLimitRequestNamesItsBadField) {
  PushLimitRequest request;
  request.direction = "sideways";
  try {
    PushLimitJson(DodoRobot(), request);
    FAIL() << "searched a direction that is none";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sideways"), std::string::npos) << e.what();
  }
  request.direction = "x";
  request.duration = "-1";
  EXPECT_THROW(PushLimitJson(DodoRobot(), request), std::invalid_argument);
}

}  // namespace
}  // namespace poise
