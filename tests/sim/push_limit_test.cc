// The push-limit measurement: the capacity search on synthetic oracles (monotone,
// non-monotone, never failing, bad options), the settled stance against an independent
// reading of Dodo's sole geometry, the stance's force and torque bounds against their closed
// forms, and push trials and a short capacity search on Dodo in MuJoCo.

#include "poise/sim/push_limit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "poise/math/push_bounds.h"
#include "poise/math/support_polygon.h"
#include "poise/config/robot_config.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_geometry.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise::sim {
namespace {

// --- the capacity search on synthetic oracles -----------------------------------------

CapacitySearchOptions Search(double step, double resolution, double max_magnitude) {
  CapacitySearchOptions o;
  o.step = step;
  o.resolution = resolution;
  o.max_magnitude = max_magnitude;
  return o;
}

// Every magnitude tested at or below the reported capacity recovered.
void ExpectRecoveredUpToCapacity(const CapacitySearchResult& r) {
  for (const auto& [magnitude, recovered] : r.tested) {
    if (magnitude <= r.capacity) {
      EXPECT_TRUE(recovered) << "tested " << magnitude;
    }
  }
}

// Whether (magnitude, recovered) was tested.
bool Tested(const CapacitySearchResult& r, double magnitude, bool recovered) {
  return std::find(r.tested.begin(), r.tested.end(), std::make_pair(magnitude, recovered)) !=
         r.tested.end();
}

TEST(FindCapacity, MonotoneOracleIsFoundWithinTheResolutionBelowItsLimit) {
  const CapacitySearchOptions o = Search(1.0, 0.2, 100.0);
  // limits inside the first step, on a scan point, between scan points, near the top
  for (double limit : {0.05, 1.0, 3.3, 4.0, 7.77, 42.123, 99.9}) {
    const CapacitySearchResult r = FindCapacity([&](double m) { return m < limit; }, o);
    EXPECT_TRUE(r.bracketed) << limit;
    EXPECT_LT(r.capacity, limit);
    EXPECT_GE(r.capacity, limit - o.resolution) << limit;
    EXPECT_GE(r.first_failure, limit);
    EXPECT_LE(r.first_failure - r.capacity, o.resolution) << limit;
    EXPECT_TRUE(Tested(r, r.first_failure, false)) << limit;
    if (r.capacity > 0) {
      EXPECT_TRUE(Tested(r, r.capacity, true)) << limit;
    }
    ExpectRecoveredUpToCapacity(r);
    // the scan stops at its first failure: no scan point above it is tested
    for (const auto& tested : r.tested) EXPECT_LE(tested.first, std::ceil(limit) + 1e-9);
  }
}

// A controller that fails on [a, b) but recovers again above b: the scan meets the failing
// interval (it is wider than a step), and the capacity must be a, not the upper limit.
TEST(FindCapacity, NonMonotoneOracleReportsTheStartOfTheFirstFailingInterval) {
  const CapacitySearchOptions o = Search(1.0, 0.2, 100.0);
  {
    const double a = 2.5, b = 4.2, limit = 8.0;
    const CapacitySearchResult r =
        FindCapacity([&](double m) { return m < a || (m >= b && m < limit); }, o);
    EXPECT_TRUE(r.bracketed);
    EXPECT_LT(r.capacity, a);
    EXPECT_GE(r.capacity, a - o.resolution);
    EXPECT_GE(r.first_failure, a);
    EXPECT_LT(r.first_failure, b);
    ExpectRecoveredUpToCapacity(r);
  }
  // the same over seeded random intervals wider than the step
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> start(0.1, 60.0);
  std::uniform_real_distribution<double> width(1.01, 3.0);  // in steps
  for (int trial = 0; trial < 200; ++trial) {
    const double a = start(rng);
    const double b = a + width(rng) * o.step;
    const double limit = b + 20.0;
    const CapacitySearchResult r =
        FindCapacity([&](double m) { return m < a || (m >= b && m < limit); }, o);
    EXPECT_LT(r.capacity, a) << "a " << a << " b " << b;
    EXPECT_GE(r.capacity, a - o.resolution) << "a " << a << " b " << b;
    ExpectRecoveredUpToCapacity(r);
    if (::testing::Test::HasFailure()) break;
  }
}

// k * step for the k-th scan point: one rounding from the real multiple.
constexpr double kScanValueTol = 1e-12;

TEST(FindCapacity, OracleThatAlwaysRecoversIsNotBracketed) {
  {
    // max 10, step 0.3: the largest scan value <= 10 is 33 * 0.3 = 9.9
    const CapacitySearchResult r =
        FindCapacity([](double) { return true; }, Search(0.3, 0.1, 10.0));
    EXPECT_FALSE(r.bracketed);
    EXPECT_NEAR(r.capacity, 9.9, kScanValueTol);
    EXPECT_EQ(r.first_failure, -1);
    EXPECT_EQ(r.tested.size(), 33u);
  }
  {
    // max an exact multiple of the step, 3 * 0.1 = 0.3 (0.3 / 0.1 = 2.9999999999999996 in
    // floating point): the top scan value is still tested
    const CapacitySearchResult r =
        FindCapacity([](double) { return true; }, Search(0.1, 0.05, 0.3));
    EXPECT_FALSE(r.bracketed);
    EXPECT_NEAR(r.capacity, 0.3, kScanValueTol);
    EXPECT_EQ(r.tested.size(), 3u);
  }
  {
    // max below one step: nothing to scan
    const CapacitySearchResult r = FindCapacity([](double) { return true; }, Search(2.0, 0.5, 1.0));
    EXPECT_FALSE(r.bracketed);
    EXPECT_EQ(r.capacity, 0.0);
    EXPECT_TRUE(r.tested.empty());
  }
}

TEST(FindCapacity, OracleThatNeverRecoversHasZeroCapacity) {
  const CapacitySearchResult r =
      FindCapacity([](double) { return false; }, Search(1.0, 0.2, 100.0));
  EXPECT_TRUE(r.bracketed);
  EXPECT_EQ(r.capacity, 0.0);
  EXPECT_GT(r.first_failure, 0.0);
  EXPECT_LE(r.first_failure, 0.2);
}

TEST(FindCapacity, BadOptionsThrowWithoutTesting) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int calls = 0;
  auto oracle = [&](double) {
    ++calls;
    return true;
  };
  for (const CapacitySearchOptions& o :
       {Search(0.0, 0.0, 10.0), Search(-1.0, 0.1, 10.0), Search(1.0, 0.0, 10.0),
        Search(1.0, -0.1, 10.0), Search(1.0, 1.5, 10.0), Search(1.0, 0.2, 0.0),
        Search(1.0, 0.2, -5.0), Search(nan, 0.2, 10.0), Search(1.0, nan, 10.0),
        Search(1.0, 0.2, nan), Search(inf, 0.2, 10.0), Search(1.0, 0.2, inf)}) {
    EXPECT_THROW(FindCapacity(oracle, o), std::invalid_argument)
        << "step " << o.step << " resolution " << o.resolution << " max " << o.max_magnitude;
  }
  EXPECT_EQ(calls, 0);
  // resolution == step is allowed (no bisection)
  EXPECT_NO_THROW(FindCapacity(oracle, Search(1.0, 1.0, 3.0)));
}

