// The capture-point law for the horizontal COM force: an exact PD inside the polygon, the
// centre of pressure clamped to the polygon outside it.

#include "poise/control/capture_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control/fictitious_biped.h"
#include "poise/math/support_polygon.h"

namespace poise::control {
namespace {

// forces of O(10 N) from a few products and a square root: rounding only
constexpr double kForceTol = 1e-9;
// a point on the polygon's boundary, from the ray clamp: rounding of O(0.1 m) lengths
constexpr double kBoundaryTol = 1e-12;
const Eigen::Vector2d kNoPush = Eigen::Vector2d::Zero();

class CapturePointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    state_ = testing::MakeBipedState(info_, rng_);
    targets_.p_WCom = state_.p_WCom;
    params_.gain = 10.0;
  }
  double Omega() const {
    const double ground = 0.5 * (state_.contacts[0].p_WC.z() + state_.contacts[1].p_WC.z());
    return std::sqrt(info_.gravity / (state_.p_WCom.z() - ground));
  }
  // The shrunk soles' hull, computed here from the corners.
  std::vector<Eigen::Vector2d> Polygon() const {
    std::vector<Eigen::Vector2d> corners;
    for (size_t i = 0; i < state_.contacts.size(); ++i) {
      const double a = sole_margin_ * info_.contacts[i].sole.half_length;
      const double b = sole_margin_ * info_.contacts[i].sole.half_width;
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
          const Eigen::Vector3d p =
              state_.contacts[i].p_WC + state_.contacts[i].R_WC * Eigen::Vector3d(sx * a, sy * b, 0);
          corners.emplace_back(p.x(), p.y());
        }
      }
    }
    return math::ConvexHull(corners);
  }

  std::mt19937 rng_{77};
  RobotInfo info_ = testing::MakeBipedInfo();
  RobotState state_;
  BalanceTargets targets_;
  CapturePointParams params_;  // no hip strategy unless a test sets one
  double sole_margin_ = 0.9;
  CapturePointLaw law_{info_};
};

TEST_F(CapturePointTest, AtTargetAtRestIsZero) {
  state_.v_WCom.setZero();
  Eigen::Vector2d cop;
  const Eigen::Vector2d f = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
  EXPECT_LT(f.norm(), kForceTol);
  EXPECT_LT((cop - state_.p_WCom.head<2>()).norm(), kBoundaryTol);
}

TEST_F(CapturePointTest, InsideThePolygonItIsAPd) {
  // p_cmd inside the polygon: f = -m w k (x - x_d) - m (w + k) v  (from p_cmd's formula)
  const double m = info_.mass, w = Omega(), k = params_.gain;
  targets_.p_WCom.head<2>() += Eigen::Vector2d(0.004, -0.003);
  state_.v_WCom = Eigen::Vector3d(0.01, 0.02, 0.0);
  Eigen::Vector2d cop;
  const Eigen::Vector2d f = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
  const Eigen::Vector2d e = state_.p_WCom.head<2>() - targets_.p_WCom.head<2>();
  const Eigen::Vector2d expected = -m * w * k * e - m * (w + k) * state_.v_WCom.head<2>();
  EXPECT_LT((f - expected).norm(), kForceTol) << f.transpose() << " vs " << expected.transpose();
  EXPECT_GT(math::DistanceToEdge(Polygon(), cop, Eigen::Vector2d::UnitX()), 0.0);
}

TEST_F(CapturePointTest, OutsideThePolygonTheCopIsClamped) {
  // a fast sideways COM: the commanded CoP lies far outside, so it is clamped onto the
  // boundary and the force is what that CoP gives, m w^2 (x - p)
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  const std::vector<Eigen::Vector2d> polygon = Polygon();
  for (int trial = 0; trial < 20; ++trial) {
    const double a = angle(rng_);
    state_.v_WCom = Eigen::Vector3d(2.0 * std::cos(a), 2.0 * std::sin(a), 0.0);
    Eigen::Vector2d cop;
    const Eigen::Vector2d f = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
    // on the boundary: inside, with no room left along the direction of the clamp
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& v : polygon) centre += v;
    centre /= static_cast<double>(polygon.size());
    const Eigen::Vector2d out = (cop - centre).normalized();
    EXPECT_LT(math::DistanceToEdge(polygon, centre, out) - (cop - centre).norm(), kBoundaryTol);
    const double w = Omega();
    const Eigen::Vector2d expected = info_.mass * w * w * (state_.p_WCom.head<2>() - cop);
    EXPECT_LT((f - expected).norm(), kForceTol);
    // the force opposes the velocity
    EXPECT_LT(f.dot(state_.v_WCom.head<2>()), 0.0);
  }
}

