// The push observer: on a point mass pushed by a step force, its estimate is the push
// low-passed at the observer's gain.

#include "poise/control/push_observer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fictitious_biped.h"

namespace poise::control {
namespace {

constexpr double kDt = 0.001;   // s, one control tick
constexpr double kGain = 50.0;  // 1/s
// The discrete observer (integral by the rectangle rule at dt = 1 ms, K dt = 0.05) follows
// the continuous first-order response 1 - exp(-K t) to within about K dt / 2 = 2.5% of the
// step; 3% of it is the tolerance below.
constexpr double kResponseTol = 0.03;

// Simulates m dv/dt = f_ground + f_ext by explicit Euler, feeding the observer the ground
// force it "planned" (the truth here), and returns the estimate after `seconds`.
Eigen::Vector2d Simulate(const RobotInfo& info, const Eigen::Vector2d& push, double seconds,
                         PushObserver* obs) {
  RobotState s;
  s.Resize(info);
  s.v_WCom.setZero();
  const Eigen::Vector3d ground(1.5, -0.5, info.mass * info.gravity);  // a ground force, N
  Eigen::Vector2d estimate = Eigen::Vector2d::Zero();
  const int ticks = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k <= ticks; ++k) {
    s.time = k * kDt;
    estimate = obs->Update(info, kGain, s, ground);
    // the horizontal momentum changes by the ground force and the push over the next tick
    s.v_WCom.head<2>() += kDt * (ground.head<2>() + push) / info.mass;
  }
  return estimate;
}

TEST(PushObserver, StepPushIsLowPassedAtTheGain) {
  const RobotInfo info = testing::MakeBipedInfo();
  const Eigen::Vector2d push(6.0, -4.0);  // N
  for (const double t : {1.0 / kGain, 2.0 / kGain, 5.0 / kGain}) {
    PushObserver obs;
    const Eigen::Vector2d r = Simulate(info, push, t, &obs);
    const double expected = 1.0 - std::exp(-kGain * t);
    EXPECT_NEAR(r.x() / push.x(), expected, kResponseTol) << "t = " << t;
    EXPECT_NEAR(r.y() / push.y(), expected, kResponseTol) << "t = " << t;
  }
  // no push, no estimate: the ground force the observer was told about is all there is
  PushObserver quiet;
  EXPECT_LT(Simulate(info, Eigen::Vector2d::Zero(), 0.5, &quiet).norm(), 1e-9);
}

TEST(PushObserver, ZeroGainAndTimeGapsGiveZero) {
  const RobotInfo info = testing::MakeBipedInfo();
  RobotState s;
  s.Resize(info);
  PushObserver obs;
  s.v_WCom = Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_EQ(obs.Update(info, 0.0, s, Eigen::Vector3d::Zero()), Eigen::Vector2d::Zero());
  s.time = 0.001;
  s.v_WCom.x() = 2.0;  // a jump a push would cause; with zero gain, still nothing
  EXPECT_EQ(obs.Update(info, 0.0, s, Eigen::Vector3d::Zero()), Eigen::Vector2d::Zero());
  // with a gain, a jump after a pause of a second restarts rather than reading as a push
  obs.Reset();
  EXPECT_EQ(obs.Update(info, kGain, s, Eigen::Vector3d::Zero()), Eigen::Vector2d::Zero());
  s.time = 1.001;
  s.v_WCom.x() = 5.0;
  EXPECT_EQ(obs.Update(info, kGain, s, Eigen::Vector3d::Zero()), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace poise::control
