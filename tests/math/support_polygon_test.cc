// The centres of pressure soles with load limits can make (math::LoadSharedPolygon): exact
// sets for squares in a row, and, for random soles and limits, every feasible combination
// inside the computed set.

#include "poise/math/support_polygon.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace poise::math {
namespace {

// corners of O(1 m) from a few sums and products: rounding only
constexpr double kTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Appends a square's (or rectangle's) corners, centred at (x, y), half sizes a and b.
void AppendBox(double x, double y, double a, double b, std::vector<Eigen::Vector2d>* corners) {
  SoleLimits sole;
  sole.half_length = a;
  sole.half_width = b;
  AppendSoleCorners(sole, Eigen::Vector3d(x, y, 0), Eigen::Matrix3d::Identity(), 1.0, corners);
}

// Two square soles in a row, at x = 0 and x = 1, of half sizes a and b.
std::vector<Eigen::Vector2d> SolesInARow(double a, double b) {
  std::vector<Eigen::Vector2d> corners;
  AppendBox(0, 0, a, a, &corners);
  AppendBox(1, 0, b, b, &corners);
  return corners;
}

double Area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& u = p[i];
    const Eigen::Vector2d& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * a;
}

double Extreme(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& dir) {
  double best = -kInf;
  for (const Eigen::Vector2d& v : p) best = std::max(best, v.dot(dir));
  return best;
}

TEST(LoadSharedPolygon, ALimitedFootTakesTheCentreOfPressureItsShareOfTheWay) {
  // soles of half size 0.1 at x = 0 and x = 1; the second may carry 30%: the centre of
  // pressure reaches 0.7 x 0 + 0.3 x 1 (+ the half size) towards it, no farther
  const std::vector<Eigen::Vector2d> corners = SolesInARow(0.1, 0.1);
  std::vector<Eigen::Vector2d> hull;
  LoadSharedPolygon shared(2);
  shared.Compute(corners, {kInf, 0.3}, &hull);
  EXPECT_NEAR(Extreme(hull, Eigen::Vector2d::UnitX()), 0.4, kTol);
  EXPECT_NEAR(Extreme(hull, -Eigen::Vector2d::UnitX()), 0.1, kTol);
  EXPECT_NEAR(Extreme(hull, Eigen::Vector2d::UnitY()), 0.1, kTol);
  EXPECT_NEAR(Area(hull), 0.5 * 0.2, kTol);
  // no limit: both soles' hull
  shared.Compute(corners, {kInf, 1.0}, &hull);
  EXPECT_NEAR(Area(hull), 1.2 * 0.2, kTol);
  // a share of 0: the first sole alone
  shared.Compute(corners, {kInf, 0.0}, &hull);
  EXPECT_NEAR(Area(hull), 0.2 * 0.2, kTol);
}

TEST(LoadSharedPolygon, HalfAndHalfIsTheMidwaySoleAndTooLittleIsNothing) {
  const std::vector<Eigen::Vector2d> corners = SolesInARow(0.1, 0.1);
  std::vector<Eigen::Vector2d> hull;
  LoadSharedPolygon shared(2);
  // both limited to half the weight: each carries exactly half
  shared.Compute(corners, {0.5, 0.5}, &hull);
  EXPECT_NEAR(Extreme(hull, Eigen::Vector2d::UnitX()), 0.6, kTol);
  EXPECT_NEAR(Extreme(hull, -Eigen::Vector2d::UnitX()), -0.4, kTol);
  EXPECT_NEAR(Area(hull), 0.2 * 0.2, kTol);
  // limits that cannot carry the weight together: no centre of pressure
  shared.Compute(corners, {0.2, 0.3}, &hull);
  EXPECT_TRUE(hull.empty());
  // nor with no sole allowed any load, after a call that had an unlimited sole
  shared.Compute(corners, {kInf, 0.5}, &hull);
  ASSERT_FALSE(hull.empty());
  shared.Compute(corners, {0.0, 0.0}, &hull);
  EXPECT_TRUE(hull.empty());
}

TEST(LoadSharedPolygon, SolesOfDifferentSizesMixTheirSizes) {
  // half sizes 0.1 and 0.2, the larger limited to half: at that limit the set is the square
  // of half size 0.15 centred at x = 0.5, joined to the first sole by the hull
  const std::vector<Eigen::Vector2d> corners = SolesInARow(0.1, 0.2);
  std::vector<Eigen::Vector2d> hull;
  LoadSharedPolygon shared(2);
  shared.Compute(corners, {kInf, 0.5}, &hull);
  EXPECT_NEAR(Extreme(hull, Eigen::Vector2d::UnitX()), 0.65, kTol);
  EXPECT_NEAR(Extreme(hull, Eigen::Vector2d::UnitY()), 0.15, kTol);
  // a trapezoid from x = -0.1 to 0.35 (heights 0.2 to 0.3), then a 0.3 x 0.3 square
  EXPECT_NEAR(Area(hull), 0.45 * 0.25 + 0.09, kTol);
}

TEST(LoadSharedPolygon, EveryFeasibleCombinationIsInside) {
  // random rotated soles, one without a limit and two with, and random feasible shares and
  // points on them: each weighted sum is inside the set (its nearest point is itself)
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1), pos(-0.5, 0.5);
  LoadSharedPolygon shared(3);
  std::vector<Eigen::Vector2d> corners, hull;
  for (int trial = 0; trial < 20; ++trial) {
    corners.clear();
    for (int i = 0; i < 3; ++i) {
      SoleLimits sole;
      sole.half_length = 0.05 + 0.1 * unit(rng);
      sole.half_width = 0.03 + 0.05 * unit(rng);
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(2 * M_PI * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      AppendSoleCorners(sole, Eigen::Vector3d(pos(rng), pos(rng), 0), R, 1.0, &corners);
    }
    const std::vector<double> shares = {kInf, 0.1 + 0.5 * unit(rng), 0.1 + 0.5 * unit(rng)};
    shared.Compute(corners, shares, &hull);
    ASSERT_GE(hull.size(), 3u);
    for (int k = 0; k < 50; ++k) {
      const double s1 = shares[1] * unit(rng), s2 = shares[2] * unit(rng);
      const double s[3] = {1 - s1 - s2, s1, s2};
      if (s[0] < 0) continue;
      Eigen::Vector2d p = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) {
        // a random point of sole i: a convex combination of its corners
        double w[4], sum = 0;
        for (double& x : w) sum += (x = unit(rng));
        for (int c = 0; c < 4; ++c) p += s[i] * (w[c] / sum) * corners[4 * i + c];
      }
      EXPECT_LT((NearestPointInPolygon(hull, p) - p).norm(), kTol) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace poise::math
