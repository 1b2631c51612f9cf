// Whole-body inverse dynamics (step 3): the torques it returns satisfy the equations it
// states, the foot hold and the posture reference act as documented.

#include "poise/control/inverse_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "fictitious_biped.h"
#include "poise/control/preset.h"

namespace poise::control {
namespace {

// Double support on the biped is square (an LU solve, exact to rounding), and its entries
// are O(1)-O(100): the equations hold to ~1e-8 of the right-hand side's scale.
constexpr double kEquationRelTol = 1e-7;

class InverseDynamicsTest : public ::testing::Test {
 protected:
  InverseDynamicsTest() {
    state_ = testing::MakeBipedState(info_, rng_);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < info_.nv; ++i) state_.v(i) = 0.3 * u(rng_);
    for (int k = 0; k < info_.nu; ++k) state_.v_joint(k) = state_.v(6 + k);
    wrenches_ = testing::RandomMatrix(rng_, 12, 1, 20.0);
    wrenches_(2) = wrenches_(8) = 0.5 * testing::kBipedMass * info_.gravity;
    preset_ = FindBuiltinPreset("qp");
    preset_.torques.joint_damping = 0;  // the equations below are those of the dynamics alone
  }

  // M vdot + h - sum J^T F - tau: zero on every row when tau and vdot satisfy the dynamics
  Eigen::VectorXd DynamicsResidual(const Eigen::VectorXd& vdot, const Eigen::VectorXd& tau,
                                   const Eigen::VectorXd& F) const {
    Eigen::VectorXd r = state_.M * vdot + state_.h - tau;
    for (int c = 0; c < 2; ++c) r -= state_.contacts[c].J_WC.transpose() * F.segment<6>(6 * c);
    return r;
  }