// --- the stance's bounds on hand-built stances ----------------------------------------

// A 0.2 m square around the COM, m = 4 kg, z = 0.4 m:
//   w = sqrt(9.81 / 0.4) = 4.952272 1/s, m w^2 = 98.1 N/m, for T = 0.1 s
//   wT = 0.4952272, 1 - e^(-wT) = 0.390568
//   d = 0.1 (mu = 0.9, mu z = 0.36 > d):  98.1 * 0.1  / 0.390568 = 25.1173 N
//   lever capped at mu z = 0.04 (mu = 0.1): 98.1 * 0.04 / 0.390568 = 10.0469 N
//   sustained, capped: mu m g = 0.1 * 4 * 9.81 = 3.924 N
SettledStance SquareStance(double mu) {
  SettledStance s;
  s.geometry.mass = 4.0;
  s.geometry.gravity = 9.81;
  s.geometry.com_height = 0.4;
  s.polygon = math::ConvexHull({{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}});
  s.mu = mu;
  s.contact_points = 4;
  return s;
}
// hand values rounded to 6 significant digits: half a unit in the last place of 25.1173
constexpr double kHandTol = 5e-5;

TEST(StanceBounds, ForceBoundOnAHandBuiltStanceWithAndWithoutTheFrictionCap) {
  const SettledStance wide = SquareStance(0.9);
  const SettledStance slippery = SquareStance(0.1);
  EXPECT_NEAR(wide.ForceBound(Eigen::Vector3d::UnitX(), 0.1), 25.1173, kHandTol);
  EXPECT_NEAR(wide.ForceBound(-Eigen::Vector3d::UnitY(), 0.1), 25.1173, kHandTol);
  EXPECT_NEAR(slippery.ForceBound(Eigen::Vector3d::UnitX(), 0.1), 10.0469, kHandTol);
  EXPECT_NEAR(slippery.ForceBound(Eigen::Vector3d::UnitX(), math::kSustained), 3.924, kHandTol);
  EXPECT_NEAR(slippery.ForceBound(Eigen::Vector3d::UnitX(), math::kSustained),
              math::FrictionForceBound(slippery.geometry, 0.1), kHandTol);
  // only the horizontal part of a push loads the feet: at 45 deg up, sqrt(2) times more
  const Eigen::Vector3d up45 = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_NEAR(wide.ForceBound(up45, 0.1), std::sqrt(2.0) * 25.1173, kHandTol);
  // a vertical push has no bound
  EXPECT_EQ(wide.ForceBound(Eigen::Vector3d::UnitZ(), 0.1), 0.0);
}

