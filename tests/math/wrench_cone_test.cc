// The sole's contact wrench cone rows: friction pyramid, centre of pressure in the sole, yaw
// torsion; checked against the cone spanned by the corner forces' friction pyramids.

#include "poise/math/wrench_cone.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace poise::math {
namespace {

using ConeRows = Eigen::Matrix<double, kSoleConeRows, 6>;
using RowValues = Eigen::Matrix<double, kSoleConeRows, 1>;

// C w for O(100) N wrenches: a few roundings each, far below the 1% margins used here.
constexpr double kRowTol = 1e-12;
// a wrench 1% outside a face of the cone violates that row by 1% of its scale.
constexpr double kOutside = 1.01;
constexpr double kInside = 0.99;
// C_W w_W vs C_S (R^T w_W): two orders of the same products, rounding-level apart.
constexpr double kRotatedRelTol = 1e-13;
// a CoP from two divisions and products: rounding-level.
constexpr double kCopTol = 1e-14;

SoleLimits TestSole() {
  SoleLimits sole;
  sole.mu = 0.6;
  sole.half_length = 0.11;
  sole.half_width = 0.045;
  return sole;
}

// The wrench in S of a force f = (fx, fy, fz) applied at the point (x, y, 0) of the sole,
// plus a free moment about the normal.
Vector6d PointForce(double x, double y, const Eigen::Vector3d& f, double m_z = 0.0) {
  Vector6d w;
  w.head<3>() = f;
  w.tail<3>() = Eigen::Vector3d(x, y, 0.0).cross(f) + Eigen::Vector3d(0, 0, m_z);
  return w;
}

std::vector<int> ViolatedRows(const RowValues& rows) {
  std::vector<int> violated;
  for (int i = 0; i < kSoleConeRows; ++i) {
    if (rows(i) < 0) violated.push_back(i);
  }
  return violated;
}

TEST(WrenchConeTest, InteriorWrenchSatisfiesAllRows) {
  // a force at a point strictly inside the sole, strictly inside its friction pyramid, is
  // the same force split over the four corners by bilinear weights, each share strictly
  // inside its corner's pyramid: strictly inside the cone
  const SoleLimits sole = TestSole();
  const ConeRows C = SoleConeRows(sole);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(-kInside, kInside);
  std::uniform_real_distribution<double> fz(1.0, 500.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double f_z = fz(rng);
    const Eigen::Vector3d f(unit(rng) * sole.mu * f_z, unit(rng) * sole.mu * f_z, f_z);
    const Vector6d w = PointForce(unit(rng) * sole.half_length, unit(rng) * sole.half_width, f);
    const RowValues rows = C * w;
    EXPECT_GT(rows.minCoeff(), 0.0) << "trial " << trial << ": " << rows.transpose();
  }
}

// Each face: 1% inside satisfies every row; 1% outside violates exactly one row, a
// different one for each face.
TEST(WrenchConeTest, EachRowIsViolatedJustOutsideItsFace) {
  const SoleLimits sole = TestSole();
  const ConeRows C = SoleConeRows(sole);
  const double f_z = 300.0;
  // a face by the direction the wrench leaves through: the CoP towards a sole edge, or the
  // tangential force towards a side of the friction pyramid
  struct Face {
    std::string name;
    Eigen::Vector2d cop_dir;       // (x, y) in units of (half_length, half_width)
    Eigen::Vector2d friction_dir;  // (f_x, f_y) in units of mu f_z
  };
  const Eigen::Vector2d x = Eigen::Vector2d::UnitX(), y = Eigen::Vector2d::UnitY();
  const Eigen::Vector2d none = Eigen::Vector2d::Zero();
  const std::vector<Face> faces = {
      {"cop +x", x, none},      {"cop -x", -x, none},      {"cop +y", y, none},
      {"cop -y", -y, none},     {"friction +x", none, x},  {"friction -x", none, -x},
      {"friction +y", none, y}, {"friction -y", none, -y},
  };
  // the wrench at scale s of a face (s = 1 on it)
  const auto at = [&](const Face& face, double s) {
    const Eigen::Vector2d t = s * sole.mu * f_z * face.friction_dir;
    return PointForce(s * face.cop_dir.x() * sole.half_length,
                      s * face.cop_dir.y() * sole.half_width, Eigen::Vector3d(t.x(), t.y(), f_z));
  };
  std::set<int> rows_hit;
  for (const Face& face : faces) {
    const RowValues inside = C * at(face, kInside);
    EXPECT_GE(inside.minCoeff(), 0.0) << face.name << ": " << inside.transpose();
    const RowValues on = C * at(face, 1.0);
    EXPECT_NEAR(on.minCoeff(), 0.0, kRowTol * f_z) << face.name;
    const RowValues outside = C * at(face, kOutside);
    const std::vector<int> violated = ViolatedRows(outside);
    ASSERT_EQ(violated.size(), 1u) << face.name << ": " << outside.transpose();
    rows_hit.insert(violated[0]);
  }
  // the eight faces are eight different rows
  EXPECT_EQ(rows_hit.size(), 8u);

  // pulling on the ground breaks every friction row
  const RowValues pulling = C * PointForce(0, 0, Eigen::Vector3d(0, 0, -1.0));
  for (int i = 0; i < 4; ++i) EXPECT_LT(pulling(i), 0.0) << "row " << i;
  // no load at all lies on every face
  EXPECT_EQ((C * Vector6d::Zero()).norm(), 0.0);
}

// The cone's extreme rays: at each of the four corners, the four edges (+-mu, +-mu, 1) of
// its friction pyramid, as wrenches about the sole centre.
std::vector<Vector6d> CornerGenerators(const SoleLimits& sole) {
  std::vector<Vector6d> g;
  for (const double cx : {1.0, -1.0}) {
    for (const double cy : {1.0, -1.0}) {
      for (const double ex : {1.0, -1.0}) {
        for (const double ey : {1.0, -1.0}) {
          g.push_back(PointForce(cx * sole.half_length, cy * sole.half_width,
                                 Eigen::Vector3d(ex * sole.mu, ey * sole.mu, 1.0)));
        }
      }
    }
  }
  return g;
}

// Any four corner forces inside their pyramids give a wrench on or inside every row.
TEST(WrenchConeTest, CornerForcesSatisfyEveryRow) {
  const SoleLimits sole = TestSole();
  const ConeRows C = SoleConeRows(sole);
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> load(0.0, 200.0);
  for (int trial = 0; trial < 500; ++trial) {
    Vector6d w = Vector6d::Zero();
    for (const double cx : {1.0, -1.0}) {
      for (const double cy : {1.0, -1.0}) {
        const double f_z = trial % 5 == 0 && cx > 0 ? 0.0 : load(rng);  // some corners unloaded
        // every fifth trial puts the tangential force on the pyramid's edge
        const double s = trial % 5 == 1 ? 1.0 : unit(rng);
        const Eigen::Vector3d f(s * sole.mu * f_z, (trial % 5 == 1 ? -1.0 : unit(rng)) * sole.mu * f_z, f_z);
        w += PointForce(cx * sole.half_length, cy * sole.half_width, f);
      }
    }
    const RowValues rows = C * w;
    // the rows scale with 200 N x O(1): rounding-level slack
    EXPECT_GE(rows.minCoeff(), -1e-12 * 800.0) << "trial " << trial << ": " << rows.transpose();
  }
}

// The rows are exactly the facets of the cone spanned by the 16 corner generators: every
// hyperplane through 5 independent generators with all 16 on one side is a row, and every
// row is such a hyperplane. So the rows are neither looser (a wrench MuJoCo's corners could
// not produce) nor tighter (a producible one refused) than the corners allow.
TEST(WrenchConeTest, RowsAreTheFacetsOfTheCornerForceCone) {
  const SoleLimits sole = TestSole();
  const ConeRows C = SoleConeRows(sole);
  const std::vector<Vector6d> g = CornerGenerators(sole);
  const int n = static_cast<int>(g.size());
  // generator entries are O(1); a normal of unit length has c.g = 0 to rounding
  constexpr double kOnFace = 1e-10;
  std::vector<Vector6d> facets;
  std::array<int, 5> pick{};
  for (pick[0] = 0; pick[0] < n; ++pick[0])
    for (pick[1] = pick[0] + 1; pick[1] < n; ++pick[1])
      for (pick[2] = pick[1] + 1; pick[2] < n; ++pick[2])
        for (pick[3] = pick[2] + 1; pick[3] < n; ++pick[3])
          for (pick[4] = pick[3] + 1; pick[4] < n; ++pick[4]) {
            Eigen::Matrix<double, 5, 6> M;
            for (int r = 0; r < 5; ++r) M.row(r) = g[pick[r]].transpose();
            Eigen::FullPivLU<Eigen::Matrix<double, 5, 6>> lu(M);
            if (lu.rank() != 5) continue;
            Vector6d c = lu.kernel().col(0).normalized();
            double lo = 0, hi = 0;
            for (const Vector6d& gi : g) {
              lo = std::min(lo, c.dot(gi));
              hi = std::max(hi, c.dot(gi));
            }
            if (lo < -kOnFace && hi > kOnFace) continue;  // generators on both sides
            if (lo < -kOnFace) c = -c;
            bool known = false;
            for (const Vector6d& f : facets) known = known || (f - c).norm() < 1e-9;
            if (!known) facets.push_back(c);
          }
  EXPECT_EQ(facets.size(), static_cast<size_t>(kSoleConeRows));
  for (int i = 0; i < kSoleConeRows; ++i) {
    const Vector6d row = C.row(i).transpose().normalized();
    bool found = false;
    for (const Vector6d& f : facets) found = found || (f - row).norm() < 1e-9;
    EXPECT_TRUE(found) << "row " << i << " is not a facet: " << C.row(i);
  }
}

// Torsion: a pure yaw moment needs friction; at the sole centre with no tangential load the
// largest is mu (X + Y) f_z, and a tangential force uses up part of it.
TEST(WrenchConeTest, TorsionLimit) {
  const SoleLimits sole = TestSole();
  const ConeRows C = SoleConeRows(sole);
  const double f_z = 100.0;
  const double m_max = sole.mu * (sole.half_length + sole.half_width) * f_z;
  for (const double sign : {1.0, -1.0}) {
    EXPECT_GE((C * PointForce(0, 0, {0, 0, f_z}, sign * kInside * m_max)).minCoeff(), 0.0);
    EXPECT_LT((C * PointForce(0, 0, {0, 0, f_z}, sign * kOutside * m_max)).minCoeff(), 0.0);
    // half the friction used along x leaves mu (X + Y / 2) f_z of torsion
    const double m_left = sole.mu * (sole.half_length + 0.5 * sole.half_width) * f_z;
    const Eigen::Vector3d f(0.5 * sole.mu * f_z, 0, f_z);
    EXPECT_GE((C * PointForce(0, 0, f, sign * kInside * m_left)).minCoeff(), 0.0);
    EXPECT_LT((C * PointForce(0, 0, f, sign * kOutside * m_left)).minCoeff(), 0.0);
  }
}

// C_W w_W = C_S w_S with w_S = (R^T f_W; R^T m_W).
TEST(WrenchConeTest, WorldRowsEqualSoleRowsOfRotatedWrench) {
  const SoleLimits sole = TestSole();
  const ConeRows C_S = SoleConeRows(sole);
  std::mt19937 rng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R_WS =
        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    Vector6d w_W;
    for (int i = 0; i < 6; ++i) w_W(i) = 100.0 * n(rng);
    Vector6d w_S;
    w_S << R_WS.transpose() * w_W.head<3>(), R_WS.transpose() * w_W.tail<3>();
    const RowValues world = SoleConeRowsWorld(sole, R_WS) * w_W;
    const RowValues local = C_S * w_S;
    EXPECT_LT((world - local).norm(), kRotatedRelTol * w_W.norm()) << "trial " << trial;
  }
  // a sole tilted 0.3 rad about x: a push along its own normal is inside the cone; a vertical
  // world force has tangential / normal = tan(0.3) = 0.309 in S, inside for mu = 0.6 only
  const Eigen::Matrix3d R_WS = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).matrix();
  Vector6d normal_push;
  normal_push << 200.0 * R_WS.col(2), Eigen::Vector3d::Zero();
  EXPECT_GT((SoleConeRowsWorld(sole, R_WS) * normal_push).minCoeff(), 0.0);
  SoleLimits slippery = sole;
  slippery.mu = 0.2;  // < tan(0.3) = 0.309
  Vector6d vertical;
  vertical << 0, 0, 200.0, 0, 0, 0;
  EXPECT_LT((SoleConeRowsWorld(slippery, R_WS) * vertical).minCoeff(), 0.0);
  EXPECT_GT((SoleConeRowsWorld(sole, R_WS) * vertical).minCoeff(), 0.0);
}