  std::mt19937 rng_{23};
  RobotInfo info_ = testing::MakeBipedInfo();
  RobotState state_;
  Eigen::VectorXd wrenches_;
  Preset preset_;
};

TEST_F(InverseDynamicsTest, TorquesSatisfyTheDynamicsWithTheFeetHeld) {
  InverseDynamics id(info_);
  id.Capture(state_);  // the feet are at their hold poses: zero pose error
  Eigen::VectorXd tau(info_.nv);
  id.Compute(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_, wrenches_, &tau);
  const Eigen::VectorXd& vdot = id.accelerations();
  const double scale = state_.h.norm() + wrenches_.norm();
  // the free base is not actuated: tau is zero there, and the accelerations meet the base's
  // equations; the actuated rows are what the dynamics need (tau is built from them)
  EXPECT_EQ(tau.head<6>().norm(), 0.0);
  EXPECT_LT(DynamicsResidual(vdot, tau, wrenches_).norm(), kEquationRelTol * scale);
  // each held foot accelerates by -kd times its velocity (first tick: no Jdot v term)
  for (int c = 0; c < 2; ++c) {
    const Vector6d v = state_.contacts[c].J_WC * state_.v;
    const Vector6d a = state_.contacts[c].J_WC * vdot;
    EXPECT_LT((a + preset_.torques.inverse_dynamics.foot_hold_kd * v).norm(), kEquationRelTol * scale) << "contact " << c;
  }
}

TEST_F(InverseDynamicsTest, HoldPullsADisplacedFootBack) {
  InverseDynamics id(info_);
  id.Capture(state_);
  state_.v.setZero();
  state_.v_joint.setZero();
  const Eigen::Vector3d offset(0.01, -0.004, 0.002);
  state_.contacts[0].p_WC += offset;
  // and a small yaw of the right foot
  const double yaw = 0.02;
  state_.contacts[1].R_WC = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
  Eigen::VectorXd tau(info_.nv);
  id.Compute(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_, wrenches_, &tau);
  const Vector6d a_left = state_.contacts[0].J_WC * id.accelerations();
  const Vector6d a_right = state_.contacts[1].J_WC * id.accelerations();
  const double tol = kEquationRelTol * (state_.h.norm() + wrenches_.norm());
  EXPECT_LT((a_left.head<3>() + preset_.torques.inverse_dynamics.foot_hold_kp * offset).norm(), tol);
  EXPECT_LT(a_left.tail<3>().norm(), tol);
  EXPECT_LT(a_right.head<3>().norm(), tol);
  EXPECT_LT((a_right.tail<3>() - Eigen::Vector3d(0, 0, -preset_.torques.inverse_dynamics.foot_hold_kp * yaw)).norm(), tol);
}

// On one foot the equations leave the free leg's 6 dofs open: the accelerations are the
// posture reference's nearest solution, so their difference from it is orthogonal to the
// null space of the equations.
TEST_F(InverseDynamicsTest, OneFootFollowsThePostureReferenceInTheNullSpace) {
  InverseDynamics id(info_);
  id.Capture(state_);
  state_.contacts[1].active = false;
  wrenches_.segment<6>(6).setZero();
  for (int k = 0; k < info_.nu; ++k) state_.q_joint(k) += 0.05 * (k % 3 - 1);
  Eigen::VectorXd tau(info_.nv);
  id.Compute(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_, wrenches_, &tau);
  const Eigen::VectorXd& vdot = id.accelerations();
  Eigen::VectorXd vdot_ref = Eigen::VectorXd::Zero(info_.nv);
  for (int k = 0; k < info_.nu; ++k) {
    vdot_ref(6 + k) = preset_.torques.inverse_dynamics.posture_kp * (info_.q_home(k) - state_.q_joint(k)) -
                      preset_.torques.inverse_dynamics.posture_kd * state_.v_joint(k);
  }
  // the equations: 6 base rows and the left foot's 6 rows
  Eigen::MatrixXd A(12, info_.nv);
  A.topRows<6>() = state_.M.topRows<6>();
  A.bottomRows<6>() = state_.contacts[0].J_WC;
  const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(A).kernel();
  ASSERT_EQ(N.cols(), 6);
  const double scale = vdot_ref.norm() + state_.h.norm();
  // not square: the regularised least squares meets the equations to about eps / sigma^2
  // of its equilibrated rows (sigma_min^2 > 0.01 on Dodo's legs)
  const double tol = 100 * kInverseDynamicsRegularisation * scale;
  EXPECT_LT((N.transpose() * (vdot - vdot_ref)).norm(), tol);
  EXPECT_LT(DynamicsResidual(vdot, tau, wrenches_).head<6>().norm(), tol);
  // and the free leg does move towards the posture: not the zero solution
  EXPECT_GT((N.transpose() * vdot).norm(), 0.1 * (N.transpose() * vdot_ref).norm());
}

// A lifted foot with a swing reference keeps its rows: it accelerates towards its captured
// pose plus the offset, with the offset's velocity fed forward, and carries no wrench
// (its columns of the torque map are zero).
TEST_F(InverseDynamicsTest, SwingFootFollowsItsReferenceWithoutLoad) {
  InverseDynamics id(info_);
  id.Capture(state_);
  state_.contacts[1].active = false;
  wrenches_.segment<6>(6).setZero();
  FootReference lift;
  lift.swing = true;
  lift.offset = Eigen::Vector3d(0, 0, 0.03);
  lift.velocity = Eigen::Vector3d(0, 0, 0.1);
  id.SetFootReference(1, lift);
  Eigen::VectorXd tau(info_.nv);
  id.Compute(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_, wrenches_, &tau);
  const Vector6d v = state_.contacts[1].J_WC * state_.v;
  const Vector6d a = state_.contacts[1].J_WC * id.accelerations();
  Vector6d expected;
  expected.head<3>() = preset_.torques.inverse_dynamics.foot_hold_kp * lift.offset +
                       preset_.torques.inverse_dynamics.foot_hold_kd * (lift.velocity - v.head<3>());
  expected.tail<3>() = -preset_.torques.inverse_dynamics.foot_hold_kd * v.tail<3>();
  const double scale = state_.h.norm() + wrenches_.norm() + expected.norm();
  EXPECT_LT((a - expected).norm(), kEquationRelTol * scale) << a.transpose();
  EXPECT_EQ(id.T().middleCols<6>(6).norm(), 0.0);
  EXPECT_LT(DynamicsResidual(id.accelerations(), tau, wrenches_).head<6>().norm(),
            kEquationRelTol * scale);
  // and without swing the same foot has no rows: the posture term decides (test above)
  id.SetFootReference(1, FootReference{});
  id.Compute(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_, wrenches_, &tau);
  const Vector6d a_free = state_.contacts[1].J_WC * id.accelerations();
  EXPECT_GT((a_free - expected).norm(), 0.1 * expected.norm());
}

// The moment a swinging leg takes from the robot's angular momentum: for a foot whose
// reference accelerates, at rest, it is the centroidal angular momentum rate of the leg's
// joint accelerations that give the foot that acceleration with the base still,
// (M_w - M_wv M_vv^-1 M_v) vdot in W. Legs here: dofs 6-11 move the left foot only, 12-17
// the right one (the biped's Jacobians are otherwise random).
TEST_F(InverseDynamicsTest, SwingMomentumRateIsTheLegsShareWithTheBaseStill) {
  state_.v.setZero();
  state_.v_joint.setZero();
  state_.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 2; ++c) {
    auto leg = state_.contacts[c].J_WC.middleCols<6>(6 + 6 * c);
    auto other = state_.contacts[c].J_WC.middleCols<6>(12 - 6 * c);
    // a well-conditioned leg (singular values within about 0.3-0.7): the solver's
    // regularisation (kSwingLegRegularisation) then bends the solution by < 1e-5
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) leg(i, j) = (i == j ? 0.5 : 0.0) + 0.03 * u(rng_);
    }
    other.setZero();
  }
  InverseDynamics id(info_);
  id.Capture(state_);
  id.Prepare(preset_.torques.inverse_dynamics, 0.0, state_);
  EXPECT_EQ(id.swing_momentum_rate(), Eigen::Vector3d::Zero());  // no swing
  state_.contacts[1].active = false;
  FootReference swing;
  swing.swing = true;
  swing.acceleration = Eigen::Vector3d(2.0, -1.0, 3.0);  // m/s^2, the foot at its reference
  id.SetFootReference(1, swing);
  id.Prepare(preset_.torques.inverse_dynamics, 0.0, state_);
  // independently: the right leg's accelerations by an exact solve, the base and the other
  // leg still, and the momentum rate from M vdot's base rows
  Vector6d a;
  a << swing.acceleration, Eigen::Vector3d::Zero();
  Eigen::VectorXd vdot = Eigen::VectorXd::Zero(info_.nv);
  vdot.segment<6>(12) = state_.contacts[1].J_WC.middleCols<6>(12).fullPivLu().solve(a);
  const Eigen::VectorXd h = state_.M * vdot;
  const Eigen::Vector3d body =
      h.segment<3>(3) - state_.M.block<3, 3>(3, 0) * state_.M.block<3, 3>(0, 0).inverse() * h.head<3>();
  const Eigen::Vector3d expected = state_.q_WB.toRotationMatrix() * body;
  ASSERT_GT(expected.norm(), 0.1);  // not vacuous
  EXPECT_LT((id.swing_momentum_rate() - expected).norm(), 1e-5 * expected.norm())
      << id.swing_momentum_rate().transpose() << " vs " << expected.transpose();
  // a lifted foot that only hangs there (no reference acceleration, at rest): none
  id.SetFootReference(1, FootReference{true, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero()});
  id.Prepare(preset_.torques.inverse_dynamics, 0.0, state_);
  EXPECT_LT(id.swing_momentum_rate().norm(), 1e-12);
}

