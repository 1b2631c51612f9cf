// Push bounds against their closed forms and limits, the ankle-strategy bound against an
// independent integration of the linear inverted pendulum, and the support polygon (convex
// hull, distance to its edge) on hand-built and seeded random point sets.

#include "poise/math/push_bounds.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "poise/math/support_polygon.h"

namespace poise::math {
namespace {

// The hand-built case: m = 2 kg, g = 9.81 m/s^2, z = 0.5 m, d = 0.05 m, T = 0.3 s.
//   w       = sqrt(9.81 / 0.5) = sqrt(19.62)          = 4.429447 1/s
//   m w^2 d = 2 * 19.62 * 0.05                          = 1.962 N      (= m g d / z)
//   w T     = 1.328834,  e^(-wT) = 0.264786,  1 - e^(-wT) = 0.735214
//   F_max   = 1.962 / 0.735214                          = 2.66861 N
//   m w d   = 2 * 4.429447 * 0.05                       = 0.442945 N s
//   friction, mu = 0.8: mu m g = 0.8 * 2 * 9.81         = 15.696 N
//   torque:  m g d = 2 * 9.81 * 0.05                    = 0.981 N m
StanceGeometry HandStance() {
  StanceGeometry s;
  s.mass = 2.0;
  s.gravity = 9.81;
  s.com_height = 0.5;
  return s;
}
constexpr double kHandD = 0.05;  // m
constexpr double kHandT = 0.3;   // s
constexpr double kHandW = 4.429447;
constexpr double kHandForce = 2.66861;
constexpr double kHandImpulse = 0.442945;
constexpr double kHandSustained = 1.962;
constexpr double kHandMu = 0.8;
constexpr double kHandFriction = 15.696;
constexpr double kHandTorque = 0.981;
// the hand values above are rounded to 6-7 significant digits: half a unit in the last
// printed place of the worst of them (2.66861) is 5e-6.
constexpr double kHandTol = 5e-6;
// the same formula written out again here: a handful of roundings apart.
constexpr double kFormulaRelTol = 1e-14;

TEST(AnkleStrategyForceBound, MatchesTheHandComputedCase) {
  const StanceGeometry s = HandStance();
  EXPECT_NEAR(PendulumFrequency(s), kHandW, kHandTol);
  EXPECT_NEAR(AnkleStrategyForceBound(s, kHandD, kHandT), kHandForce, kHandTol);
  EXPECT_NEAR(AnkleStrategyImpulseBound(s, kHandD), kHandImpulse, kHandTol);
  EXPECT_NEAR(AnkleStrategyForceBound(s, kHandD, kSustained), kHandSustained, kHandTol);
}

TEST(AnkleStrategyForceBound, MatchesTheClosedFormOverASweep) {
  // F_max = m w^2 d / (1 - e^(-wT)), over several stances, distances and durations
  for (double m : {0.5, 4.02, 60.0}) {
    for (double z : {0.3, 0.9}) {
      StanceGeometry s;
      s.mass = m;
      s.gravity = 9.81;
      s.com_height = z;
      const double w = std::sqrt(9.81 / z);
      for (double d : {0.01, 0.08}) {
        for (double T : {0.02, 0.1, 0.5, 2.0}) {
          const double expected = m * w * w * d / (1.0 - std::exp(-w * T));
          EXPECT_NEAR(AnkleStrategyForceBound(s, d, T), expected, kFormulaRelTol * expected)
              << "m " << m << " z " << z << " d " << d << " T " << T;
        }
      }
    }
  }
}

TEST(AnkleStrategyForceBound, DecreasesWithDurationAndGrowsWithDistance) {
  const StanceGeometry s = HandStance();
  double previous = std::numeric_limits<double>::infinity();
  for (double T = 0.01; T < 5.0; T *= 1.5) {
    const double f = AnkleStrategyForceBound(s, kHandD, T);
    EXPECT_LT(f, previous) << "T " << T;
    previous = f;
  }
  EXPECT_GT(previous, AnkleStrategyForceBound(s, kHandD, kSustained));
  EXPECT_LT(AnkleStrategyForceBound(s, 0.03, kHandT), AnkleStrategyForceBound(s, 0.04, kHandT));
}

// wT / (1 - e^(-wT)) = 1 + wT/2 + (wT)^2/12 - (wT)^4/720 + ..., so the relative gap of
// F T above the impulse bound m w d lies in [wT/2, wT/2 + (wT)^2/12] for small wT. The
// only other error is the rounding of 1 - e^(-wT), ~1e-16 / (wT) <= 3e-12 at wT = 4e-5.
constexpr double kSeriesRoundoff = 1e-11;

TEST(AnkleStrategyForceBound, ShortPushTendsToTheImpulseBound) {
  const StanceGeometry s = HandStance();
  const double impulse = AnkleStrategyImpulseBound(s, kHandD);
  const double w = PendulumFrequency(s);
  double previous_gap = std::numeric_limits<double>::infinity();
  for (double T : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    const double x = w * T;
    const double gap = AnkleStrategyForceBound(s, kHandD, T) * T / impulse - 1.0;
    EXPECT_GE(gap, x / 2 - kSeriesRoundoff) << "T " << T;
    EXPECT_LE(gap, x / 2 + x * x / 12 + kSeriesRoundoff) << "T " << T;
    EXPECT_LT(gap, previous_gap) << "T " << T;  // shrinks as T -> 0
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-4);
}

// F_max / (m g d / z) - 1 = e^(-wT) / (1 - e^(-wT)) exactly; evaluated through a different
// route, a few roundings apart relative to 1.
constexpr double kLongGapTol = 1e-14;

TEST(AnkleStrategyForceBound, LongPushTendsToTheStaticBoundAndEqualsItWhenSustained) {
  const StanceGeometry s = HandStance();
  const double w = PendulumFrequency(s);
  const double sustained = s.mass * s.gravity * kHandD / s.com_height;  // m g d / z
  double previous_gap = std::numeric_limits<double>::infinity();
  for (double T : {0.5, 1.0, 2.0, 4.0}) {
    const double e = std::exp(-w * T);
    const double gap = AnkleStrategyForceBound(s, kHandD, T) / sustained - 1.0;
    EXPECT_NEAR(gap, e / (1.0 - e), kLongGapTol) << "T " << T;
    EXPECT_GT(gap, 0.0) << "T " << T;  // the bound approaches from above
    EXPECT_LT(gap, previous_gap) << "T " << T;
    previous_gap = gap;
  }
  // exactly the static bound at kSustained (w^2 = g / z up to the rounding of sqrt)
  EXPECT_NEAR(AnkleStrategyForceBound(s, kHandD, kSustained), sustained,
              kFormulaRelTol * sustained);
  EXPECT_TRUE(std::isfinite(AnkleStrategyForceBound(s, kHandD, kSustained)));
}

// --- the bound's meaning: the pendulum with the CoP pinned at the edge -----------------

struct PendulumState {
  double x = 0, v = 0;  // COM position from the polygon's edge (m) and velocity (m/s)
};

// x'' = w^2 (x - p) + F / m with p = 0 (the CoP at the edge), one RK4 step of h.
PendulumState Rk4Step(const PendulumState& s, double w, double accel_push, double h) {
  auto f = [&](const PendulumState& y) { return PendulumState{y.v, w * w * y.x + accel_push}; };
  auto add = [](const PendulumState& a, const PendulumState& k, double c) {
    return PendulumState{a.x + c * k.x, a.v + c * k.v};
  };
  const PendulumState k1 = f(s);
  const PendulumState k2 = f(add(s, k1, h / 2));
  const PendulumState k3 = f(add(s, k2, h / 2));
  const PendulumState k4 = f(add(s, k3, h));
  return PendulumState{s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
                       s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
}

PendulumState Integrate(PendulumState s, double w, double accel_push, double duration, double h) {
  const int n = static_cast<int>(std::lround(duration / h));
  for (int i = 0; i < n; ++i) s = Rk4Step(s, w, accel_push, duration / n);
  return s;
}

// RK4 with w h = 5e-4: local error ~(w h)^5 / 120 relative, ~1e-14 over the run, far below
// the 1% force margins, which move xi(T) by 1% of d e^(wT) (>= 5e-4 m here).
constexpr double kRk4Step = 1e-4;  // s
// at exactly F_max, xi(T) = 0 up to the integration error above (plus rounding of F_max).
constexpr double kXiAtBoundTol = 1e-9;  // m
constexpr double kCoast = 1.0;          // s without force after the push

TEST(AnkleStrategyForceBound, SeparatesCaughtFromFallingInTheIntegratedPendulum) {
  const StanceGeometry s = HandStance();
  const double w = PendulumFrequency(s);
  for (double T : {0.05, kHandT, 1.0}) {
    for (double d : {0.03, kHandD}) {
      const double f_max = AnkleStrategyForceBound(s, d, T);
      auto xi_after_push = [&](double force, PendulumState* end) {
        const PendulumState pushed =
            Integrate(PendulumState{-d, 0.0}, w, force / s.mass, T, kRk4Step);
        *end = Integrate(pushed, w, 0.0, kCoast, kRk4Step);
        return pushed.x + pushed.v / w;  // the divergent component xi = x + x'/w
      };
      PendulumState end;
      // at the bound: the COM ends the push exactly capturable
      EXPECT_NEAR(xi_after_push(f_max, &end), 0.0, kXiAtBoundTol) << "T " << T << " d " << d;
      // 1% below: caught -- xi stays <= 0 and the COM never reaches the edge
      EXPECT_LT(xi_after_push(0.99 * f_max, &end), 0.0) << "T " << T << " d " << d;
      EXPECT_LE(end.x + end.v / w, 0.0);
      EXPECT_LT(end.x, 0.0);
      // 1% above: falls over the edge -- xi > 0 and the COM ends beyond it, moving away
      EXPECT_GT(xi_after_push(1.01 * f_max, &end), 0.0) << "T " << T << " d " << d;
      EXPECT_GT(end.x, 0.0);
      EXPECT_GT(end.v, 0.0);
    }
  }
}

// --- one step: the lever grows by the reach, discounted by the touchdown time ---------

// The hand case again with a step of reach L = 0.1 m landing t_td = 0.3 s after the push
// began: e^(-w t_td) = 0.264786 (w t_td = w T above), lever d + L e^(-w t_td) = 0.0764786 m,
//   F_max = m w^2 lever / (1 - e^(-wT)) = 39.24 * 0.0764786 / 0.735214 = 4.08183 N
//   impulse m w lever = 2 * 4.429447 * 0.0764786                     = 0.677516 N s
constexpr double kHandReach = 0.1;       // m
constexpr double kHandTouchdown = 0.3;   // s
constexpr double kHandStepForce = 4.08183;
constexpr double kHandStepImpulse = 0.677516;

TEST(StepStrategyForceBound, MatchesTheHandComputedCase) {
  const StanceGeometry s = HandStance();
  EXPECT_NEAR(StepStrategyForceBound(s, kHandD, kHandReach, kHandTouchdown, kHandT),
              kHandStepForce, kHandTol);
  EXPECT_NEAR(StepStrategyImpulseBound(s, kHandD, kHandReach, kHandTouchdown), kHandStepImpulse,
              kHandTol);
}

TEST(StepStrategyForceBound, IsTheAnkleBoundWithoutReachOrForALateStep) {
  const StanceGeometry s = HandStance();
  for (double T : {0.05, kHandT, kSustained}) {
    EXPECT_NEAR(StepStrategyForceBound(s, kHandD, 0.0, kHandTouchdown, T),
                AnkleStrategyForceBound(s, kHandD, T),
                kFormulaRelTol * AnkleStrategyForceBound(s, kHandD, T));
    // a step 10 s later adds L e^(-44) ~ 1e-20 m: nothing
    EXPECT_NEAR(StepStrategyForceBound(s, kHandD, kHandReach, 10.0, T),
                AnkleStrategyForceBound(s, kHandD, T),
                kFormulaRelTol * AnkleStrategyForceBound(s, kHandD, T));
    // an earlier step, a longer reach: a larger bound
    EXPECT_GT(StepStrategyForceBound(s, kHandD, kHandReach, 0.2, T),
              StepStrategyForceBound(s, kHandD, kHandReach, kHandTouchdown, T));
    EXPECT_GT(StepStrategyForceBound(s, kHandD, 2 * kHandReach, kHandTouchdown, T),
              StepStrategyForceBound(s, kHandD, kHandReach, kHandTouchdown, T));
  }
}

// end_state(force): the capture point measured from the last polygon's edge once the push
// and the step are over, and the pendulum a coast later. At f_max the capture point ends on
// the edge (to the integration's error); 1% below it the pendulum is caught, 1% above it
// falls past the edge.
template <class EndState>
void ExpectTheBoundSeparates(const EndState& end_state, double f_max, double T, double t_td) {
  EXPECT_NEAR(end_state(f_max).first, 0.0, kXiAtBoundTol) << T << " " << t_td;
  const auto [xi_below, caught] = end_state(0.99 * f_max);
  EXPECT_LT(xi_below, 0.0) << T << " " << t_td;
  EXPECT_LT(caught.x, 0.0);
  const auto [xi_above, fallen] = end_state(1.01 * f_max);
  EXPECT_GT(xi_above, 0.0) << T << " " << t_td;
  EXPECT_GT(fallen.x, 0.0);
  EXPECT_GT(fallen.v, 0.0);
}

// The pendulum again, its centre of pressure at the stance edge until the touchdown, then
// at the new polygon's edge `reach` further; the push on for T (shorter or longer than the
// step). At 1% below the bound it is caught (the divergent component never passes the new
// edge and the COM stays short of it), at 1% above it falls past the new polygon.
TEST(StepStrategyForceBound, SeparatesCaughtFromFallingInTheIntegratedPendulum) {
  const StanceGeometry s = HandStance();
  const double w = PendulumFrequency(s);
  struct Case {
    double T, t_td, reach;
  };
  for (const Case c : {Case{0.05, 0.3, 0.1}, Case{0.3, 0.2, 0.05}, Case{1.0, 0.25, 0.1},
                       Case{0.1, 0.1, 0.08}}) {
    const double f_max = StepStrategyForceBound(s, kHandD, c.reach, c.t_td, c.T);
    // the state measured from the new edge once the coast after push and step is over
    auto end_state = [&](double force) {
      const double a = force / s.mass;
      PendulumState y{-kHandD, 0.0};
      // from the stance edge: the push, and the flight of the foot, whichever ends first
      const double first = std::min(c.T, c.t_td);
      y = Integrate(y, w, a, first, kRk4Step);
      if (c.T < c.t_td) y = Integrate(y, w, 0.0, c.t_td - c.T, kRk4Step);
      // touchdown: the centre of pressure jumps to the new edge, `reach` ahead
      y.x -= c.reach;
      if (c.T > c.t_td) y = Integrate(y, w, a, c.T - c.t_td, kRk4Step);
      const double xi = y.x + y.v / w;
      return std::make_pair(xi, Integrate(y, w, 0.0, kCoast, kRk4Step));
    };
    ExpectTheBoundSeparates(end_state, f_max, c.T, c.t_td);
  }
}

// --- one step off the edge: the stance sole alone holds the centre of pressure in the swing -

// The hand case with the step's gain L = 0.1 m and t_td = 0.3 s as above, but the stance
// sole's edge 0.03 m short of the double-support edge from the lift-off at t_lo = 0.1 s:
// e^(-w t_lo) = 0.642143, d_1 = 0.05 + 0.1 * 0.264786 - 0.03 (0.642143 - 0.264786)
// = 0.0651579 m, F_max = 39.24 * 0.0651579 / 0.735214 = 3.47762 N.
constexpr double kHandLoss = 0.03;     // m
constexpr double kHandLiftOff = 0.1;   // s
constexpr double kHandOffEdgeForce = 3.47762;

TEST(StepStrategyLever, MatchesTheHandComputedCaseAndTheBoundWithoutLoss) {
  const StanceGeometry s = HandStance();
  const OneStep off{kHandReach, kHandLoss, kHandLiftOff, kHandTouchdown};
  EXPECT_NEAR(StepStrategyForceBound(s, kHandD, off, kHandT), kHandOffEdgeForce, kHandTol);
  // no loss: the lift-off time does not matter, and it is the bound of the reach alone
  for (double t_lo : {0.0, 0.1, 0.3}) {
    const OneStep side_by_side{kHandReach, 0.0, t_lo, kHandTouchdown};
    EXPECT_NEAR(StepStrategyForceBound(s, kHandD, side_by_side, kHandT), kHandStepForce, kHandTol);
  }
  // lifting off at the touchdown (no swing) loses nothing; lifting off earlier loses more
  const OneStep no_swing{kHandReach, kHandLoss, kHandTouchdown, kHandTouchdown};
  EXPECT_NEAR(StepStrategyForceBound(s, kHandD, no_swing, kHandT), kHandStepForce, kHandTol);
  const OneStep earlier{kHandReach, kHandLoss, 0.0, kHandTouchdown};
  EXPECT_LT(StepStrategyForceBound(s, kHandD, earlier, kHandT), kHandOffEdgeForce);
}

// The pendulum with its centre of pressure at the double-support edge until the lift-off,
// `loss` behind it until the touchdown, `gain` beyond it after, the push on for T (ending
// before, during or after the swing): caught at 1% below the bound, fallen at 1% above.
TEST(StepStrategyLever, SeparatesCaughtFromFallingInTheIntegratedPendulum) {
  const StanceGeometry s = HandStance();
  const double w = PendulumFrequency(s);
  struct Case {
    double T, t_lo, t_td, gain, loss;
  };
  for (const Case c : {Case{0.05, 0.1, 0.3, 0.1, 0.03}, Case{0.15, 0.1, 0.3, 0.1, 0.04},
                       Case{0.5, 0.05, 0.25, 0.08, 0.02}, Case{0.1, 0.0, 0.2, 0.15, 0.05}}) {
    const OneStep step{c.gain, c.loss, c.t_lo, c.t_td};
    const double f_max = StepStrategyForceBound(s, kHandD, step, c.T);
    // the COM measured from the centre of pressure, which moves at the lift-off and the
    // touchdown; the push's end is one more event
    auto end_state = [&](double force) {
      const double a = force / s.mass;
      PendulumState y{-kHandD, 0.0};
      std::array<double, 3> events = {c.t_lo, c.t_td, c.T};
      std::sort(events.begin(), events.end());
      double t = 0;
      bool lifted = false, landed = false;
      for (const double e : events) {
        // the push is on until T, itself an event, so no stretch straddles it
        y = Integrate(y, w, t < c.T ? a : 0.0, e - t, kRk4Step);
        t = e;
        if (!lifted && t >= c.t_lo) {
          lifted = true;
          y.x += c.loss;  // the centre of pressure back to the stance sole's edge
        }
        if (!landed && t >= c.t_td) {
          landed = true;
          y.x -= c.loss + c.gain;  // on to the new polygon's edge
        }
      }
      const double xi = y.x + y.v / w;
      return std::make_pair(xi, Integrate(y, w, 0.0, kCoast, kRk4Step));
    };
    ExpectTheBoundSeparates(end_state, f_max, c.T, c.t_td);
  }
}

TEST(FrictionForceBound, IsMuTimesTheWeight) {
  const StanceGeometry s = HandStance();
  EXPECT_NEAR(FrictionForceBound(s, kHandMu), kHandFriction, kHandTol);
  EXPECT_NEAR(FrictionForceBound(s, 0.3), 0.3 * 2.0 * 9.81, kFormulaRelTol * 6.0);
  EXPECT_EQ(FrictionForceBound(s, 0.0), 0.0);
  // it equals the sustained ankle bound exactly when the lever is capped at mu z
  EXPECT_NEAR(FrictionForceBound(s, kHandMu),
              AnkleStrategyForceBound(s, kHandMu * s.com_height, kSustained),
              kFormulaRelTol * kHandFriction);
}

TEST(StaticTorqueBound, IsTheWeightTimesTheDistance) {
  const StanceGeometry s = HandStance();
  EXPECT_NEAR(StaticTorqueBound(s, kHandD), kHandTorque, kHandTol);
  EXPECT_NEAR(StaticTorqueBound(s, 0.12), 2.0 * 9.81 * 0.12, kFormulaRelTol * 3.0);
  EXPECT_EQ(StaticTorqueBound(s, 0.0), 0.0);
}

// --- support polygon -----------------------------------------------------------------

using Points = std::vector<Eigen::Vector2d>;

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// strictly convex and counter-clockwise: every consecutive triple turns left
void ExpectStrictlyConvexCcw(const Points& hull) {
  ASSERT_GE(hull.size(), 3u);
  for (size_t i = 0; i < hull.size(); ++i) {
    const size_t j = (i + 1) % hull.size(), k = (i + 2) % hull.size();
    EXPECT_GT(Cross(hull[i], hull[j], hull[k]), 0.0) << "vertex " << j;
  }
}

bool Contains(const Points& set, const Eigen::Vector2d& p) {
  return std::find(set.begin(), set.end(), p) != set.end();
}

// A sole 0.2 x 0.1 m at (1, 2, 0.5) turned 90 deg about z, shrunk to 0.5: its corners
// (+-0.05 along the turned x, i.e. along W's y; +-0.025 along W's -x) in the documented
// order, exact to rounding of the rotation (cos 90 deg ~ 6e-17).
TEST(SoleCorners, TurnedAndShrunkInTheDocumentedOrder) {
  SoleLimits sole;
  sole.half_length = 0.1;
  sole.half_width = 0.05;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Points corners = {Eigen::Vector2d(9, 9)};  // appended after what is there
  AppendSoleCorners(sole, Eigen::Vector3d(1, 2, 0.5), R, 0.5, &corners);
  ASSERT_EQ(corners.size(), 5u);
  EXPECT_EQ(corners[0], Eigen::Vector2d(9, 9));
  const Points expected = {{1 - 0.025, 2 + 0.05}, {1 + 0.025, 2 + 0.05}, {1 - 0.025, 2 - 0.05}, {1 + 0.025, 2 - 0.05}};
  for (int k = 0; k < 4; ++k) EXPECT_LT((corners[k + 1] - expected[k]).norm(), 1e-15) << k;
}

TEST(ConvexHull, SquareWithInteriorAndCollinearPointsKeepsOnlyTheCorners) {
  Points points = {{0.5, 0.5}, {1, 0.25}, {0, 0},   {0.5, 0},  {1, 1}, {0.2, 0.7},
                   {0, 1},     {0.5, 1},  {1, 0},   {0, 0.5},  {1, 1}, {0.25, 0},
                   {0.9, 0.1}, {1, 0.75}, {0, 0.3}, {0.75, 1}, {0, 0}};
  const Points hull = ConvexHull(points);
  ASSERT_EQ(hull.size(), 4u);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                        Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)}) {
    EXPECT_TRUE(Contains(hull, corner)) << corner.transpose();
  }
  ExpectStrictlyConvexCcw(hull);
}

