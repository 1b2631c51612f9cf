// The fault suite: each fault of sim/faults.h is applied as documented, unknown to the
// controller, and the default preset stands and recovers under every standard fault.

#include "poise/sim/faults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "poise/sim/push_limit.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_geometry.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise::sim {
namespace {

using testing::Dodo;
using testing::Qp;

Faults Parse(const std::vector<std::string>& specs) {
  Faults f;
  for (const std::string& s : specs) ParseFault(s, &f);
  return f;
}

TEST(ParseFault, EveryNameSetsItsField) {
  const Faults f = Parse({"joint-noise=0.01", "joint-vel-noise=0.2", "base-noise=0.003",
                          "delay=7", "mass-scale=1.5", "payload=2", "payload-offset=0.1:-0.2:0.3",
                          "friction=0.4", "floor-tilt=-3", "torque-scale=0.5", "seed=9"});
  EXPECT_EQ(f.joint_position_noise, 0.01);
  EXPECT_EQ(f.joint_velocity_noise, 0.2);
  EXPECT_EQ(f.base_orientation_noise, 0.003);
  EXPECT_EQ(f.control_delay, 7);
  EXPECT_EQ(f.mass_scale, 1.5);
  EXPECT_EQ(f.payload_mass, 2.0);
  EXPECT_EQ(f.payload_offset, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(f.floor_friction, 0.4);
  EXPECT_EQ(f.floor_tilt_deg, -3.0);
  EXPECT_EQ(f.torque_scale, 0.5);
  EXPECT_EQ(f.seed, 9u);
  EXPECT_TRUE(f.Any() && f.ChangesModel() && f.ChangesEstimate());
  EXPECT_FALSE(Faults{}.Any());
}

TEST(ParseFault, BadSpecsNameTheSpecAndLeaveTheFaultsUnchanged) {
  const std::vector<std::string> bad = {
      "", "delay", "=3", "delay=", "wind=3", "delay=1.5", "delay=-1", "joint-noise=-0.1",
      "joint-noise=nan", "mass-scale=0", "mass-scale=inf", "payload=-1", "payload-offset=1:2",
      "payload-offset=1:2:3:4", "payload-offset=a:b:c", "friction=0", "floor-tilt=60",
      "torque-scale=0", "torque-scale=x"};
  for (const std::string& spec : bad) {
    Faults f;
    f.control_delay = 3;
    try {
      ParseFault(spec, &f);
      ADD_FAILURE() << "accepted '" << spec << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("fault"), std::string::npos) << e.what();
    }
    EXPECT_EQ(f.control_delay, 3) << spec;
  }
}

TEST(FaultyModel, MassesPayloadFrictionAndRangesChangeAsAsked) {
  const mjModel* nominal = Dodo().model();
  const int base = Dodo().base_body();
  const double mass = nominal->body_subtreemass[base];
  // a whole-robot mass scale: every subtree mass scales, to rounding
  const mujoco::ModelPtr heavy = MakeFaultyModel(Dodo(), Parse({"mass-scale=1.2"}));
  EXPECT_NEAR(heavy->body_subtreemass[base], 1.2 * mass, 1e-12 * mass);
  // a payload: the base's mass and its COM move to the weighted mean
  const mujoco::ModelPtr loaded =
      MakeFaultyModel(Dodo(), Parse({"payload=1", "payload-offset=0.05:0:0.05"}));
  EXPECT_NEAR(loaded->body_subtreemass[base], mass + 1.0, 1e-12);
  const double m_base = nominal->body_mass[base];
  for (int k = 0; k < 3; ++k) {
    const double offset = k == 1 ? 0.0 : 0.05;
    EXPECT_NEAR(loaded->body_ipos[3 * base + k],
                nominal->body_ipos[3 * base + k] + offset * 1.0 / (m_base + 1.0), 1e-12);
  }
  // the point mass adds m r^2 about axes through the new COM: the trace grows by 2 m_eff r^2
  // with m_eff = m M / (m + M) (two bodies about their common COM)
  double trace0 = 0, trace1 = 0;
  for (int k = 0; k < 3; ++k) {
    trace0 += nominal->body_inertia[3 * base + k];
    trace1 += loaded->body_inertia[3 * base + k];
  }
  const double r2 = 0.05 * 0.05 * 2;
  EXPECT_NEAR(trace1 - trace0, 2 * (m_base * 1.0 / (m_base + 1.0)) * r2, 1e-12);
  // friction on every colliding geom, actuator ranges scaled
  const mujoco::ModelPtr slippery = MakeFaultyModel(Dodo(), Parse({"friction=0.3", "torque-scale=0.7"}));
  for (int g = 0; g < slippery->ngeom; ++g) {
    if (slippery->geom_contype[g] || slippery->geom_conaffinity[g]) {
      EXPECT_EQ(slippery->geom_friction[3 * g], 0.3);
    }
  }
  for (int a = 0; a < slippery->nu; ++a) {
    EXPECT_DOUBLE_EQ(slippery->actuator_ctrlrange[2 * a + 1], 0.7 * nominal->actuator_ctrlrange[2 * a + 1]);
  }
  // the robot's own model is untouched
  EXPECT_EQ(nominal->body_subtreemass[base], mass);
}

TEST(FaultyRun, ControllerKeepsItsNominalModelAndTheMetricsSeeTheTruth) {
  RunOptions o;
  o.duration = 1.0;
  o.faults = Parse({"payload=1", "payload-offset=0.05:0:0.05"});
  Runner runner(Dodo(), Qp(), o);
  runner.Run();
  EXPECT_EQ(runner.controller().info().mass, Dodo().info().mass);
  // the controller's COM is the nominal model's; the simulated one includes the payload
  const Eigen::Vector3d truth(runner.data()->subtree_com + 3 * Dodo().base_body());
  EXPECT_GT((truth - runner.state().p_WCom).norm(), 0.005);  // ~1 kg x 7 cm / 5 kg
}

TEST(FaultyRun, DelayAppliesTheCommandOfNTicksAgo) {
  constexpr int kDelay = 4;
  RunOptions o;
  o.duration = 0.5;
  o.faults.control_delay = kDelay;
  Runner runner(Dodo(), Qp(), o);
  std::vector<Eigen::VectorXd> commanded, applied;
  runner.Run([&](const Runner& r) {
    commanded.push_back(r.command().ctrl);
    Eigen::VectorXd a(Dodo().info().nu);
    for (int k = 0; k < a.size(); ++k) a(k) = r.data()->ctrl[Dodo().actuator_ids()[k]];
    applied.push_back(a);
  });
  ASSERT_GT(commanded.size(), 100u);
  for (size_t t = kDelay; t < commanded.size(); ++t) {
    ASSERT_EQ(applied[t], commanded[t - kDelay]) << "tick " << t;
  }
  // before the line fills, the first command is held
  EXPECT_EQ(applied[1], commanded[0]);
}

TEST(FaultyRun, NoiseIsSeededAndReproducible) {
  const auto com_trace = [](unsigned seed) {
    RunOptions o;
    o.duration = 0.5;
    o.faults = Parse({"joint-noise=0.005", "base-noise=0.005"});
    o.faults.seed = seed;
    Runner runner(Dodo(), Qp(), o);
    std::vector<double> trace;
    runner.Run([&](const Runner& r) { trace.push_back(r.state().p_WCom.x()); });
    return trace;
  };
  EXPECT_EQ(com_trace(3), com_trace(3));
  EXPECT_NE(com_trace(3), com_trace(4));
}

TEST(FaultyRun, TiltedFloorPlacesTheRobotOnIt) {
  RunOptions o;
  o.duration = 0.01;
  o.faults.floor_tilt_deg = 5.0;
  Runner runner(Dodo(), Qp(), o);
  // at the start both soles lie on the tilted plane: their normals are the plane's
  for (const int site : Dodo().contact_sites()) {
    const double* R = runner.data()->site_xmat + 9 * site;
    const Eigen::Vector3d normal(R[2], R[5], R[8]);
    EXPECT_NEAR(std::acos(normal.z()) * 180.0 / M_PI, 5.0, 1e-9);
  }
}

// Under every standard fault the default preset stands 10 s and recovers from a 0.1 s push
// at the whole-body COM of half the nominal ankle-strategy bound along +x, -x and +y. The
// measured matrix (README, `poise fault-matrix`) keeps at least 79% of the nominal capacity
// (about 75% of the bound) under every fault, so half the bound fails only if a fault broke
// the controller.
TEST(FaultSuite, DefaultPresetStandsAndRecoversUnderEveryFault) {
  const SettledStance stance = MeasureSettledStance(Dodo(), Qp());
  for (const FaultCase& c : StandardFaultCases()) {
    SCOPED_TRACE(c.name);
    RunOptions o;
    o.duration = 10.0;
    o.faults = c.faults;
    Runner runner(Dodo(), Qp(), o);
    const RunSummary s = runner.Run();
    EXPECT_FALSE(s.fell);
    EXPECT_EQ(s.invalid_states, 0);
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                      Eigen::Vector3d(0, 1, 0)}) {
      PushTrial trial;
      trial.direction = dir;
      trial.duration = 0.1;
      trial.faults = c.faults;
      const double magnitude = 0.5 * stance.ForceBound(dir, trial.duration);
      const TrialOutcome out = RunPushTrial(Dodo(), Qp(), trial, magnitude, TrialCriteria{});
      EXPECT_TRUE(out.recovered) << dir.transpose() << " " << magnitude << " N: " << out.failure;
      // the plans stay inside the soles' physical cones (a lower floor friction is a fault
      // of the world, not of the plan's cone)
      EXPECT_LT(out.max_cone_violation, 1e-6);
    }
  }
}

}  // namespace
}  // namespace poise::sim