// An asymmetric polygon x in [-0.05, 0.10], y in [-0.03, 0.07] around the COM at the origin,
// m g = 4 * 9.81 = 39.24 N, mu = 0.6.
//   about +x: CoP along (+x) x e_z = -y, 0.03 m:  39.24 * 0.03 = 1.1772 N m
//   about -x: along +y, 0.07 m: 2.7468;  about +y: along +x, 0.10 m: 3.924;
//   about -y: along -x, 0.05 m: 1.962
//   vertical: corners at 0.058310, 0.104403, 0.122066, 0.086023 m, mean r = 0.0927003 m,
//   mu m g r = 0.6 * 39.24 * 0.0927003 = 2.18254 N m
// Sign check for +x: a torque about +x turns the body's top towards -y (z -> -y), so to
// hold it the ground's moment about the COM must be about -x. The weight's reaction
// m g e_z at the CoP offset s gives s x (m g e_z) = m g (s_y, -s_x, 0), whose x part is
// negative only for s_y < 0: the CoP moves to -y, the edge distance along -y is the lever.
SettledStance AsymmetricStance() {
  SettledStance s;
  s.geometry.mass = 4.0;
  s.geometry.gravity = 9.81;
  s.geometry.com_height = 0.4;
  s.polygon = math::ConvexHull({{-0.05, -0.03}, {0.10, -0.03}, {0.10, 0.07}, {-0.05, 0.07}});
  s.mu = 0.6;
  s.contact_points = 4;
  return s;
}

TEST(StanceBounds, TorqueBoundUsesTheEdgeAlongAxisCrossEz) {
  const SettledStance s = AsymmetricStance();
  EXPECT_NEAR(s.TorqueBound(Eigen::Vector3d::UnitX()), 1.1772, kHandTol);
  EXPECT_NEAR(s.TorqueBound(-Eigen::Vector3d::UnitX()), 2.7468, kHandTol);
  EXPECT_NEAR(s.TorqueBound(Eigen::Vector3d::UnitY()), 3.924, kHandTol);
  EXPECT_NEAR(s.TorqueBound(-Eigen::Vector3d::UnitY()), 1.962, kHandTol);
  // the axis is normalized
  EXPECT_NEAR(s.TorqueBound(Eigen::Vector3d(2, 0, 0)), 1.1772, kHandTol);
  // about the vertical: friction torsion, either sense
  EXPECT_NEAR(s.TorqueBound(Eigen::Vector3d::UnitZ()), 2.18254, kHandTol);
  EXPECT_NEAR(s.TorqueBound(-Eigen::Vector3d::UnitZ()), 2.18254, kHandTol);
  // tilted axes have no bound
  EXPECT_EQ(s.TorqueBound(Eigen::Vector3d(1, 0, 1).normalized()), 0.0);
  EXPECT_EQ(s.TorqueBound(Eigen::Vector3d(0, 1, -0.1).normalized()), 0.0);
}