TEST(ConvexHull, FewerThanThreeDistinctPointsAreReturnedAsTheyAre) {
  EXPECT_TRUE(ConvexHull({}).empty());
  EXPECT_EQ(ConvexHull({{1, 2}}).size(), 1u);
  EXPECT_EQ(ConvexHull({{1, 2}, {1, 2}, {1, 2}}).size(), 1u);
  EXPECT_EQ(ConvexHull({{1, 2}, {3, 4}, {1, 2}}).size(), 2u);
  // collinear points reduce to the segment's ends
  const Points segment = ConvexHull({{0, 0}, {2, 2}, {1, 1}, {0.5, 0.5}});
  ASSERT_EQ(segment.size(), 2u);
  EXPECT_TRUE(Contains(segment, Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(Contains(segment, Eigen::Vector2d(2, 2)));
}

// the orientation test of a point on an edge of a hull of O(1) coordinates: rounding-level
constexpr double kOnHullTol = 1e-12;

void ExpectHullOf(const Points& points, const Points& hull) {
  ExpectStrictlyConvexCcw(hull);
  for (const Eigen::Vector2d& v : hull) EXPECT_TRUE(Contains(points, v));
  for (const Eigen::Vector2d& p : points) {
    for (size_t i = 0; i < hull.size(); ++i) {
      EXPECT_GE(Cross(hull[i], hull[(i + 1) % hull.size()], p), -kOnHullTol)
          << p.transpose() << " outside edge " << i;
    }
  }
}

TEST(ConvexHull, RandomCloudsLieInsideOrOnTheirHull) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_int_distribution<int> count(3, 60);
  for (int trial = 0; trial < 200; ++trial) {
    Points points(count(rng));
    for (Eigen::Vector2d& p : points) p = Eigen::Vector2d(coord(rng), coord(rng));
    const Points hull = ConvexHull(points);
    ExpectHullOf(points, hull);
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(ConvexHull, RandomGridCloudsWithDuplicatesAndCollinearPoints) {
  // small integer grids: many duplicates and exactly collinear points; integer coordinates
  // make every orientation test exact, so strict convexity checks the collinear removal
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 4);
  std::uniform_int_distribution<int> count(3, 40);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Points points(count(rng));
    for (Eigen::Vector2d& p : points) p = Eigen::Vector2d(coord(rng), coord(rng));
    const Points hull = ConvexHull(points);
    if (hull.size() < 3) continue;  // all collinear: checked above
    ExpectHullOf(points, hull);
    ++checked;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(checked, 250);
}

// ---- distance to the edge

// A rectangle x in [1.0, 1.4], y in [2.0, 2.2], counter-clockwise.
Points Rectangle() { return ConvexHull({{1.0, 2.0}, {1.4, 2.0}, {1.4, 2.2}, {1.0, 2.2}}); }
// intersections of a ray with axis-aligned edges: a subtraction and a division each.
constexpr double kDistanceTol = 1e-12;  // m

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d Dir(double deg) {
  const double a = deg * kPi / 180.0;
  return Eigen::Vector2d(std::cos(a), std::sin(a));
}

TEST(DistanceToEdge, FromTheCentreOfARectangle) {
  const Points rect = Rectangle();
  const Eigen::Vector2d centre(1.2, 2.1);
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(0)), 0.2, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(180)), 0.2, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(90)), 0.1, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(-90)), 0.1, kDistanceTol);
  // 45 deg: the top edge (0.1 up) comes before the right one (0.2 across): 0.1 / sin 45
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(45)), 0.1 * std::sqrt(2.0), kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(-135)), 0.1 * std::sqrt(2.0), kDistanceTol);
  // a shallow direction hits the right edge: 0.2 / cos 20 (its rise 0.073 < 0.1)
  EXPECT_NEAR(DistanceToEdge(rect, centre, Dir(20)), 0.2 / std::cos(20 * kPi / 180), kDistanceTol);
}

