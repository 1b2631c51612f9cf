// The shared public robot models (../shared/robots) that poise balances with only a robot
// config (models/<robot>/<robot>.yaml): each stands from its keyframe and recovers from
// pushes at the COM of 60% of its ankle-strategy bound. The README's figures (20 s, all
// four directions, both durations) are measured with poise run and poise push-limit; to
// keep the suite short this test stands 5 s and pushes along +x for 0.1 s and along -y
// for 1 s. Skipped when the shared folder is absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include "poise/math/push_bounds.h"
#include "poise/mujoco/robot.h"
#include "poise/config/robot_config.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_geometry.h"
#include "support/paths.h"

namespace poise::sim {
namespace {

// The push the robots must recover from, as a share of the ankle-strategy bound (the
// issue's figure; poise push-limit measures 90-107% on these robots, README table).
constexpr double kPushShare = 0.6;
// Standing time, s: long enough for the keyframe's transient to die out (< 1 s on every
// robot) and to show drift.
constexpr double kStandTime = 5.0;

class SharedRobot : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    const std::string shared = testing::SharedDir() + "/robots";
    if (!std::filesystem::exists(shared)) GTEST_SKIP() << "shared robots absent: " << shared;
  }
  std::string Config() const {
    const std::string n = GetParam();
    return testing::SourcePath("models/" + n + "/" + n + ".yaml");
  }
};

TEST_P(SharedRobot, StandsAndRecoversFromPushes) {
  const mujoco::Robot robot(config::LoadRobotConfig(Config()));
  const control::Preset preset = sim::FindPreset(robot, "qp");
  RunOptions options;
  options.duration = kStandTime;
  Runner runner(robot, preset, options);
  const RunSummary summary = runner.Run();
  EXPECT_FALSE(summary.fell) << GetParam() << " fell at " << summary.fall_time << " s";

  const SettledStance stance = MeasureSettledStance(robot, preset);
  for (const auto& [T, dir] : {std::pair{0.1, Eigen::Vector3d(1, 0, 0)},
                               std::pair{1.0, Eigen::Vector3d(0, -1, 0)}}) {
    {
      PushTrial trial;
      trial.direction = dir;
      trial.duration = T;
      const double bound = stance.ForceBound(dir, T);
      ASSERT_GT(bound, 0);
      const TrialOutcome o = RunPushTrial(robot, preset, trial, kPushShare * bound, TrialCriteria{});
      EXPECT_TRUE(o.recovered) << GetParam() << ": push " << kPushShare * bound << " N along ("
                               << dir.transpose() << ") for " << T << " s: " << o.failure;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, SharedRobot,
                         ::testing::Values("booster_t1", "berkeley_humanoid", "robotis_op3",
                                           "unitree_g1", "pal_talos", "apptronik_apollo"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           return std::string(p.param);
                         });

}  // namespace
}  // namespace poise::sim
