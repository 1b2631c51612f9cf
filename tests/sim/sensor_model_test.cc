// The sensor model (sim/sensor_model.h) on Dodo: no estimate without sensor faults, the
// truth on the nominal model without noise, the noise's statistics and reproducibility,
// and the control delay.

#include "poise/sim/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "poise/mujoco/model.h"
#include "support/dodo.h"

namespace poise::sim {
namespace {

using testing::Dodo;

// ticks sampled for the noise statistics
constexpr int kTicks = 4000;
// a sample mean of n draws of N(0, s^2) is within kSigmas s / sqrt(n) of 0, and a sample
// standard deviation within kSigmas s / sqrt(2 n) of s (its own standard deviation), but
// for a chance of ~6e-7 per check (the draws are seeded, so a pass stays a pass)
constexpr double kSigmas = 5.0;

// Dodo at its keyframe, moving: the truth a sensor model reads (positions and velocities
// current, as after mj_step1).
mujoco::DataPtr MovingTruth(const mjModel* m) {
  mujoco::DataPtr d = mujoco::MakeData(m);
  Dodo().ResetToKeyframe(d.get(), m);
  d->time = 0.75;
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.1 * (i + 1) * (i % 2 ? -1 : 1);
  mj_fwdPosition(m, d.get());
  mj_fwdVelocity(m, d.get());
  return d;
}

struct Moments {
  double mean = 0, stddev = 0;
};
Moments MomentsOf(const std::vector<double>& x) {
  Moments r;
  for (double v : x) r.mean += v;
  r.mean /= x.size();
  for (double v : x) r.stddev += (v - r.mean) * (v - r.mean);
  r.stddev = std::sqrt(r.stddev / (x.size() - 1));
  return r;
}

void ExpectNormal(const std::vector<double>& x, double sigma, const char* what) {
  const Moments r = MomentsOf(x);
  const double n = static_cast<double>(x.size());
  EXPECT_NEAR(r.mean, 0.0, kSigmas * sigma / std::sqrt(n)) << what;
  EXPECT_NEAR(r.stddev, sigma, kSigmas * sigma / std::sqrt(2 * n)) << what;
}

TEST(SensorModel, WithoutSensorFaultsTheControllerReadsTheSimulation) {
  Faults f;
  f.floor_tilt_deg = 3;  // a fault of the world, not of the sensors
  SensorModel sensors(Dodo(), f);
  EXPECT_FALSE(sensors.needs_estimate());
  EXPECT_EQ(sensors.estimate(), nullptr);
  mujoco::DataPtr truth = MovingTruth(Dodo().model());
  EXPECT_EQ(sensors.Sense(truth.get()), truth.get());
  // no delay: the newest control itself is applied
  const Eigen::VectorXd ctrl = Eigen::VectorXd::Ones(Dodo().info().nu);
  EXPECT_EQ(&sensors.Actuate(ctrl), &ctrl);
}

TEST(SensorModel, NoiselessEstimateIsTheTruthOnTheNominalModel) {
  Faults f;
  f.payload_mass = 1.0;
  f.payload_offset = Eigen::Vector3d(0.05, 0, 0.05);
  const mujoco::ModelPtr heavy = MakeFaultyModel(Dodo(), f);
  mujoco::DataPtr truth = MovingTruth(heavy.get());
  SensorModel sensors(Dodo(), f);
  ASSERT_TRUE(sensors.needs_estimate());
  const mjData* e = sensors.Sense(truth.get());
  ASSERT_EQ(e, sensors.estimate());
  ASSERT_NE(e, truth.get());
  const mjModel* m = Dodo().model();
  EXPECT_EQ(e->time, truth->time);
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(e->qpos[i], truth->qpos[i]) << "qpos " << i;
  for (int i = 0; i < m->nv; ++i) EXPECT_EQ(e->qvel[i], truth->qvel[i]) << "qvel " << i;
  // its kinematics are the nominal model's at that state, not the simulated model's
  mujoco::DataPtr nominal = MovingTruth(m);
  const int base = Dodo().base_body();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(e->subtree_com[3 * base + k], nominal->subtree_com[3 * base + k]) << k;
  }
  const Eigen::Vector3d p_true(truth->subtree_com + 3 * base);
  const Eigen::Vector3d p_sensed(e->subtree_com + 3 * base);
  EXPECT_GT((p_true - p_sensed).norm(), 5e-3);  // ~1 kg x 7 cm / 5 kg
}

TEST(SensorModel, NoiseHasTheGivenMeanAndStandardDeviation) {
  Faults f;
  f.joint_position_noise = 0.01;
  f.joint_velocity_noise = 0.2;
  f.base_orientation_noise = 0.003;
  f.seed = 7;
  const mjModel* m = Dodo().model();
  mujoco::DataPtr truth = MovingTruth(m);
  SensorModel sensors(Dodo(), f);
  const int nu = Dodo().info().nu;
  const int free_qpos = m->jnt_qposadr[m->body_jntadr[Dodo().base_body()]];
  const int free_dof = m->jnt_dofadr[m->body_jntadr[Dodo().base_body()]];
  std::vector<std::vector<double>> dq(nu), dv(nu);
  std::vector<double> rotation;  // the base's rotation vector components, rad
  const Eigen::Quaterniond q_true(truth->qpos[free_qpos + 3], truth->qpos[free_qpos + 4],
                                  truth->qpos[free_qpos + 5], truth->qpos[free_qpos + 6]);
  for (int t = 0; t < kTicks; ++t) {
    const mjData* e = sensors.Sense(truth.get());
    for (int k = 0; k < nu; ++k) {
      const int j = m->actuator_trnid[2 * Dodo().actuator_ids()[k]];
      dq[k].push_back(e->qpos[m->jnt_qposadr[j]] - truth->qpos[m->jnt_qposadr[j]]);
      dv[k].push_back(e->qvel[m->jnt_dofadr[j]] - truth->qvel[m->jnt_dofadr[j]]);
    }
    // q_sensed = exp(n) q_true: n from q_sensed q_true^-1
    const Eigen::Quaterniond q_sensed(e->qpos[free_qpos + 3], e->qpos[free_qpos + 4],
                                      e->qpos[free_qpos + 5], e->qpos[free_qpos + 6]);
    const Eigen::AngleAxisd n(q_sensed * q_true.conjugate());
    for (int k = 0; k < 3; ++k) rotation.push_back(n.angle() * n.axis()(k));
    // the base's position and velocity are not sensed with noise
    for (int k = 0; k < 3; ++k) ASSERT_EQ(e->qpos[free_qpos + k], truth->qpos[free_qpos + k]);
    for (int k = 0; k < 6; ++k) ASSERT_EQ(e->qvel[free_dof + k], truth->qvel[free_dof + k]);
  }
  for (int k = 0; k < nu; ++k) {
    SCOPED_TRACE(Dodo().info().actuator_names[k]);
    ExpectNormal(dq[k], f.joint_position_noise, "joint position");
    ExpectNormal(dv[k], f.joint_velocity_noise, "joint velocity");
  }
  ExpectNormal(rotation, f.base_orientation_noise, "base rotation");
}

TEST(SensorModel, NoiseIsSeededAndResetRepeatsIt) {
  const auto sensed_qpos = [](SensorModel* sensors, mjData* truth) {
    std::vector<double> q;
    for (int t = 0; t < 3; ++t) {
      const mjData* e = sensors->Sense(truth);
      q.insert(q.end(), e->qpos, e->qpos + Dodo().model()->nq);
    }
    return q;
  };
  Faults f;
  f.joint_position_noise = 0.01;
  f.base_orientation_noise = 0.003;
  mujoco::DataPtr truth = MovingTruth(Dodo().model());
  SensorModel sensors(Dodo(), f);
  const std::vector<double> first = sensed_qpos(&sensors, truth.get());
  const std::vector<double> later = sensed_qpos(&sensors, truth.get());
  EXPECT_NE(first, later);  // fresh draws every tick
  sensors.Reset();
  EXPECT_EQ(sensed_qpos(&sensors, truth.get()), first);
  f.seed = 2;
  SensorModel other(Dodo(), f);
  EXPECT_NE(sensed_qpos(&other, truth.get()), first);
}

TEST(SensorModel, DelayAppliesTheCommandOfNTicksAgo) {
  Faults f;
  f.control_delay = 2;
  SensorModel sensors(Dodo(), f);
  EXPECT_FALSE(sensors.needs_estimate());
  const int nu = Dodo().info().nu;
  std::vector<Eigen::VectorXd> applied;
  for (int t = 0; t < 5; ++t) applied.push_back(sensors.Actuate(Eigen::VectorXd::Constant(nu, t)));
  // the first command until it is 2 ticks old, then the one of 2 ticks ago
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(applied[t], Eigen::VectorXd::Constant(nu, t < 2 ? 0 : t - 2)) << "tick " << t;
  }
  // Reset empties the line
  sensors.Reset();
  EXPECT_EQ(sensors.Actuate(Eigen::VectorXd::Constant(nu, 9)), Eigen::VectorXd::Constant(nu, 9));
}

TEST(SensorModel, RefusesBadFaults) {
  Faults f;
  f.joint_position_noise = -0.1;
  EXPECT_THROW(SensorModel(Dodo(), f), std::invalid_argument);
}

}  // namespace
}  // namespace poise::sim
