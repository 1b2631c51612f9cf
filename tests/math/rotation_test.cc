// Skew matrices and the quaternion torsional spring (report eq. 4), against closed forms
// and finite differences of its potential.

#include "poise/math/rotation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace poise::math {
namespace {

constexpr double kPi = 3.14159265358979323846;
// a cross product or a 3x3 matrix-vector product of O(1) entries: a few roundings of 1e-16.
constexpr double kProductTol = 1e-14;
// q q^-1 of a unit quaternion leaves eps at rounding level (~1e-16); times the gain k.
constexpr double kAtTargetTol = 1e-14;
// the closed form -k sin(theta) a: the error quaternion q_WB q_WD^-1 of a composed rotation
// is exact to a few roundings, so the torque matches to well below 1e-12 per unit gain.
constexpr double kClosedFormTol = 1e-12;
// acos near cos = +-1 loses accuracy as eps / sin(theta); angles here keep sin(theta) >= 0.1
// (or are exact endpoints), so the tilt is accurate to ~1e-15.
constexpr double kTiltTol = 1e-12;
// finite-difference step for V along world angular velocity, rad.
constexpr double kFdStep = 1e-4;
// central differences err by step^2 / 6 |V'''| with |V'''| <= a few |K|, plus rounding
// eps |V| / step ~ 1e-12 |K|: 10 step^2 |K| bounds both.
constexpr double kFdTolPerGain = 10.0 * kFdStep * kFdStep;

Eigen::Vector3d RandomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

Eigen::Quaterniond RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

Eigen::Vector3d RandomUnitAxis(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// V = 2 eps^T K eps of the error quaternion q_WB q_WD^-1 (the potential of report eq. 4).
double SpringPotential(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_WD,
                       const Eigen::Matrix3d& K) {
  const Eigen::Vector3d eps = (q_WB * q_WD.conjugate()).vec();
  return 2.0 * eps.dot(K * eps);
}

TEST(SkewTest, ProductEqualsCrossProduct) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d v = RandomVector(rng, 2.0);
    const Eigen::Vector3d w = RandomVector(rng, 2.0);
    EXPECT_LT((Skew(v) * w - v.cross(w)).norm(), kProductTol) << "trial " << trial;
  }
}

TEST(SkewTest, IsSkewSymmetric) {
  std::mt19937 rng(12);
  const Eigen::Vector3d v = RandomVector(rng, 2.0);
  EXPECT_EQ((Skew(v) + Skew(v).transpose()).norm(), 0.0);
  EXPECT_EQ(Skew(v) * v, Eigen::Vector3d::Zero());
}

TEST(OrientationSpringTest, ZeroAtTarget) {
  std::mt19937 rng(21);
  const double k = 100.0;
  const Eigen::Matrix3d K = k * Eigen::Matrix3d::Identity();
  EXPECT_EQ(
      OrientationSpringTorque(Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity(), K),
      Eigen::Vector3d::Zero());
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond q = RandomRotation(rng);
    EXPECT_LT(OrientationSpringTorque(q, q, K).norm(), kAtTargetTol * k) << "trial " << trial;
  }
}

// q_WB = exp(theta a) q_WD: eta = cos(theta/2), eps = sin(theta/2) a, so for K = k I
//   m = -2 eta k eps = -k sin(theta) a.
TEST(OrientationSpringTest, IsotropicClosedFormAndRestoring) {
  std::mt19937 rng(22);
  const double k = 37.0;
  const Eigen::Matrix3d K = k * Eigen::Matrix3d::Identity();
  std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 5; ++i) axes.push_back(RandomUnitAxis(rng));
  const std::vector<double> angles = {1e-3, 0.05, -0.05, 0.2, -0.4, 1.0};
  for (const Eigen::Vector3d& a : axes) {
    for (double theta : angles) {
      for (const Eigen::Quaterniond& q_WD : {Eigen::Quaterniond::Identity(), RandomRotation(rng)}) {
        const Eigen::Quaterniond q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, a)) * q_WD;
        const Eigen::Vector3d m = OrientationSpringTorque(q_WB, q_WD, K);
        const Eigen::Vector3d expected = -k * std::sin(theta) * a;
        EXPECT_LT((m - expected).norm(), kClosedFormTol * k)
            << "axis " << a.transpose() << " theta " << theta;
        // restoring: the torque opposes the rotation that took D to B
        EXPECT_LT(m.dot(a) * theta, 0.0) << "axis " << a.transpose() << " theta " << theta;
      }
    }
  }
}

