// Dodo in MuJoCo, end to end: quiet stance carries its weight with the planned contact
// wrenches, stands for 10 s, recovers from pushes, falls from hopeless ones, and runs are
// reproducible.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "poise/sim/csv_log.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise::sim {
namespace {

using testing::Dodo;
Runner MakeRunner(const std::string& preset, double duration, std::vector<Push> pushes = {}) {
  RunOptions options;
  options.duration = duration;
  options.pushes = std::move(pushes);
  return Runner(Dodo(), sim::FindPreset(Dodo(), preset), options);
}

Push MakePush(PushKind kind, const Eigen::Vector3d& dir, double magnitude) {
  Push p;
  p.kind = kind;
  p.direction = dir;
  p.magnitude = magnitude;
  p.start = 1.0;
  p.duration = 0.1;
  return p;
}

// In quiet stance MuJoCo's contact solver carries the weight: the summed vertical ground
// reaction equals m g (the 2%), and the measured contact wrenches equal the planned
// ones. The legs' accelerations are ~0, so the only differences are the soft contact's
// residual motion (measured: ~1e-3 N, ~1e-4 N m); 0.05 N and 0.005 N m are 0.13% of the
// weight and 0.3% of a foot's ~1.5 N m of moment capacity, while a sign or frame error
// would show as the full ~20 N per foot.
constexpr double kWeightShare = 0.02;
constexpr double kForceMatch = 0.05;    // N, per component
constexpr double kMomentMatch = 0.005;  // N m, per component

TEST(QuietStance, MeasuredWrenchesCarryTheWeightAsPlanned) {
  Runner runner = MakeRunner("qp", 3.0);
  const double weight = Dodo().info().mass * Dodo().info().gravity;
  int samples = 0;
  double worst_force = 0, worst_moment = 0;
  runner.Run([&](const Runner& r) {
    if (r.state().time < 2.0) return;  // after settling and the switch to balance
    ++samples;
    const Eigen::VectorXd& meas = r.measured_wrenches();
    const Eigen::VectorXd& plan = r.command().distribution.wrenches;
    double fz = 0;
    for (Eigen::Index c = 0; c < meas.size() / 6; ++c) {
      fz += meas(6 * c + 2);
      worst_force = std::max(worst_force, (meas.segment<3>(6 * c) - plan.segment<3>(6 * c))
                                              .cwiseAbs().maxCoeff());
      worst_moment = std::max(worst_moment, (meas.segment<3>(6 * c + 3) -
                                             plan.segment<3>(6 * c + 3)).cwiseAbs().maxCoeff());
    }
    EXPECT_NEAR(fz, weight, kWeightShare * weight) << "t = " << r.state().time;
  });
  EXPECT_GT(samples, 900);
  EXPECT_LT(worst_force, kForceMatch);
  EXPECT_LT(worst_moment, kMomentMatch);
  std::printf("quiet stance: worst planned-vs-measured difference %.4f N, %.5f N m\n",
              worst_force, worst_moment);
}

// Standing still, the COM stays within 1 cm of its target (the transient when balancing
// takes over from the settle PD is a few mm) and ends within 2 mm.
constexpr double kStandMaxError = 0.01;
constexpr double kStandFinalError = 0.002;

// The default preset plans only wrenches inside each sole's physical cone (its own cone is
// the model's friction x 0.8 on 95% of the sole, so the margin is exact up to the QP's 1e-9
// feasibility tolerance) and only torques inside the actuators' ranges (no tick clamped).
constexpr double kConeTol = 1e-6;
// The feet are held and the COM and base are regulated to where they were after settling,
// which fixes the legs' posture in double support: over 10 s no joint moves by more than
// 0.002 rad (0.1 deg; measured 1e-5); an X-shaped drift of the legs is a steady rotation of
// the hips that would pass it within a second.
constexpr double kPostureDrift = 0.002;

void ExpectPlansWithinLimits(const std::string& preset, const RunSummary& s) {
  if (preset != "qp") return;
  EXPECT_LT(s.max_cone_violation, kConeTol);
  EXPECT_EQ(s.saturated_ticks, 0);
}

void ExpectStands(const std::string& preset) {
  Runner runner = MakeRunner(preset, 10.0);
  Eigen::VectorXd q_balance_start;
  const RunSummary s = runner.Run([&](const Runner& r) {
    if (q_balance_start.size() == 0 && r.command().phase == control::Phase::kBalance) {
      q_balance_start = r.state().q_joint;
    }
  });
  EXPECT_FALSE(s.fell) << preset;
  EXPECT_NEAR(s.sim_time, 10.0, 1e-9);
  EXPECT_LT(s.max_com_error, kStandMaxError) << preset;
  EXPECT_LT(s.final_com_error, kStandFinalError) << preset;
  EXPECT_EQ(s.solver_failures, 0);
  EXPECT_EQ(s.mujoco_warnings, 0);
  ExpectPlansWithinLimits(preset, s);
  // no posture drift: after 10 s every joint is within kPostureDrift of where it was when
  // balancing began (the settle phase leaves the knees 0.021 rad off the keyframe under
  // the legs' load, a constant offset)
  const double drift = (runner.state().q_joint - q_balance_start).cwiseAbs().maxCoeff();
  if (preset == "qp") {
    EXPECT_LT(drift, kPostureDrift);
  }
  std::printf("%s: largest joint drift over 10 s of balancing %.5f rad\n", preset.c_str(), drift);
  std::printf("%s: 10 s stance, max COM error %.2f mm, final %.2f mm\n", preset.c_str(),
              1e3 * s.max_com_error, 1e3 * s.final_com_error);
}

TEST(Stance, QpStandsTenSeconds) { ExpectStands("qp"); }
TEST(Stance, ReportPinvStandsTenSeconds) { ExpectStands("report-pinv"); }

// Pushes at the COM lasting 0.1 s, about half of Dodo's ankle-strategy bound for that
// duration, F(T) = m w^2 d / (1 - exp(-w T)) with w = sqrt(g / z): ~20 N along x (d = 0.075
// m) and ~24 N along y (d = 0.0925 m) for m = 4.02 kg, z = 0.378 m; and a torque about x.
constexpr double kPushX = 10.0;       // N
constexpr double kPushY = 10.0;       // N
constexpr double kTorqueX = 3.0;      // N m
constexpr double kRecoveryTime = 3.0; // s after the push, the push-limit criterion

void ExpectRecovers(const Push& push) {
  Runner runner = MakeRunner("qp", 5.0, {push});
  const RunSummary s = runner.Run();
  EXPECT_FALSE(s.fell);
  EXPECT_TRUE(s.recovered);
  EXPECT_LE(s.recovery_time, kRecoveryTime);
  // a real push: the COM moved, or the base turned, more than in quiet stance (where the
  // COM error stays below 0.5 mm; the push moves it about 2 mm, the push observer and the
  // capture-point law meeting it within a few ticks)
  if (push.kind == PushKind::kForce) {
    EXPECT_GT(s.max_com_error, 0.001);
  } else {
    EXPECT_GT(s.max_tilt_deg, 1.0);
  }
  EXPECT_LT(s.max_foot_slip, 0.01);
  ExpectPlansWithinLimits("qp", s);
}

TEST(Push, QpRecoversAlongX) {
  ExpectRecovers(MakePush(PushKind::kForce, Eigen::Vector3d::UnitX(), kPushX));
}
TEST(Push, QpRecoversAlongY) {
  ExpectRecovers(MakePush(PushKind::kForce, Eigen::Vector3d::UnitY(), kPushY));
}
TEST(Push, QpRecoversTorqueAboutX) {
  ExpectRecovers(MakePush(PushKind::kTorque, Eigen::Vector3d::UnitX(), kTorqueX));
}

TEST(Push, HopelessPushIsAFall) {
  // 200 N for 0.2 s is 40 N s, twenty times what Dodo's polygon can absorb
  Push p = MakePush(PushKind::kForce, Eigen::Vector3d::UnitX(), 200.0);
  p.duration = 0.2;
  Runner runner = MakeRunner("qp", 4.0, {p});
  const RunSummary s = runner.Run();
  EXPECT_TRUE(s.fell);
  EXPECT_FALSE(s.recovered);
  EXPECT_GT(s.fall_time, p.start);
}

// Without the wall-time column, two runs of the same scenario write the same bytes: the
// simulation, the controller and the noise of faulty runs are deterministic.
TEST(Determinism, IdenticalRunsGiveByteIdenticalLogs) {
  const Push p = MakePush(PushKind::kForce, Eigen::Vector3d::UnitY(), kPushY);
  for (const bool noisy : {false, true}) {
    std::string logs[2];
    for (int i = 0; i < 2; ++i) {
      const std::string path = testing::WriteTempFile("det" + std::to_string(i) + ".csv", "");
      RunOptions options;
      options.duration = 2.0;
      options.pushes = {p};
      if (noisy) {
        ParseFault("joint-noise=0.005", &options.faults);
        ParseFault("delay=3", &options.faults);
      }
      Runner runner(Dodo(), sim::FindPreset(Dodo(), "qp"), options);
      CsvLog log(path, runner, 1, /*timing=*/false);
      runner.Run([&](const Runner& r) { log.Write(r); });
      log.Close();  // the log is renamed into place when complete
      logs[i] = testing::ReadTextFile(path);
    }
    EXPECT_GT(logs[0].size(), 100000u);
    EXPECT_TRUE(logs[0] == logs[1]) << (noisy ? "noisy" : "nominal") << " runs differ";
  }
}

}  // namespace
}  // namespace poise::sim
