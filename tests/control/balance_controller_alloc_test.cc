// BalanceController::Compute does not touch the heap once running (STYLE: the per-step path
// does not allocate). This file replaces the global allocation functions with counting
// versions, so it is an executable of its own.
//
// Eigen allocates its dynamic matrices with std::malloc, not operator new, so counting only
// operator new would miss the likeliest source: malloc, calloc and realloc are interposed
// too and forwarded to glibc's __libc_* entry points.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "control/fictitious_biped.h"
#include "poise/control/balance_controller.h"
#include "poise/control/preset.h"

#include "support/allocation_counter.h"

namespace poise::control {
namespace {

using testing::AllocationCounter;
constexpr bool kCounting = testing::kCountingAllocations;
using testing::kNotCounted;

// The counter sees both allocation paths, so the tests below can fail.
TEST(AllocationCounterTest, SeesOperatorNewAndEigenMalloc) {
  if (!kCounting) GTEST_SKIP() << kNotCounted;
  volatile int n = 100;
  {
    AllocationCounter counter;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);  // std::malloc inside Eigen
    v(0) = 1.0;
    const long count = counter.Stop();
    EXPECT_EQ(count, 1);
    EXPECT_EQ(v.sum(), 1.0);
  }
  {
    AllocationCounter counter;
    void* p = ::operator new(static_cast<std::size_t>(n));
    const long count = counter.Stop();
    ::operator delete(p);
    EXPECT_EQ(count, 1);
  }
}

// The state `ticks` control ticks (1 ms) after base, perturbed: consecutive ticks, so the
// inverse dynamics differences its Jacobians as in a run.
RobotState Perturbed(const RobotState& base, std::mt19937& rng, int ticks) {
  RobotState s = base;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  s.time += 0.001 * ticks;
  s.p_WCom += Eigen::Vector3d(0.03 * u(rng), 0.03 * u(rng), 0.02 * u(rng));
  s.v_WCom = Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitX()));
  s.w_WB = Eigen::Vector3d(u(rng), u(rng), u(rng));
  for (int k = 0; k < s.v_joint.size(); ++k) s.v_joint(k) = u(rng);
  return s;
}

class ComputeAllocationTest : public ::testing::TestWithParam<Preset> {
 protected:
  std::mt19937 rng_{91};
  RobotInfo info_ = testing::MakeBipedInfo();
  SettleConfig settle_ = SettleConfig{0.2, 50.0, 1.0};
};

// After the first balance tick, further ticks (new states, the same contacts) allocate
// nothing.
TEST_P(ComputeAllocationTest, SecondBalanceTickDoesNotAllocate) {
  if (!kCounting) GTEST_SKIP() << kNotCounted;
  BalanceController controller(info_, GetParam(), settle_);
  Command cmd = controller.MakeCommand();
  const RobotState first = testing::MakeBipedState(info_, rng_);
  const RobotState second = Perturbed(first, rng_, 1);
  const RobotState third = Perturbed(first, rng_, 2);
  controller.Compute(first, &cmd);
  ASSERT_EQ(cmd.phase, Phase::kBalance);
  long count = 0;
  {
    AllocationCounter counter;
    controller.Compute(second, &cmd);
    controller.Compute(third, &cmd);
    count = counter.Stop();
  }
  EXPECT_EQ(cmd.status, ControlStatus::kOk);
  EXPECT_EQ(count, 0) << "heap allocations in two Compute() calls of preset " << GetParam().name;
}

// The settle phase allocates nothing either.
TEST_P(ComputeAllocationTest, SettleTickDoesNotAllocate) {
  if (!kCounting) GTEST_SKIP() << kNotCounted;
  BalanceController controller(info_, GetParam(), settle_);
  Command cmd = controller.MakeCommand();
  RobotState s = testing::MakeBipedState(info_, rng_);
  s.time = 0.0;
  controller.Compute(s, &cmd);
  s.time = 0.1;
  s.q_joint.array() += 0.1;
  long count = 0;
  {
    AllocationCounter counter;
    controller.Compute(s, &cmd);
    count = counter.Stop();
  }
  EXPECT_EQ(cmd.phase, Phase::kSettle);
  EXPECT_EQ(count, 0);
}

// A foot lifting or landing changes the number of active contacts; the distributors keep a
// workspace for each, sized at construction, so this must not allocate either, nor do a
// contact schedule's load limits, COM offset and swing references.
TEST_P(ComputeAllocationTest, ChangingActiveContactsDoesNotAllocate) {
  if (!kCounting) GTEST_SKIP() << kNotCounted;
  BalanceController controller(info_, GetParam(), settle_);
  Command cmd = controller.MakeCommand();
  const RobotState first = testing::MakeBipedState(info_, rng_);
  controller.Compute(first, &cmd);
  std::vector<RobotState> ticks;
  int tick = 0;
  for (int pattern : {1, 2, 0, 3, 1}) {  // bit i: contact i active
    RobotState s = Perturbed(first, rng_, ++tick);
    s.contacts[0].active = (pattern & 1) != 0;
    s.contacts[1].active = (pattern & 2) != 0;
    // a one-foot schedule's load limit on a foot that is still active
    s.contacts[1].max_normal_force = pattern == 3 ? 5.0 : s.contacts[1].max_normal_force;
    ticks.push_back(s);
  }
  FootReference swing;
  swing.swing = true;
  swing.offset = Eigen::Vector3d(0, 0, 0.02);
  long count = 0;
  {
    AllocationCounter counter;
    for (const RobotState& s : ticks) {
      // and its references: the COM target moved, the lifted foot swinging
      controller.SetComOffset(Eigen::Vector3d(0.01, 0.02, 0));
      controller.SetFootReference(1, s.contacts[1].active ? FootReference{} : swing);
      controller.Compute(s, &cmd);
    }
    count = counter.Stop();
  }
  EXPECT_EQ(count, 0) << "heap allocations over contact changes, preset " << GetParam().name;
}

// the built-in presets, and qp with the capture-point law switched on
std::vector<Preset> PresetsUnderTest() {
  std::vector<Preset> presets = BuiltinPresets();
  Preset dcm = FindBuiltinPreset("qp");
  dcm.name = "qp-capture-point";
  dcm.capture_point->gain = 20.0;
  presets.push_back(dcm);
  return presets;
}

INSTANTIATE_TEST_SUITE_P(BuiltinPresets, ComputeAllocationTest,
                         ::testing::ValuesIn(PresetsUnderTest()),
                         [](const ::testing::TestParamInfo<Preset>& param) {
                           return testing::TestName(param.param);
                         });

}  // namespace
}  // namespace poise::control