// --- Dodo in MuJoCo ---------------------------------------------------------------------

using testing::Dodo;
using testing::Qp;

// MeasureSettledStance's default quiet time after the settle phase
constexpr double kQuiet = 0.5;  // s

const SettledStance& DodoStance() {
  static const SettledStance stance = MeasureSettledStance(Dodo(), Qp(), kQuiet);
  return stance;
}

// Dodo's sole boxes read from the model after settling the same way: their bottom-face
// corners in W, and the COM from the bodies' masses and inertial frames.
struct SoleGeometry {
  std::vector<Eigen::Vector3d> corners;  // 8 bottom-face corners, W
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  double total_mass = 0;
  double min_contact_mu = std::numeric_limits<double>::infinity();
  int foot_contacts = 0;
};

SoleGeometry SettleAndReadSoles() {
  RunOptions options;
  options.duration = Dodo().config().settle.duration + kQuiet;
  Runner runner(Dodo(), Qp(), options);
  const RunSummary summary = runner.Run();
  EXPECT_FALSE(summary.fell);
  const mjModel* m = runner.model();
  const mjData* d = runner.data();
  SoleGeometry g;
  for (const char* name : {"l_sole_geom", "r_sole_geom"}) {
    const int id = mj_name2id(m, mjOBJ_GEOM, name);
    EXPECT_GE(id, 0) << name;
    if (id < 0) continue;
    EXPECT_EQ(m->geom_type[id], mjGEOM_BOX) << name;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat +
                                                                              9 * id);
    const Eigen::Map<const Eigen::Vector3d> p_WG(d->geom_xpos + 3 * id);
    const Eigen::Map<const Eigen::Vector3d> half(m->geom_size + 3 * id);
    // the bottom face is the one whose normal points down in W
    const double bottom = R_WG(2, 2) > 0 ? -1.0 : 1.0;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        g.corners.push_back(
            p_WG + R_WG * Eigen::Vector3d(sx * half.x(), sy * half.y(), bottom * half.z()));
      }
    }
  }
  for (int b = 1; b < m->nbody; ++b) {
    g.p_WCom += m->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
    g.total_mass += m->body_mass[b];
  }
  g.p_WCom /= g.total_mass;
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (int j = 0; j < d->ncon; ++j) {
    const mjContact& c = d->contact[j];
    if (c.geom1 != floor && c.geom2 != floor) continue;
    ++g.foot_contacts;
    g.min_contact_mu = std::min(g.min_contact_mu, c.friction[0]);
  }
  return g;
}

// The contact points MuJoCo reports for a box on a plane are its corners below the plane,
// moved up by half the penetration along the normal: horizontally they sit on the corners up
// to half the penetration (measured ~0.3 mm) times the sole's tilt (< 1 deg), i.e. < 3 um
// (measured: below 0.01 um). 20 um is 0.03% of Dodo's 63 mm shortest edge distance, while a
// polygon of the wrong points (one foot only, the sole sites instead of the corners) would
// be off by >= 37 mm.
constexpr double kEdgeDistanceTol = 2e-5;  // m
// The stance's z is the COM above the mean contact point, which sits half the penetration
// above the sole's bottom face (measured: 0.15 mm); Dodo's ~40 N on 8 soft corners
// penetrates well under 1 mm, so the two heights differ by less than 0.5 mm, and always
// in that sense.
constexpr double kComHeightTol = 5e-4;  // m
// The COM from sum m_b x_b / m vs MuJoCo's subtree COM: the same sum in another order.
constexpr double kComTol = 1e-12;  // m
// Total masses summed in two orders: rounding-level.
constexpr double kMassRelTol = 1e-12;

