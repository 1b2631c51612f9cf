// A keyframe with straight legs (poise/mujoco/leg_bend.h): Dodo with its knees at their stops
// is singular, and the robot poise builds from it stands bent, its soles where the keyframe
// put them; Dodo's own bent keyframe is left as it is.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "poise/config/robot_config.h"
#include "poise/mujoco/leg_bend.h"
#include "poise/mujoco/robot.h"
#include "support/paths.h"
#include "support/straight_dodo.h"

namespace poise::mujoco {
namespace {

TEST(LegBend, ABentKeyframeStaysAsItIs) {
  const Robot dodo(config::LoadRobotConfig(testing::DodoConfig()));
  const double l = dodo.leg().length;
  EXPECT_EQ(dodo.leg_bend().drop, 0.0);
  // Dodo's knees at 0.6 rad: 0.11 of its leg's length, well above the singular 0.02
  EXPECT_GT(dodo.leg_bend().lever, 0.1 * l);
  EXPECT_EQ(dodo.leg_bend().lever_after, dodo.leg_bend().lever);
}

TEST(LegBend, StraightLegsAreBentWithTheSolesKept) {
  const Robot robot(config::LoadRobotConfig(testing::StraightLeggedDodoConfig()));
  const mjModel* m = robot.model();
  const LegBend& bend = robot.leg_bend();
  // (the leg's length is measured along its joints' anchors: the same straight or bent)
  const double l = robot.leg().length;
  EXPECT_LT(bend.lever, 1e-6 * l);  // singular
  EXPECT_GE(bend.lever_after, kMinLever * l);
  EXPECT_GT(bend.drop, 0.0);
  EXPECT_LE(bend.drop, kMaxBendDrop * l + 1e-12);
  // the keyframe as the model has it (straight, stood on the floor) against the stance poise
  // starts in: the base lower by the drop, level, over the same soles
  DataPtr straight = MakeData(m);
  mj_resetDataKeyframe(m, straight.get(), robot.keyframe());
  straight->qpos[2] -= robot.floor_offset();
  mj_forward(m, straight.get());
  DataPtr bent = MakeData(m);
  robot.ResetToKeyframe(bent.get());
  EXPECT_NEAR(straight->qpos[2] - bent->qpos[2], bend.drop, 1e-9);
  for (int k = 3; k < 7; ++k) EXPECT_NEAR(bent->qpos[k], straight->qpos[k], 1e-12);
  for (int i = 0; i < 2; ++i) {
    // the Gauss-Newton's tolerance: 1e-7 m and rad
    EXPECT_LT((robot.ContactPosition(bent.get(), i) - robot.ContactPosition(straight.get(), i)).norm(), 1e-6);
    const Eigen::AngleAxisd turn(robot.ContactRotation(bent.get(), i) *
                                 robot.ContactRotation(straight.get(), i).transpose());
    EXPECT_LT(turn.angle(), 1e-6);
  }
  // the knees bent forward, away from their stops at 0, and within their ranges
  for (const char* knee : {"l_knee", "r_knee"}) {
    const int j = mj_name2id(m, mjOBJ_JOINT, knee);
    ASSERT_GE(j, 0);
    const double q = bent->qpos[m->jnt_qposadr[j]];
    EXPECT_GT(q, 0.2) << knee;
    EXPECT_LE(q, m->jnt_range[2 * j + 1]) << knee;
  }
  // the posture the controller returns to is the bent one
  const int knee = mj_name2id(m, mjOBJ_JOINT, "l_knee");
  for (int k = 0; k < robot.info().nu; ++k) {
    if (robot.info().actuated_dof[k] == m->jnt_dofadr[knee]) {
      EXPECT_EQ(robot.info().q_home(k), bent->qpos[m->jnt_qposadr[knee]]);
    }
  }
}

}  // namespace
}  // namespace poise::mujoco
