// SmallLu solves what Eigen's PartialPivLU solves, and refuses singular and non-finite
// matrices.

#include "poise/math/small_lu.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>

namespace poise::math {
namespace {

// Random matrices of condition ~1e2-1e3 at these sizes: a backward-stable solve leaves a
// residual of a few eps x cond x |A| |x|; 1e-11 relative sits well above it.
constexpr double kRelTol = 1e-11;

Eigen::MatrixXd Random(std::mt19937* rng, int rows, int cols) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd a(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) a(i, j) = n(*rng);
  }
  return a;
}

TEST(SmallLu, SolvesLikePartialPivLuAcrossSizes) {
  std::mt19937 rng(5);
  for (int n : {1, 6, 17, 18, 30, 45}) {
    const Eigen::MatrixXd a = Random(&rng, n, n);
    const Eigen::MatrixXd b = Random(&rng, n, 8);
    SmallLu lu(n);
    ASSERT_TRUE(lu.Compute(a)) << n;
    Eigen::MatrixXd x = b;
    lu.SolveInPlace(&x);
    const Eigen::MatrixXd reference = a.partialPivLu().solve(b);
    EXPECT_LT((a * x - b).norm(), kRelTol * a.norm() * x.norm()) << n;
    EXPECT_LT((x - reference).norm(), 1e3 * kRelTol * reference.norm()) << n;
  }
}

TEST(SmallLu, RefusesSingularNonFiniteAndMisshapenMatrices) {
  std::mt19937 rng(9);
  SmallLu lu(5);
  Eigen::MatrixXd a = Random(&rng, 5, 5);
  a.row(4).setZero();  // a zero row stays zero under elimination: the last pivot is exactly 0
  EXPECT_FALSE(lu.Compute(a));
  Eigen::MatrixXd b = Random(&rng, 5, 5);
  b(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(lu.Compute(b));
  EXPECT_FALSE(lu.Compute(Random(&rng, 4, 4)));  // not the size it was made for
  EXPECT_TRUE(lu.Compute(Random(&rng, 5, 5)));
}

}  // namespace
}  // namespace poise::math