TEST(SettledStance, MatchesAnIndependentReadingOfTheSoleGeometry) {
  const SettledStance& s = DodoStance();
  const SoleGeometry g = SettleAndReadSoles();
  ASSERT_EQ(g.corners.size(), 8u);
  const mjModel* m = Dodo().model();

  // mass and gravity
  EXPECT_NEAR(s.geometry.mass, mj_getTotalmass(m), kMassRelTol * mj_getTotalmass(m));
  EXPECT_NEAR(s.geometry.mass, g.total_mass, kMassRelTol * g.total_mass);
  EXPECT_NEAR(s.geometry.gravity, Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm(), 1e-15);

  // COM projection and height above the sole bottoms
  EXPECT_NEAR(s.com_xy.x(), g.p_WCom.x(), kComTol);
  EXPECT_NEAR(s.com_xy.y(), g.p_WCom.y(), kComTol);
  double sole_z = 0;
  for (const Eigen::Vector3d& c : g.corners) sole_z += c.z() / g.corners.size();
  EXPECT_NEAR(s.geometry.com_height, g.p_WCom.z() - sole_z, kComHeightTol);
  EXPECT_LT(s.geometry.com_height, g.p_WCom.z() - sole_z);  // contacts sit above the bottom

  // the polygon: every corner is a contact point (4 per sole), and the edge distances from
  // the COM projection match the hull of the corners
  EXPECT_EQ(s.contact_points, 8);
  EXPECT_EQ(g.foot_contacts, 8);
  std::vector<Eigen::Vector2d> corners_xy;
  for (const Eigen::Vector3d& c : g.corners) corners_xy.push_back(c.head<2>());
  const std::vector<Eigen::Vector2d> hull = math::ConvexHull(corners_xy);
  const Eigen::Vector2d com_xy = g.p_WCom.head<2>();
  for (const Eigen::Vector2d& dir :
       {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),
        Eigen::Vector2d(0, -1), Eigen::Vector2d(1, 1).normalized()}) {
    const double expected = math::DistanceToEdge(hull, com_xy, dir);
    EXPECT_GT(expected, 0.03) << dir.transpose();  // the COM is well inside
    EXPECT_NEAR(s.EdgeDistance(dir), expected, kEdgeDistanceTol) << dir.transpose();
  }
  // through the COM the polygon spans a sole's length (0.150 m) along x
  EXPECT_NEAR(s.EdgeDistance({1, 0}) + s.EdgeDistance({-1, 0}), 0.150, kEdgeDistanceTol);

  // friction: the smallest coefficient MuJoCo uses in the feet's contacts
  EXPECT_EQ(s.mu, g.min_contact_mu);

  double worst_edge = 0;
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                     Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
    worst_edge = std::max(worst_edge,
                          std::abs(s.EdgeDistance(dir) - math::DistanceToEdge(hull, com_xy, dir)));
  }
  std::printf(
      "settled stance: m %.4f kg, com height %.4f m (COM z - sole bottom: %+.1f um), mu %.2f, "
      "%d contact points, %zu hull vertices; edge distance +x %.4f, -x %.4f, +y %.4f, -y %.4f "
      "m (worst difference from the sole corners' hull %.3g um)\n",
      s.geometry.mass, s.geometry.com_height, 1e6 * (g.p_WCom.z() - sole_z - s.geometry.com_height),
      s.mu, s.contact_points, s.polygon.size(), s.EdgeDistance({1, 0}), s.EdgeDistance({-1, 0}),
      s.EdgeDistance({0, 1}), s.EdgeDistance({0, -1}), 1e6 * worst_edge);
}

// Closed forms re-evaluated here with the stance's own numbers: a few roundings apart.
constexpr double kBoundRelTol = 1e-12;

