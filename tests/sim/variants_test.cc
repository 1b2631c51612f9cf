// The generated robot variants (scripts/make_variants.py: Dodo edited into one class of
// robot each — legs without ankle roll, mesh or capsule feet, light 7-joint arms, a heavy
// torso, long legs, springs and a passive joint, a base frame that is not z-up, dry
// friction, a jointed spine, half and double size, MuJoCo's default soft contacts, a
// keyframe on straight legs), each
// with the config `poise robot init` writes, unedited, and the qp preset's model-derived
// gains:
//   - robot check finds no problem;
//   - it stands 20 s: no fall, COM error < 5 mm, no foot slides 2 mm, no saturated tick;
//   - it recovers from force pushes at the COM of 70% of its ankle-strategy bound along
//     +-x and +-y, for 0.1 s and for 1 s.
// The variants are written once into a temporary folder by the script (stdlib Python).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "poise/config/robot_config.h"
#include "poise/io/files.h"
#include "poise/mujoco/robot.h"
#include "poise/mujoco/robot_check.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_geometry.h"
#include "support/paths.h"
#include "support/shell.h"

namespace poise::sim {
namespace {

// The figures: what every robot of these classes must reach with no override.
constexpr double kPushShare = 0.7;          // of the ankle-strategy bound
constexpr double kMaxComError = 0.005;      // m while standing
constexpr double kMaxSlip = 0.002;          // m while standing
#ifdef POISE_SANITIZED
// Under ASan + UBSan (scripts/sanitize.sh) this test looks for memory errors and undefined
// behaviour on every variant's code paths, at ten times the cost of a tick: a 5 s stand and
// one push direction per duration. The Release pass asserts the figures in full.
constexpr double kStandTime = 5.0;          // s
constexpr int kPushDirections = 1;
#else
constexpr double kStandTime = 20.0;         // s
constexpr int kPushDirections = 4;
#endif

const std::vector<std::string>& VariantNames() {
  static const std::vector<std::string> names = {
      "dodo",         "no_ankle_roll", "capsule_feet",  "long_arms",
      "arms_no_ankle_roll", "heavy_torso", "long_legs", "springs",       "rotated_base",
      "joint_friction", "spine",       "scaled_half",    "scaled_double", "mesh_feet",
      "soft_contacts", "straight_legs"};
  return names;
}

// The folder the variants are generated into (once per test program).
const std::string& VariantsDir() {
  static const std::string dir = [] {
    const std::string out =
        (std::filesystem::temp_directory_path() / ("poise_variants_" + std::to_string(getpid())))
            .string();
    const testing::Outcome o = testing::Shell("/usr/bin/python3 " +
                                              testing::SourcePath("scripts/make_variants.py") +
                                              " " + out);
    EXPECT_EQ(o.code, 0) << o.output;
    return out;
  }();
  return dir;
}

// The variant's config as robot init writes it, next to its model.
config::RobotConfig InitConfig(const std::string& name) {
  const std::string dir = VariantsDir() + "/" + name;
  const std::string yaml = mujoco::InitialConfig(dir + "/" + name + ".xml", name + ".xml");
  io::WriteTextFile(dir + "/" + name + ".yaml", yaml);
  return config::LoadRobotConfig(dir + "/" + name + ".yaml");
}

class Variant : public ::testing::TestWithParam<std::string> {};

TEST_P(Variant, ChecksStandsAndRecoversFromPushes) {
  const config::RobotConfig config = InitConfig(GetParam());
  const mujoco::RobotReport report = mujoco::CheckRobot(config);
  for (const mujoco::Finding& p : report.problems) ADD_FAILURE() << "robot check: " << p.message;

  const mujoco::Robot robot(config);
  const control::Preset preset = sim::FindPreset(robot, "qp");
  RunOptions options;
  options.duration = kStandTime;
  Runner runner(robot, preset, options);
  const RunSummary s = runner.Run();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time << " s";
  EXPECT_LT(s.max_com_error, kMaxComError);
  EXPECT_LT(s.max_foot_slip, kMaxSlip);
  EXPECT_EQ(s.saturated_ticks, 0);

  const SettledStance stance = MeasureSettledStance(robot, preset);
  const std::vector<Eigen::Vector3d> directions = {
      Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
      Eigen::Vector3d(0, -1, 0)};
  for (const double T : {0.1, 1.0}) {
    for (int k = 0; k < kPushDirections; ++k) {
      const Eigen::Vector3d& dir = directions[k];
      PushTrial trial;
      trial.direction = dir;
      trial.duration = T;
      const double bound = stance.ForceBound(dir, T);
      ASSERT_GT(bound, 0);
      const TrialOutcome o =
          RunPushTrial(robot, preset, trial, kPushShare * bound, TrialCriteria{});
      EXPECT_TRUE(o.recovered) << "push " << kPushShare * bound << " N along ("
                               << dir.transpose() << ") for " << T << " s: " << o.failure;
    }
  }
}

// The variant's notes of one kind: robot check runs clean and gives one per foot (left and
// right), each message holding every one of `words`; Dodo's config gets none of that kind.
void ExpectOneNotePerFoot(const std::string& variant, mujoco::CheckItem item,
                          const std::vector<std::string>& words) {
  const mujoco::RobotReport report = mujoco::CheckRobot(InitConfig(variant));
  EXPECT_TRUE(report.problems.empty());
  int named = 0;
  for (const mujoco::Finding& n : report.notes) {
    if (n.item != item) continue;
    EXPECT_TRUE(n.subject == "left" || n.subject == "right") << n.subject;
    for (const std::string& w : words) EXPECT_NE(n.message.find(w), std::string::npos) << n.message;
    ++named;
  }
  EXPECT_EQ(named, 2);
  const mujoco::RobotReport dodo = mujoco::CheckRobot(InitConfig("dodo"));
  for (const mujoco::Finding& n : dodo.notes) EXPECT_NE(n.item, item);
}

// Mesh feet also get a note: robot check says which feet are meshes and what to add.
TEST(MeshFeet, RobotCheckNamesEachMeshFoot) {
  ExpectOneNotePerFoot("mesh_feet", mujoco::CheckItem::kMeshSole, {"box"});
}

// Legs without ankle roll get a note per foot naming its five joints.
TEST(NoAnkleRoll, RobotCheckNamesEachFiveJointLeg) {
  ExpectOneNotePerFoot("no_ankle_roll", mujoco::CheckItem::kFewLegJoints,
                       {"driven by 5 actuated joints", "ankle_pitch"});
}

// Weak ankles (the spine variant's 0.8 N m) get a note that the torque limits stop the centre
// of pressure short of the soles' edge, and the push bound shrinks by that share; Dodo's
// 9 N m ankles reach the edge.
TEST(Spine, WeakAnklesShortenTheReachTheBoundCountsWith) {
  const auto reach_note = [](const std::string& variant) {
    const mujoco::RobotReport report = mujoco::CheckRobot(InitConfig(variant));
    EXPECT_TRUE(report.problems.empty());
    for (const mujoco::Finding& n : report.notes) {
      if (n.item == mujoco::CheckItem::kActuationReach) return n.message;
    }
    return std::string();
  };
  EXPECT_NE(reach_note("spine").find("+x"), std::string::npos);
  EXPECT_EQ(reach_note("dodo"), "");
  // at the settled stance: 2 x 0.8 N m of ankle pitch hold about half of what the soles do
  const mujoco::Robot robot(InitConfig("spine"));
  const SettledStance stance = MeasureSettledStance(robot, sim::FindPreset(robot, "qp"));
  const double share = stance.ActuationShare(Eigen::Vector2d::UnitX());
  EXPECT_GT(share, 0.3);
  EXPECT_LT(share, 0.7);
}

INSTANTIATE_TEST_SUITE_P(Generated, Variant, ::testing::ValuesIn(VariantNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace poise::sim