TEST(DistanceToEdge, FromAnOffCentrePointTellsTheDirectionsApart) {
  // from (1.1, 2.05): 0.3 to the right, 0.1 to the left, 0.15 up, 0.05 down
  const Points rect = Rectangle();
  const Eigen::Vector2d from(1.1, 2.05);
  EXPECT_NEAR(DistanceToEdge(rect, from, Dir(0)), 0.3, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, from, Dir(180)), 0.1, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, from, Dir(90)), 0.15, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, from, Dir(-90)), 0.05, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, from, Dir(45)), 0.15 * std::sqrt(2.0), kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, from, Dir(-135)), 0.05 * std::sqrt(2.0), kDistanceTol);
  // on the boundary: nothing left outward, the full width inward
  const Eigen::Vector2d on_left(1.0, 2.1);
  EXPECT_NEAR(DistanceToEdge(rect, on_left, Dir(180)), 0.0, kDistanceTol);
  EXPECT_NEAR(DistanceToEdge(rect, on_left, Dir(0)), 0.4, kDistanceTol);
}

TEST(DistanceToEdge, MatchesTheRayHitOnRandomPolygons) {
  // the point at the returned distance is on the hull's boundary (on one edge's line, inside
  // all others), and a little beyond it is outside
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> weight(0.05, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Points points(12);
    for (Eigen::Vector2d& p : points) p = Eigen::Vector2d(coord(rng), coord(rng));
    const Points hull = ConvexHull(points);
    // an interior point: a convex combination of the vertices with positive weights
    Eigen::Vector2d from = Eigen::Vector2d::Zero();
    double total = 0;
    for (const Eigen::Vector2d& v : hull) {
      const double wgt = weight(rng);
      from += wgt * v;
      total += wgt;
    }
    from /= total;
    const Eigen::Vector2d dir = Dir(angle(rng) * 180 / kPi);
    const double t = DistanceToEdge(hull, from, dir);
    ASSERT_GT(t, 0.0);
    double min_side = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
      const double side = Cross(a, b, from + t * dir) / (b - a).norm();  // signed distance
      min_side = std::min(min_side, side);
    }
    EXPECT_NEAR(min_side, 0.0, kDistanceTol) << "trial " << trial;
    EXPECT_GT(DistanceToEdge(hull, from + 0.999 * t * dir, dir), 0.0);
    EXPECT_EQ(DistanceToEdge(hull, from + 1.001 * t * dir, dir), 0.0);
  }
}