TEST(WrenchConeTest, CenterOfPressureOfPointForce) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> pos(-0.2, 0.2);
  std::uniform_real_distribution<double> tangential(-50.0, 50.0);
  std::uniform_real_distribution<double> normal(10.0, 400.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double x = pos(rng);
    const double y = pos(rng);
    const Vector6d w = PointForce(
        x, y, Eigen::Vector3d(tangential(rng), tangential(rng), normal(rng)), tangential(rng));
    const Eigen::Vector2d cop = CenterOfPressure(w);
    EXPECT_NEAR(cop.x(), x, kCopTol) << "trial " << trial;
    EXPECT_NEAR(cop.y(), y, kCopTol) << "trial " << trial;
  }
}

// The creep rows: the centre of pressure across the sole may reach Y (1 - share |f_t| / (mu
// f_z)), with |f_t| taken as |f_x| + |f_y|: on the limit with every sign of the moment and of
// the force, and 1% past it violated; at share 0 they are the plain CoP rows; and the world
// rows act on a rotated wrench as the sole rows on the wrench in S.
TEST(SoleCreepRowsTest, LimitTheCentreOfPressureByTheHorizontalLoad) {
  const SoleLimits sole = TestSole();
  const double fz = 300.0;
  for (const double share : {0.0, 0.5, 1.0}) {
    for (const double sx : {1.0, -1.0}) {
      for (const double sy : {1.0, -1.0}) {
        const Eigen::Vector3d f(sx * 20.0, sy * 35.0, fz);
        const double reach =
            sole.half_width * (1.0 - share * (std::abs(f.x()) + std::abs(f.y())) / (sole.mu * fz));
        for (const double side : {1.0, -1.0}) {
          const auto rows = [&](double y) {
            return (SoleCreepRowsWorld(sole, share, Eigen::Matrix3d::Identity()) *
                    PointForce(0.03, side * y, f))
                .minCoeff();
          };
          EXPECT_GT(rows(kInside * reach), 0.0) << share << " " << sx << sy << side;
          EXPECT_LT(rows(kOutside * reach), 0.0) << share << " " << sx << sy << side;
        }
      }
    }
  }
  const Eigen::Matrix3d R_WS = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const Vector6d w_S = PointForce(0.02, 0.01, Eigen::Vector3d(10, -15, 200));
  Vector6d w_W;
  w_W << R_WS * w_S.head<3>(), R_WS * w_S.tail<3>();
  EXPECT_LT((SoleCreepRowsWorld(sole, 1.0, R_WS) * w_W -
             SoleCreepRowsWorld(sole, 1.0, Eigen::Matrix3d::Identity()) * w_S)
                .norm(),
            kRotatedRelTol * w_W.norm());
}

}  // namespace
}  // namespace poise::math