// tau is affine in the wrenches: t0 + T F equals a fresh computation for any F, and the
// preset's joint damping enters t0 as -d v on the actuated rows.
TEST_F(InverseDynamicsTest, TorqueMapIsAffineInTheWrenchesWithDampingInT0) {
  InverseDynamics id(info_);
  id.Capture(state_);
  id.Prepare(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_);
  const Eigen::VectorXd t0 = id.t0();
  const Eigen::MatrixXd T = id.T();
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd F = testing::RandomMatrix(rng_, 12, 1, 30.0);
    Eigen::VectorXd tau(info_.nv);
    InverseDynamics fresh(info_);
    fresh.Capture(state_);
    fresh.Compute(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_, F, &tau);
    EXPECT_LT((tau - (t0 + T * F)).norm(), 1e-9 * tau.norm()) << "trial " << trial;
  }
  Preset damped = preset_;
  damped.torques.joint_damping = 0.3;
  InverseDynamics with_damping(info_);
  with_damping.Capture(state_);
  with_damping.Prepare(damped.torques.inverse_dynamics, damped.torques.joint_damping, state_);
  for (int k = 0; k < info_.nu; ++k) {
    EXPECT_NEAR(with_damping.t0()(6 + k), t0(6 + k) - 0.3 * state_.v_joint(k), 1e-9) << k;
  }
}

