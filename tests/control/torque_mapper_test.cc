// Step 3: contact wrenches to joint torques (report eq. 14) and torques to actuator controls.

#include "poise/control/torque_mapper.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "control/fictitious_biped.h"
#include "poise/math/rotation.h"

namespace poise::control {
namespace {

// products of O(1) Jacobians with O(300) N wrenches, summed over a few terms: rounding of
// ~1e-13 N m; the free-body sums of the toy leg are of the same size.
constexpr double kTorqueTol = 1e-10;
// ctrl = tau / gear is one division: exact to an ulp of O(100).
constexpr double kCtrlTol = 1e-12;

// A planar leg with a floating base, moving in the x-z plane (hinges about world y):
//   base B at the hip H (free joint: v_B, w_B in W), thigh H -> K, shank K -> foot F.
// Point masses on the base (offset from H), at mid-thigh and at mid-shank; the foot contact
// frame sits at F. Velocity order: v_B (3), w_B (3), q1_dot (hip), q2_dot (knee).
struct Leg {
  double l1 = 0.3, l2 = 0.3;                          // link lengths, m
  double m_base = 8.0, m_thigh = 1.5, m_shank = 0.8;  // kg
  Eigen::Vector3d base_com_offset = Eigen::Vector3d::Zero();

  Eigen::Vector3d p_H = Eigen::Vector3d::Zero(), p_K, p_F;
  std::vector<Eigen::Vector3d> p_mass;  // base, thigh, shank point masses
  double Mass() const { return m_base + m_thigh + m_shank; }
  std::vector<double> Masses() const { return {m_base, m_thigh, m_shank}; }

  void Place(double q1, double q2, const Eigen::Vector3d& hip) {
    const Eigen::Vector3d down(0, 0, -1);
    const auto Ry = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()); };
    p_H = hip;
    p_K = p_H + Ry(q1) * (l1 * down);
    p_F = p_K + Ry(q1 + q2) * (l2 * down);
    p_mass = {p_H + base_com_offset, 0.5 * (p_H + p_K), 0.5 * (p_K + p_F)};
  }

  // Linear Jacobian (3 x 8) of a point p on body b (0 base, 1 thigh, 2 shank).
  Eigen::MatrixXd PointJacobian(const Eigen::Vector3d& p, int body) const {
    const Eigen::Vector3d a = Eigen::Vector3d::UnitY();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 8);
    J.leftCols<3>().setIdentity();
    J.middleCols<3>(3) = -math::Skew(p - p_H);  // w x (p - p_H)
    if (body >= 1) J.col(6) = a.cross(p - p_H);
    if (body >= 2) J.col(7) = a.cross(p - p_K);
    return J;
  }

  RobotState State() const {
    RobotState s;
    s.p_WCom.setZero();
    s.J_WCom.setZero(3, 8);
    const std::vector<double> m = Masses();
    for (int b = 0; b < 3; ++b) {
      s.p_WCom += m[b] / Mass() * p_mass[b];
      s.J_WCom += m[b] / Mass() * PointJacobian(p_mass[b], b);
    }
    ContactState foot;
    foot.p_WC = p_F;
    foot.J_WC.setZero(6, 8);
    foot.J_WC.topRows<3>() = PointJacobian(p_F, 2);
    foot.J_WC.block<3, 3>(3, 3).setIdentity();
    foot.J_WC(4, 6) = 1.0;  // hinge axes along world y
    foot.J_WC(4, 7) = 1.0;
    s.contacts = {foot};
    return s;
  }

  // Static joint torques from free bodies: the part of the leg beyond hinge j (pivot p_j,
  // axis a) is held by tau_j against the ground reaction (f; m) at F and its own weight:
  //   tau_j = -a . [(p_F - p_j) x f + m] + sum_{k beyond j} m_k g a . ((p_k - p_j) x e_z)
  Eigen::Vector2d StaticTorques(const Eigen::Vector3d& f, const Eigen::Vector3d& m,
                                double g) const {
    const Eigen::Vector3d a = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
    const std::vector<double> mk = Masses();
    const Eigen::Vector3d pivots[2] = {p_H, p_K};
    Eigen::Vector2d tau;
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector3d& p_j = pivots[j];
      tau(j) = -a.dot((p_F - p_j).cross(f) + m);
      for (int k = j + 1; k < 3; ++k) tau(j) += mk[k] * g * a.dot((p_mass[k] - p_j).cross(e_z));
    }
    return tau;
  }
};

// Crouched on massless legs: hip above the foot, q1 = theta, q2 = -2 theta. The weight
// M g e_z acts along H-F, so the hip carries nothing and the knee M g l sin(theta).
TEST(ContactWrenchesToTorquesTest, CrouchedLegHoldsWeightAtKnee) {
  Leg leg;
  leg.m_thigh = leg.m_shank = 0.0;
  const double g = 9.81;
  for (double theta : {0.1, 0.4, 0.8}) {
    leg.Place(theta, -2.0 * theta, Eigen::Vector3d(0.2, 0.0, 0.7));
    ASSERT_NEAR((leg.p_F - leg.p_H).x(), 0.0, kTorqueTol);  // foot under the hip
    const RobotState state = leg.State();
    Eigen::VectorXd F(6);
    F << 0, 0, leg.Mass() * g, 0, 0, 0;
    Eigen::VectorXd tau(8);
    ContactWrenchesToTorques(state, F, &tau);
    EXPECT_NEAR(tau(6), 0.0, kTorqueTol) << "theta " << theta;
    EXPECT_NEAR(tau(7), leg.Mass() * g * leg.l1 * std::sin(theta), kTorqueTol) << "theta " << theta;
    // the unactuated base rows balance: no net wrench about the COM is left over
    EXPECT_LT(tau.head<6>().norm(), kTorqueTol) << "theta " << theta;
  }
}