TEST(DistanceToEdge, OutsidePointsAndDegeneratePolygonsGiveZero) {
  const Points rect = Rectangle();
  // outside, on either side, looking towards the polygon or away from it
  EXPECT_EQ(DistanceToEdge(rect, Eigen::Vector2d(0.9, 2.1), Dir(0)), 0.0);
  EXPECT_EQ(DistanceToEdge(rect, Eigen::Vector2d(0.9, 2.1), Dir(180)), 0.0);
  EXPECT_EQ(DistanceToEdge(rect, Eigen::Vector2d(1.2, 2.3), Dir(-90)), 0.0);
  EXPECT_EQ(DistanceToEdge(rect, Eigen::Vector2d(1.5, 1.9), Dir(135)), 0.0);
  // no area: empty, a point, a segment, three collinear points
  const Eigen::Vector2d origin(0.0, 0.0);
  EXPECT_EQ(DistanceToEdge({}, origin, Dir(0)), 0.0);
  EXPECT_EQ(DistanceToEdge({{0, 0}}, origin, Dir(0)), 0.0);
  EXPECT_EQ(DistanceToEdge({{-1, 0}, {1, 0}}, origin, Dir(0)), 0.0);
  const Points collinear = {{-1, 0}, {0, 0}, {1, 0}};
  for (double deg : {0.0, 45.0, 90.0, 180.0, -90.0}) {
    EXPECT_EQ(DistanceToEdge(collinear, origin, Dir(deg)), 0.0) << deg;
    EXPECT_EQ(DistanceToEdge(collinear, Eigen::Vector2d(0, 0.5), Dir(deg)), 0.0) << deg;
  }
}

}  // namespace
}  // namespace poise::math