TEST(SettledStance, ForceBoundIsTheFrictionCappedAnkleBound) {
  const SettledStance& s = DodoStance();
  const double m = s.geometry.mass, g = s.geometry.gravity, z = s.geometry.com_height;
  const double w = std::sqrt(g / z);
  for (double deg : {0.0, 30.0, 90.0, 180.0, 270.0}) {
    const double a = deg * 3.14159265358979323846 / 180.0;
    const Eigen::Vector2d h(std::cos(a), std::sin(a));
    const double lever = std::min(s.EdgeDistance(h), s.mu * z);
    const Eigen::Vector3d dir(h.x(), h.y(), 0.0);
    const double short_push = m * w * w * lever / (1.0 - std::exp(-w * 0.1));
    EXPECT_NEAR(s.ForceBound(dir, 0.1), short_push, kBoundRelTol * short_push) << deg;
    const double sustained = m * g * lever / z;
    EXPECT_NEAR(s.ForceBound(dir, math::kSustained), sustained, kBoundRelTol * sustained) << deg;
  }
  // for Dodo friction does not bind: mu z is several times the edge distances
  EXPECT_GT(s.mu * z, 2 * s.EdgeDistance({1, 0}));
  std::printf("bounds: 0.1 s force +x %.2f N, -x %.2f N, +y %.2f N; sustained +x %.2f N\n",
              s.ForceBound(Eigen::Vector3d::UnitX(), 0.1),
              s.ForceBound(-Eigen::Vector3d::UnitX(), 0.1),
              s.ForceBound(Eigen::Vector3d::UnitY(), 0.1),
              s.ForceBound(Eigen::Vector3d::UnitX(), math::kSustained));
}

TEST(SettledStance, TorqueBoundAboutXIsTheWeightTimesTheEdgeDistanceAlongMinusY) {
  // (+x) x e_z = -e_y (see the sign check above AsymmetricStance)
  const SettledStance& s = DodoStance();
  const double mg = s.geometry.mass * s.geometry.gravity;
  const double about_x = mg * s.EdgeDistance({0, -1});
  const double about_y = mg * s.EdgeDistance({1, 0});  // (+y) x e_z = +e_x
  EXPECT_NEAR(s.TorqueBound(Eigen::Vector3d::UnitX()), about_x, kBoundRelTol * about_x);
  EXPECT_NEAR(s.TorqueBound(-Eigen::Vector3d::UnitX()), mg * s.EdgeDistance({0, 1}),
              kBoundRelTol * about_x);
  EXPECT_NEAR(s.TorqueBound(Eigen::Vector3d::UnitY()), about_y, kBoundRelTol * about_y);
  EXPECT_GT(s.TorqueBound(Eigen::Vector3d::UnitZ()), 0.0);
  std::printf("bounds: torque about x %.3f N m, about y %.3f N m, about z %.3f N m\n",
              s.TorqueBound(Eigen::Vector3d::UnitX()), s.TorqueBound(Eigen::Vector3d::UnitY()),
              s.TorqueBound(Eigen::Vector3d::UnitZ()));
}

PushTrial ForceTrial(const Eigen::Vector3d& dir, double duration) {
  PushTrial t;
  t.kind = PushKind::kForce;
  t.direction = dir;
  t.duration = duration;
  return t;
}

TEST(RunPushTrial, TinyPushRecoversAndHugePushFails) {
  const TrialCriteria criteria;
  const TrialOutcome tiny =
      RunPushTrial(Dodo(), Qp(), ForceTrial(Eigen::Vector3d::UnitX(), 0.1), 1.0, criteria);
  EXPECT_TRUE(tiny.recovered) << tiny.failure;
  EXPECT_FALSE(tiny.fell);
  EXPECT_EQ(tiny.failure, "");
  EXPECT_LT(tiny.max_slip, criteria.max_slip);
  EXPECT_LT(tiny.max_lift, criteria.max_lift);

  // 200 N for 0.2 s is 40 N s, twenty times what Dodo's polygon can absorb
  const TrialOutcome huge =
      RunPushTrial(Dodo(), Qp(), ForceTrial(Eigen::Vector3d::UnitX(), 0.2), 200.0, criteria);
  EXPECT_FALSE(huge.recovered);
  EXPECT_FALSE(huge.failure.empty());
  const bool named = huge.failure.rfind("fell", 0) == 0 ||
                     huge.failure.find("slid") != std::string::npos ||
                     huge.failure.find("lifted") != std::string::npos;
  EXPECT_TRUE(named) << huge.failure;
  if (huge.fell) {
    EXPECT_EQ(huge.failure.rfind("fell at", 0), 0u) << huge.failure;
  }
  std::printf("200 N, 0.2 s: %s (peak tilt %.1f deg, slip %.1f mm, lift %.1f mm)\n",
              huge.failure.c_str(), huge.peak_tilt_deg, 1e3 * huge.max_slip, 1e3 * huge.max_lift);
}