// The hip strategy: with the CoP clamped, the pivot goes up to hip_reach further along the
// base's heading, the force is the pivot's, and the moment about the COM is that of the
// pivot's force acting at the CoP; sideways, and with the base turned past hip_max_tilt,
// there is none.
TEST_F(CapturePointTest, HipStrategyMovesThePivotAlongTheHeadingOnly) {
  params_.hip = HipStrategy{0.02, 0.35};
  const double w = Omega();
  const double mg = info_.mass * info_.gravity;
  const Eigen::Vector3d x_B = state_.q_WB.normalized() * Eigen::Vector3d::UnitX();
  const Eigen::Vector2d h = Eigen::Vector2d(x_B.x(), x_B.y()).normalized();
  // fast forward: far outside along the heading
  state_.v_WCom.head<2>() = 2.0 * h;
  Eigen::Vector2d cop, moment;
  Eigen::Vector2d f = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop, &moment);
  const Eigen::Vector2d cmp = state_.p_WCom.head<2>() - f / (info_.mass * w * w);
  EXPECT_NEAR((cmp - cop).dot(h), params_.hip->reach, 1e-9);
  EXPECT_NEAR((cmp - cop).dot(Eigen::Vector2d(-h.y(), h.x())), 0.0, 1e-9);
  // (p - cmp, 0) x (f, m g), x and y parts
  const Eigen::Vector3d expected =
      Eigen::Vector3d((cop - cmp).x(), (cop - cmp).y(), 0).cross(Eigen::Vector3d(f.x(), f.y(), mg));
  EXPECT_LT((moment - expected.head<2>()).norm(), kForceTol);
  // sideways: the ankle strategy alone
  state_.v_WCom.head<2>() = 2.0 * Eigen::Vector2d(-h.y(), h.x());
  f = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop, &moment);
  EXPECT_LT((f - info_.mass * w * w * (state_.p_WCom.head<2>() - cop)).norm(), kForceTol);
  EXPECT_EQ(moment, Eigen::Vector2d::Zero());
  // forward again, the base already turned by hip_max_tilt: no reach left
  state_.v_WCom.head<2>() = 2.0 * h;
  targets_.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY())) * state_.q_WB.normalized();
  f = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop, &moment);
  EXPECT_LT((f - info_.mass * w * w * (state_.p_WCom.head<2>() - cop)).norm(), kForceTol);
  EXPECT_LT(moment.norm(), kForceTol);
}

TEST_F(CapturePointTest, NoActiveContactGivesNoForce) {
  for (ContactState& c : state_.contacts) c.active = false;
  state_.v_WCom = Eigen::Vector3d(1, 0, 0);
  Eigen::Vector2d cop;
  EXPECT_EQ(law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop), Eigen::Vector2d::Zero());
}

// A known external force is met by the centre of pressure: while the shifted centre stays
// inside the polygon, the ground's horizontal force changes by exactly minus the push.
TEST_F(CapturePointTest, ExternalForceIsCancelledInsideThePolygon) {
  state_.v_WCom.setZero();
  Eigen::Vector2d cop0, cop1;
  const Eigen::Vector2d f0 = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop0);
  const Eigen::Vector2d push(3.0, -2.0);  // N: a CoP shift of ~1 cm for this 30 kg biped
  const Eigen::Vector2d f1 = law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, push, &cop1);
  EXPECT_LT((f1 - f0 + push).norm(), kForceTol);
  const double w = Omega();
  EXPECT_LT((cop1 - cop0 - push / (info_.mass * w * w)).norm(), kBoundaryTol);
  // far beyond what the feet can resist, the centre of pressure stops at the boundary
  Eigen::Vector2d cop2;
  law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, 1e4 * push, &cop2);
  EXPECT_LT(math::DistanceToEdge(Polygon(), cop2, push.normalized()), 1e-9);
}

// A foot whose load a schedule limits while it rises (landing from a step, its load ramping
// up) takes the centre of pressure with it by its share: with the right foot allowed a
// quarter of the weight, the clamped centre goes past the left sole towards it, but no
// farther than the weighted sole positions allow. A falling limit (a foot unloading to
// lift off) leaves the centre of pressure on the other sole at once.
TEST_F(CapturePointTest, ALoadingFootTakesTheCentreOfPressureItsShareOfTheWay) {
  const double weight = info_.mass * info_.gravity, share = 0.25;
  state_.v_WCom = Eigen::Vector3d(0.0, -3.0, 0.0);  // far towards the right foot
  const double y_left = state_.contacts[0].p_WC.y(), y_right = state_.contacts[1].p_WC.y();
  const double b_left = sole_margin_ * info_.contacts[0].sole.half_width;
  const double b_right = sole_margin_ * info_.contacts[1].sole.half_width;
  Eigen::Vector2d cop;
  // landing: from no load to a quarter of the weight
  state_.contacts[1].max_normal_force = 0;
  law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
  EXPECT_GE(cop.y(), y_left - b_left - kBoundaryTol);  // the left sole alone
  state_.contacts[1].max_normal_force = share * weight;
  law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
  // beyond the left sole's inner edge, within what 75% on the left sole and 25% on the
  // right one can reach
  EXPECT_LT(cop.y(), y_left - b_left - 1e-3);
  const double lowest = (1 - share) * (y_left - b_left) + share * (y_right - b_right);
  EXPECT_GE(cop.y(), lowest - kBoundaryTol);
  // unloading: from the whole weight down to the same quarter, the left sole alone
  law_.Reset();
  state_.contacts[1].max_normal_force = std::numeric_limits<double>::infinity();
  law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
  EXPECT_LT(cop.y(), y_left - b_left - 1e-3);  // both soles
  state_.contacts[1].max_normal_force = share * weight;
  law_.HorizontalForce(info_, params_, sole_margin_, targets_, state_, kNoPush, &cop);
  EXPECT_GE(cop.y(), y_left - b_left - kBoundaryTol);
}

}  // namespace
}  // namespace poise::control