// The dry-friction feed-forward: t0 gains share x f_j tanh(v_j / v_s) on each joint, in the
// direction it moves, and nothing when the share is 0 or the joint has no friction.
TEST_F(InverseDynamicsTest, DryFrictionIsFedForwardInTheDirectionOfMotion) {
  InverseDynamics plain(info_);
  plain.Capture(state_);
  plain.Prepare(preset_.torques.inverse_dynamics, preset_.torques.joint_damping, state_);
  RobotInfo with_friction = info_;
  with_friction.joint_friction = Eigen::VectorXd::Zero(info_.nu);
  for (int k = 0; k < info_.nu; ++k) with_friction.joint_friction(k) = k % 2 ? 0.8 : 0.0;
  InverseDynamicsGains gains = preset_.torques.inverse_dynamics;
  gains.friction_compensation = 0.5;
  InverseDynamics id(with_friction);
  id.Capture(state_);
  id.Prepare(gains, preset_.torques.joint_damping, state_);
  for (int k = 0; k < info_.nu; ++k) {
    const double expected = 0.5 * with_friction.joint_friction(k) *
                            std::tanh(state_.v_joint(k) / kFrictionSmoothingVelocity);
    // the same products on both sides: equal to rounding
    EXPECT_NEAR(id.t0()(6 + k) - plain.t0()(6 + k), expected, 1e-12) << k;
    if (k % 2) {
      EXPECT_GT(std::abs(expected), 0.01) << "a joint at rest: the test needs motion";
    }
  }
  // share 0: the friction is known but not fed forward
  gains.friction_compensation = 0;
  id.Prepare(gains, preset_.torques.joint_damping, state_);
  EXPECT_LT((id.t0() - plain.t0()).norm(), 1e-12);
  // a light joint: the feed-forward's slope at rest, f / v_s, is held to its damping cap
  // 0.5 M_jj / dt (1 g m^2 at 1 ms: 1 N m s/rad), so v_s grows to f / 1 = 0.8 rad/s
  with_friction.joint_inertia = Eigen::VectorXd::Constant(info_.nu, 1.0);
  with_friction.joint_inertia(1) = 0.002;
  with_friction.timestep = 0.001;
  InverseDynamics light(with_friction);
  light.Capture(state_);
  gains.friction_compensation = 1;
  light.Prepare(gains, preset_.torques.joint_damping, state_);
  InverseDynamics light_plain(with_friction);
  InverseDynamicsGains none = gains;
  none.friction_compensation = 0;
  light_plain.Capture(state_);
  light_plain.Prepare(none, preset_.torques.joint_damping, state_);
  const double v_s = 0.8 / (0.5 * 0.002 / 0.001);
  EXPECT_NEAR(light.t0()(7) - light_plain.t0()(7), 0.8 * std::tanh(state_.v_joint(1) / v_s), 1e-12);
  EXPECT_NEAR(light.t0()(9) - light_plain.t0()(9),
              0.8 * std::tanh(state_.v_joint(3) / kFrictionSmoothingVelocity), 1e-12);
}

}  // namespace
}  // namespace poise::control