// The default preset's floor (README, push-sweep): Dodo recovers from pushes at the COM of
// 75% of the ankle-strategy bound in the sagittal, lateral and diagonal directions, for short,
// long and sustained pushes. Measured capacities are 96-99% (0.1 s), 82-87% (1 s) and 80-85%
// (sustained) of the bound, so 75% fails only if the controller lost ground; and the
// report's QP recovers from none of these pushes (its capacity is below 30% of the bound).
TEST(RunPushTrial, DefaultPresetRecoversAtThreeQuartersOfTheBound) {
  constexpr double kShare = 0.75;
  const TrialCriteria criteria;
  const control::Preset report_qp = sim::FindPreset(Dodo(), "report-qp");
  for (const double angle_deg : {0.0, 90.0, 135.0, -45.0}) {
    const double a = angle_deg * M_PI / 180.0;
    const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
    for (const double duration : {0.1, 1.0, math::kSustained}) {
      const PushTrial trial = ForceTrial(dir, duration);
      const double magnitude = kShare * DodoStance().ForceBound(dir, duration);
      const TrialOutcome qp = RunPushTrial(Dodo(), Qp(), trial, magnitude, criteria);
      EXPECT_TRUE(qp.recovered) << angle_deg << " deg, " << duration << " s, " << magnitude
                                << " N: " << qp.failure;
      // every plan inside the soles' physical cones and the actuators' ranges
      EXPECT_LT(qp.max_cone_violation, 1e-6);
      EXPECT_EQ(qp.saturated_ticks, 0);
      if (duration == 0.1) {
        const TrialOutcome report = RunPushTrial(Dodo(), report_qp, trial, magnitude, criteria);
        EXPECT_FALSE(report.recovered) << angle_deg << " deg: report-qp recovered";
      }
    }
  }
}

// Without a hip strategy the capacity cannot exceed the ankle bound by much: 10% leaves room
// for the soles' corners rolling and the base's small rotation, while a recovery check that
// never fails would report the full 3x scan range.
constexpr double kAboveBoundSlack = 1.1;

TEST(MeasurePushLimit, ShortSearchIsDeterministicAndBelowTheBound) {
  PushLimitOptions options;
  options.step_fraction = 0.1;
  options.resolution_fraction = 0.05;
  const PushTrial trial = ForceTrial(Eigen::Vector3d::UnitX(), 0.1);
  const PushLimitResult a = MeasurePushLimit(Dodo(), Qp(), trial, options);
  const PushLimitResult b = MeasurePushLimit(Dodo(), Qp(), trial, options);
  EXPECT_EQ(a.capacity, b.capacity);
  EXPECT_EQ(a.simulations, b.simulations);
  EXPECT_EQ(a.bound, b.bound);
  EXPECT_EQ(a.peak_tilt_deg, b.peak_tilt_deg);

  EXPECT_EQ(a.bound, DodoStance().ForceBound(trial.direction, trial.duration));
  EXPECT_TRUE(a.bracketed);
  EXPECT_GT(a.capacity, 0.0);
  EXPECT_LE(a.capacity, kAboveBoundSlack * a.bound);
  EXPECT_EQ(a.above_bound, a.capacity > a.bound);
  EXPECT_DOUBLE_EQ(a.share, a.capacity / a.bound);
  EXPECT_DOUBLE_EQ(a.impulse, a.capacity * trial.duration);
  EXPECT_GT(a.peak_tilt_deg, 0.0);  // the largest recovered push turned the base
  // at least one scan step and one bisection; a search that stops at once is broken
  EXPECT_GE(a.simulations, 2);
  // the reported capacity was tested and recovered: it recovers again
  const TrialOutcome at_capacity = RunPushTrial(Dodo(), Qp(), trial, a.capacity, options.criteria);
  EXPECT_TRUE(at_capacity.recovered) << at_capacity.failure;
  EXPECT_EQ(at_capacity.peak_tilt_deg, a.peak_tilt_deg);
  std::printf("%s", ToText(a).c_str());
}

