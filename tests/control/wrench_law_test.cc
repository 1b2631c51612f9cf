// Step 1: the desired COM wrench (report eq. 3-5) on the hand-built biped.

#include "poise/control/wrench_law.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "control/fictitious_biped.h"
#include "poise/control/preset.h"

namespace poise::control {
namespace {

// K (p_d - p) and D v of O(1e4) gains and O(0.1) offsets: a few roundings of ~1e3 N.
constexpr double kLinearTol = 1e-10;
// the spring torque's closed form -k sin(theta) a: rounding of the quaternion product, per
// unit gain (see tests/math/rotation_test.cc).
constexpr double kSpringTol = 1e-12;

class WrenchLawTest : public ::testing::TestWithParam<Preset> {
 protected:
  void SetUp() override {
    state_ = testing::MakeBipedState(info_, rng_);
    targets_.p_WCom = state_.p_WCom;
    targets_.q_WB = state_.q_WB;
  }
  double Weight() const { return info_.mass * info_.gravity; }

  std::mt19937 rng_{51};
  RobotInfo info_ = testing::MakeBipedInfo();
  RobotState state_;
  BalanceTargets targets_;
};

TEST_P(WrenchLawTest, AtTargetAtRestIsGravityCompensation) {
  const Vector6d F_d = DesiredComWrench(info_, GetParam().wrench, targets_, state_);
  Vector6d expected;
  expected << 0, 0, Weight(), 0, 0, 0;
  EXPECT_EQ(F_d, expected);
}

TEST_P(WrenchLawTest, ComOffsetGivesSpringForce) {
  const Preset& p = GetParam();
  const Eigen::Vector3d e(0.03, -0.02, 0.01);
  state_.p_WCom = targets_.p_WCom + e;
  const Vector6d F_d = DesiredComWrench(info_, p.wrench, targets_, state_);
  const Eigen::Vector3d extra = F_d.head<3>() - Weight() * Eigen::Vector3d::UnitZ();
  EXPECT_LT((extra - p.wrench.K_t.cwiseProduct(-e)).norm(), kLinearTol) << extra.transpose();
  // every component opposes the offset
  EXPECT_LT(extra.dot(e), 0.0);
  EXPECT_EQ(F_d.tail<3>(), Eigen::Vector3d::Zero());
}

TEST_P(WrenchLawTest, VelocityGivesDamping) {
  const Preset& p = GetParam();
  state_.v_WCom = Eigen::Vector3d(0.4, -0.3, 0.2);
  state_.w_WB = Eigen::Vector3d(-0.5, 0.7, 0.1);
  targets_.w_WB = Eigen::Vector3d(0.1, 0.2, -0.3);
  const Vector6d F_d = DesiredComWrench(info_, p.wrench, targets_, state_);
  const Eigen::Vector3d extra = F_d.head<3>() - Weight() * Eigen::Vector3d::UnitZ();
  EXPECT_LT((extra + p.wrench.D_t.cwiseProduct(state_.v_WCom)).norm(), kLinearTol);
  EXPECT_LT((F_d.tail<3>() + p.wrench.D_r.cwiseProduct(state_.w_WB - targets_.w_WB)).norm(), kLinearTol);
}

// A moving COM target (a schedule's crouch): its acceleration is fed forward as m a_d and its
// velocity through the damper, D_t (v_d - v); at the moving target with its velocity the
// force is m (g e_z + a_d) exactly.
TEST_P(WrenchLawTest, MovingTargetFeedsItsVelocityAndAccelerationForward) {
  const Preset& p = GetParam();
  targets_.v_WCom = Eigen::Vector3d(0.05, -0.02, -0.24);
  targets_.a_WCom = Eigen::Vector3d(0.3, 0.1, -1.96);
  state_.v_WCom = Eigen::Vector3d(0.1, 0.0, -0.1);
  const Vector6d F_d = DesiredComWrench(info_, p.wrench, targets_, state_);
  const Eigen::Vector3d expected = info_.mass * (info_.gravity * Eigen::Vector3d::UnitZ() + targets_.a_WCom) +
                                   p.wrench.D_t.cwiseProduct(targets_.v_WCom - state_.v_WCom);
  EXPECT_LT((F_d.head<3>() - expected).norm(), kLinearTol) << F_d.head<3>().transpose();
  state_.v_WCom = targets_.v_WCom;
  const Vector6d on_track = DesiredComWrench(info_, p.wrench, targets_, state_);
  EXPECT_LT((on_track.head<3>() - info_.mass * (info_.gravity * Eigen::Vector3d::UnitZ() + targets_.a_WCom)).norm(),
            kLinearTol);
}

// base rolled by theta about x from the target: m = -K_r,x sin(theta) e_x (isotropic K_r in
// every built-in preset).
TEST_P(WrenchLawTest, RolledBaseGivesRestoringMoment) {
  const Preset& p = GetParam();
  ASSERT_EQ(p.wrench.K_r, Eigen::Vector3d::Constant(p.wrench.K_r.x()));
  for (double theta : {-0.2, -0.05, 0.05, 0.2}) {
    state_.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()));
    const Vector6d F_d = DesiredComWrench(info_, p.wrench, targets_, state_);
    EXPECT_LT(F_d(3) * theta, 0.0) << "theta " << theta;
    EXPECT_NEAR(F_d(3), -p.wrench.K_r.x() * std::sin(theta), kSpringTol * p.wrench.K_r.x());
    EXPECT_NEAR(F_d(4), 0.0, kSpringTol * p.wrench.K_r.x());
    EXPECT_NEAR(F_d(5), 0.0, kSpringTol * p.wrench.K_r.x());
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinPresets, WrenchLawTest, ::testing::ValuesIn(BuiltinPresets()),
                         [](const ::testing::TestParamInfo<Preset>& param) {
                           return testing::TestName(param.param);
                         });

}  // namespace
}  // namespace poise::control
