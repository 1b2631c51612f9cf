// The contact map G (report eq. 9) against the net wrench summed by hand.

#include "poise/math/contact_map.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <limits>
#include <random>

namespace poise::math {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// G F sums m cross products of O(1) levers and O(100) forces: a few roundings per term,
// relative to the wrench scale.
constexpr double kNetWrenchRelTol = 1e-13;
// G G^+ F = F through a Cholesky solve of G G^T: error <= cond(G G^T) eps |F| up to a small
// factor; this factor covers the factorization and the two products.
constexpr double kPinvSafety = 100.0;

Eigen::Vector3d RandomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(ContactMapTest, BlockIsTransposedAdjoint) {
  const Eigen::Vector3d r(0.1, -0.2, -0.4);
  const Matrix6d block = ContactMapBlock(r);
  EXPECT_EQ((block.topLeftCorner<3, 3>()), Eigen::Matrix3d::Identity());
  EXPECT_EQ((block.topRightCorner<3, 3>()), Eigen::Matrix3d::Zero());
  EXPECT_EQ((block.bottomRightCorner<3, 3>()), Eigen::Matrix3d::Identity());
  // a unit force along x at r makes the moment r x e_x about the COM
  Vector6d f;
  f << 1, 0, 0, 0, 0, 0;
  Vector6d expected;
  expected << 1, 0, 0, 0, -0.4, 0.2;
  EXPECT_LT((block * f - expected).norm(), kNetWrenchRelTol);
}

// G F = (sum_i f_i; sum_i r_i x f_i + m_i) for m = 1..4 contacts.
TEST(ContactMapTest, MapsContactWrenchesToNetWrench) {
  std::mt19937 rng(31);
  for (int m = 1; m <= 4; ++m) {
    for (int trial = 0; trial < 25; ++trial) {
      Eigen::Matrix3Xd r(3, m);
      Eigen::VectorXd F(6 * m);
      for (int i = 0; i < m; ++i) {
        r.col(i) = RandomVector(rng, 0.5);
        F.segment<3>(6 * i) = RandomVector(rng, 200.0);
        F.segment<3>(6 * i + 3) = RandomVector(rng, 20.0);
      }
      Matrix6Xd G = Matrix6Xd::Constant(6, 6 * m, 1234.5);  // every entry must be written
      FillContactMap(r, &G);
      Vector6d net = Vector6d::Zero();
      for (int i = 0; i < m; ++i) {
        const Eigen::Vector3d f = F.segment<3>(6 * i);
        const Eigen::Vector3d mom = F.segment<3>(6 * i + 3);
        net.head<3>() += f;
        net.tail<3>() += r.col(i).cross(f) + mom;
      }
      const Vector6d GF = G * F;
      EXPECT_LT((GF - net).norm(), kNetWrenchRelTol * F.norm()) << "m " << m << " trial " << trial;
    }
  }
}

// G^+ = G^T (G G^T)^-1 is a right inverse: G G^+ F = F.
TEST(ContactMapTest, PseudoInverseReproducesWrench) {
  std::mt19937 rng(32);
  for (int m = 1; m <= 4; ++m) {
    for (int trial = 0; trial < 25; ++trial) {
      Eigen::Matrix3Xd r(3, m);
      for (int i = 0; i < m; ++i) r.col(i) = RandomVector(rng, 0.5);
      Matrix6Xd G(6, 6 * m);
      FillContactMap(r, &G);
      Vector6d F;
      F << RandomVector(rng, 100.0), RandomVector(rng, 10.0);
      const Matrix6d GGt = G * G.transpose();
      const Eigen::VectorXd Fc = G.transpose() * GGt.llt().solve(F);
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(GGt);
      const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
      EXPECT_LT((G * Fc - F).norm(), kPinvSafety * cond * kEps * F.norm())
          << "m " << m << " trial " << trial << " cond " << cond;
    }
  }
}

}  // namespace
}  // namespace poise::math
