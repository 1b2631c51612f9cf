// MuJoCo's errors become a clear message and an exit (its default waits on stdin); loading
// and simulating Dodo raises no MuJoCo warning.

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "poise/mujoco/error_handlers.h"
#include "poise/mujoco/model.h"
#include "support/paths.h"

namespace poise::mujoco {
namespace {

TEST(MujocoHandlers, ErrorPrintsAndExits) {
  InstallMujocoHandlers();
  EXPECT_EXIT(mju_error("something broke"), ::testing::ExitedWithCode(kMujocoErrorExitCode),
              "poise: MuJoCo error: something broke");
}

TEST(MujocoHandlers, WarningIsCounted) {
  InstallMujocoHandlers();
  const int before = MujocoWarningCount();
  mju_warning("a test warning");
  EXPECT_EQ(MujocoWarningCount(), before + 1);
  EXPECT_EQ(LastMujocoWarning(), "a test warning");
}

TEST(DodoModel, LoadsAndSimulatesWithoutWarnings) {
  const int before = MujocoWarningCount();
  ModelPtr m = LoadModel(testing::SourcePath("models/dodo/dodo.xml"));
  DataPtr d = MakeData(m.get());
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "stand");
  ASSERT_GE(key, 0);
  mj_resetDataKeyframe(m.get(), d.get(), key);
  for (int i = 0; i < 1000; ++i) mj_step(m.get(), d.get());  // 1 s with zero torque: a fall
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "warning " << w;
  EXPECT_EQ(MujocoWarningCount(), before);
}

}  // namespace
}  // namespace poise::mujoco