TEST(MeasurePushLimit, VerticalTorqueAxisIsAllowed) {
  // one trial at the friction torsion bound: step = resolution = max = the bound
  PushLimitOptions options;
  options.step_fraction = 1.0;
  options.resolution_fraction = 1.0;
  options.max_factor = 1.0;
  PushTrial trial;
  trial.kind = PushKind::kTorque;
  trial.direction = Eigen::Vector3d::UnitZ();
  trial.duration = 0.1;
  const PushLimitResult r = MeasurePushLimit(Dodo(), Qp(), trial, options, DodoStance());
  EXPECT_GT(r.bound, 0.0);
  EXPECT_EQ(r.bound, DodoStance().TorqueBound(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(r.simulations, 1);
  EXPECT_EQ(r.impulse, 0.0);  // no impulse for torques
}

// --- bad input ---------------------------------------------------------------------------

template <typename F>
void ExpectInvalidArgumentNaming(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PushLimitInput, BadTrialsThrowInvalidArgument) {
  const PushLimitOptions options;
  const TrialCriteria criteria;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    PushTrial trial;
    std::string needle;
  };
  std::vector<Case> cases;
  for (double duration : {0.0, -0.1, nan}) {
    cases.push_back({ForceTrial(Eigen::Vector3d::UnitX(), duration), "duration"});
  }
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0.5, 0.5, 0),
                                     Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(nan, 0, 0)}) {
    cases.push_back({ForceTrial(dir, 0.1), "unit"});
  }
  PushTrial unknown_body = ForceTrial(Eigen::Vector3d::UnitX(), 0.1);
  unknown_body.body = "no_such_body";
  cases.push_back({unknown_body, "no_such_body"});
  PushTrial bad_torque = unknown_body;
  bad_torque.kind = PushKind::kTorque;
  cases.push_back({bad_torque, "no_such_body"});

  for (const Case& c : cases) {
    ExpectInvalidArgumentNaming([&] { MeasurePushLimit(Dodo(), Qp(), c.trial, options); },
                                c.needle);
    ExpectInvalidArgumentNaming(
        [&] { MeasurePushLimit(Dodo(), Qp(), c.trial, options, DodoStance()); }, c.needle);
    ExpectInvalidArgumentNaming([&] { RunPushTrial(Dodo(), Qp(), c.trial, 1.0, criteria); },
                                c.needle);
  }
}

TEST(PushLimitInput, PushesWithoutABoundThrowInvalidArgument) {
  const PushLimitOptions options;
  // a torque about a tilted axis: neither the static CoP bound nor friction torsion
  PushTrial tilted;
  tilted.kind = PushKind::kTorque;
  tilted.direction = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_THROW(MeasurePushLimit(Dodo(), Qp(), tilted, options, DodoStance()),
               std::invalid_argument);
  EXPECT_THROW(MeasurePushLimit(Dodo(), Qp(), tilted, options), std::invalid_argument);
  // a vertical force: nothing horizontal for the feet to resist
  EXPECT_THROW(MeasurePushLimit(Dodo(), Qp(), ForceTrial(Eigen::Vector3d::UnitZ(), 0.1), options,
                                DodoStance()),
               std::invalid_argument);
}

TEST(PushLimitInput, BadSearchOptionsThrowInvalidArgument) {
  const PushTrial trial = ForceTrial(Eigen::Vector3d::UnitX(), 0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](double step, double resolution, double max_factor) {
    PushLimitOptions o;
    o.step_fraction = step;
    o.resolution_fraction = resolution;
    o.max_factor = max_factor;
    return o;
  };
  for (const PushLimitOptions& o :
       {with(0.0, 0.01, 3.0), with(-0.05, 0.01, 3.0), with(0.05, 0.1, 3.0), with(0.05, 0.01, 0.0),
        with(nan, 0.01, 3.0), with(0.05, nan, 3.0)}) {
    EXPECT_THROW(MeasurePushLimit(Dodo(), Qp(), trial, o, DodoStance()), std::invalid_argument)
        << o.step_fraction << " " << o.resolution_fraction << " " << o.max_factor;
  }
}

TEST(PushLimitInput, UnknownPresetIsAConfigErrorNamingIt) {
  try {
    sim::FindPreset(Dodo(), "no-such-preset");
    ADD_FAILURE() << "no exception";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-preset"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("qp"), std::string::npos) << e.what();  // known names
  }
}

}  // namespace
}  // namespace poise::sim