// The ground reaction that holds the leg in static equilibrium (sum f = M g e_z, no moment
// about the COM) gives the free-body joint torques, with massive links, in random poses.
TEST(ContactWrenchesToTorquesTest, MatchesFreeBodyStaticTorques) {
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double g = 9.81;
  int loaded = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Leg leg;
    leg.base_com_offset = Eigen::Vector3d(0.05 * u(rng), 0.02 * u(rng), 0.1 + 0.05 * u(rng));
    leg.Place(0.8 * u(rng), -0.2 - 1.0 * std::abs(u(rng)), Eigen::Vector3d(u(rng), u(rng), 0.6));
    const RobotState state = leg.State();
    // static: the ground carries the weight, and the moment (a centre of pressure shift)
    // that leaves no net moment about the COM
    const Eigen::Vector3d f(0.0, 0.0, leg.Mass() * g);
    const Eigen::Vector3d m = -(leg.p_F - state.p_WCom).cross(f);
    Eigen::VectorXd F(6);
    F << f, m;
    Eigen::VectorXd tau(8);
    ContactWrenchesToTorques(state, F, &tau);
    const Eigen::Vector2d expected = leg.StaticTorques(f, m, g);
    EXPECT_LT((tau.tail<2>() - expected).norm(), kTorqueTol)
        << "trial " << trial << ": " << tau.tail<2>().transpose() << " vs " << expected.transpose();
    EXPECT_LT(tau.head<6>().norm(), kTorqueTol) << "trial " << trial;
    if (expected.norm() > 1.0) ++loaded;
  }
  EXPECT_GT(loaded, 40);  // the poses really load the joints
}

// tau = J_WCom^T sum_i f_i - sum_i J_WC,i^T F_i on the biped's random Jacobians, summed
// here column by column.
TEST(ContactWrenchesToTorquesTest, MatchesExpandedFormulaOnRandomJacobians) {
  std::mt19937 rng(72);
  const RobotInfo info = testing::MakeBipedInfo();
  const RobotState state = testing::MakeBipedState(info, rng);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  Eigen::VectorXd F(12);
  for (int i = 0; i < 12; ++i) F(i) = u(rng);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(info.nv, 1e9);  // must be overwritten
  ContactWrenchesToTorques(state, F, &tau);
  for (int v = 0; v < info.nv; ++v) {
    double expected = 0.0;
    for (int i = 0; i < 2; ++i) {
      for (int r = 0; r < 3; ++r) expected += state.J_WCom(r, v) * F(6 * i + r);
      for (int r = 0; r < 6; ++r) expected -= state.contacts[i].J_WC(r, v) * F(6 * i + r);
    }
    EXPECT_NEAR(tau(v), expected, kTorqueTol) << "dof " << v;
  }
}

TEST(TorquesToControlsTest, DividesByGearClampsAndCountsSaturation) {
  const RobotInfo info = testing::MakeBipedInfo();
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(info.nv, 1e6);  // base rows: never read
  for (int k = 0; k < info.nu; ++k) {
    const int dof = info.actuated_dof[k];
    // k % 4: 0 inside, 1 above the range, 2 below it, 3 inside
    const double ctrl_target[4] = {0.5 * info.ctrl_max(k), 2.0 * info.ctrl_max(k),
                                   3.0 * info.ctrl_min(k), 0.9 * info.ctrl_min(k)};
    tau(dof) = ctrl_target[k % 4] * info.gear(k);
  }
  Eigen::VectorXd unclamped(info.nu), ctrl(info.nu);
  const int saturated = TorquesToControls(info, tau, &unclamped, &ctrl);
  EXPECT_EQ(saturated, 6);  // k % 4 in {1, 2}: 3 + 3 of 12
  for (int k = 0; k < info.nu; ++k) {
    const double u = tau(info.actuated_dof[k]) / info.gear(k);
    EXPECT_NEAR(unclamped(k), u, kCtrlTol) << "actuator " << k;
    const double expected = k % 4 == 1 ? info.ctrl_max(k) : k % 4 == 2 ? info.ctrl_min(k) : u;
    EXPECT_NEAR(ctrl(k), expected, kCtrlTol) << "actuator " << k;
    EXPECT_GE(ctrl(k), info.ctrl_min(k));
    EXPECT_LE(ctrl(k), info.ctrl_max(k));
  }
}

TEST(TorquesToControlsTest, ReadsTheActuatedDof) {
  RobotInfo info = testing::MakeBipedInfo();
  // a permuted actuator order: actuator k drives velocity 17 - k
  for (int k = 0; k < info.nu; ++k) info.actuated_dof[k] = 17 - k;
  Eigen::VectorXd tau(info.nv);
  for (int v = 0; v < info.nv; ++v) tau(v) = 0.1 * v;
  Eigen::VectorXd unclamped(info.nu), ctrl(info.nu);
  EXPECT_EQ(TorquesToControls(info, tau, &unclamped, &ctrl), 0);
  for (int k = 0; k < info.nu; ++k) {
    EXPECT_NEAR(ctrl(k), 0.1 * (17 - k) / info.gear(k), kCtrlTol) << "actuator " << k;
  }
}

}  // namespace
}  // namespace poise::control