TEST(OrientationSpringTest, DoubleCoverGivesIdenticalTorque) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3d A;
    for (int c = 0; c < 3; ++c) A.col(c) = RandomVector(rng, 3.0);
    const Eigen::Matrix3d K = A * A.transpose() + 0.1 * Eigen::Matrix3d::Identity();
    const Eigen::Quaterniond q_WB = RandomRotation(rng);
    const Eigen::Quaterniond q_WD = RandomRotation(rng);
    const Eigen::Quaterniond minus_WB(-q_WB.coeffs());
    const Eigen::Quaterniond minus_WD(-q_WD.coeffs());
    const Eigen::Vector3d m = OrientationSpringTorque(q_WB, q_WD, K);
    ASSERT_GT(m.norm(), 0.0);
    // negation flips the signs of eta and eps only, so the products are bit-identical
    EXPECT_EQ(OrientationSpringTorque(minus_WB, q_WD, K), m) << "trial " << trial;
    EXPECT_EQ(OrientationSpringTorque(q_WB, minus_WD, K), m) << "trial " << trial;
    EXPECT_EQ(OrientationSpringTorque(minus_WB, minus_WD, K), m) << "trial " << trial;
  }
}

// m = -dV/dw for world angular velocity w: rotate q_WB by exp(+-h e_i) in W and
// take (V(+) - V(-)) / 2h.
TEST(OrientationSpringTest, AnisotropicTorqueIsNegativeGradientOfPotential) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> gain(1.0, 50.0);
  for (int trial = 0; trial < 20; ++trial) {
    // a random symmetric positive definite K with distinct eigenvalues on random axes
    const Eigen::Matrix3d R = RandomRotation(rng).toRotationMatrix();
    const Eigen::Matrix3d K =
        R * Eigen::Vector3d(gain(rng), gain(rng), gain(rng)).asDiagonal() * R.transpose();
    const Eigen::Quaterniond q_WD = RandomRotation(rng);
    std::uniform_real_distribution<double> angle(0.1, 2.5);
    const Eigen::Quaterniond q_WB =
        Eigen::Quaterniond(Eigen::AngleAxisd(angle(rng), RandomUnitAxis(rng))) * q_WD;
    const Eigen::Vector3d m = OrientationSpringTorque(q_WB, q_WD, K);
    Eigen::Vector3d fd;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
      const Eigen::Quaterniond plus = Eigen::Quaterniond(Eigen::AngleAxisd(kFdStep, e)) * q_WB;
      const Eigen::Quaterniond minus = Eigen::Quaterniond(Eigen::AngleAxisd(-kFdStep, e)) * q_WB;
      fd(i) = -(SpringPotential(plus, q_WD, K) - SpringPotential(minus, q_WD, K)) / (2.0 * kFdStep);
    }
    const double tol = kFdTolPerGain * K.norm();
    EXPECT_LT((m - fd).norm(), tol)
        << "trial " << trial << "\n m  " << m.transpose() << "\n fd " << fd.transpose();
    // two independent computations cannot agree to the last bit
    EXPECT_NE(m, fd);
    EXPECT_GT(m.norm(), 100.0 * tol);
  }
}

TEST(TiltAngleTest, RotationsAboutXHaveKnownTilt) {
  EXPECT_EQ(TiltAngle(Eigen::Quaterniond::Identity()), 0.0);
  for (double theta : {0.1, 0.3, -0.3, 1.0, kPi / 2, -kPi / 2, 2.0, 3.0}) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(TiltAngle(q), std::abs(theta), kTiltTol) << "theta " << theta;
  }
  // upside down
  EXPECT_NEAR(TiltAngle(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0)), kPi, kTiltTol);
  // yaw does not tilt; an unnormalized quaternion is normalized first
  const Eigen::Quaterniond yaw_tilt =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(TiltAngle(Eigen::Quaterniond(3.0 * yaw_tilt.coeffs())), 0.4, kTiltTol);
}

}  // namespace
}  // namespace poise::math
