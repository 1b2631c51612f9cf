// The disturbances (sim/disturbances.h) on Dodo's model: where a push's wrench goes in
// xfrc_applied, its time window, the perturbation on top, and the refused pushes.

#include "poise/sim/disturbances.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "poise/mujoco/model.h"
#include "support/dodo.h"

namespace poise::sim {
namespace {

using testing::Dodo;

// sums and one cross product of O(10) N and O(0.1) m numbers, in doubles
constexpr double kExact = 1e-12;

using Wrench = Eigen::Matrix<double, 6, 1>;

// Dodo at its keyframe, kinematics current (subtree_com and xipos as after mj_step1).
mujoco::DataPtr Standing() {
  mujoco::DataPtr d = mujoco::MakeData(Dodo().model());
  Dodo().ResetToKeyframe(d.get());
  return d;
}

Wrench Applied(const mjData* d, int body) {
  return Eigen::Map<const Wrench>(d->xfrc_applied + 6 * body);
}

// the bodies other than `except` carry no applied wrench
void ExpectNothingElse(const mjData* d, std::vector<int> except) {
  for (int b = 0; b < Dodo().model()->nbody; ++b) {
    if (std::find(except.begin(), except.end(), b) != except.end()) continue;
    EXPECT_EQ(Applied(d, b), Wrench::Zero()) << "body " << b;
  }
}

Push Force(const Eigen::Vector3d& direction, double magnitude, double start, double duration) {
  Push p;
  p.kind = PushKind::kForce;
  p.direction = direction.normalized();
  p.magnitude = magnitude;
  p.start = start;
  p.duration = duration;
  return p;
}

TEST(Disturbances, ForceAtTheWholeBodyComAddsTheMomentThatMovesItThere) {
  const int base = Dodo().base_body();
  const Push push = Force({1, 2, 0.5}, 10, 1.0, 0.1);
  Disturbances disturbances(Dodo().model(), base, {push});
  mujoco::DataPtr d = Standing();
  d->time = 1.05;
  disturbances.Apply(d.get());
  const Eigen::Vector3d f = push.vector();
  const Eigen::Vector3d p_com(d->subtree_com + 3 * base);
  const Eigen::Vector3d p_body(d->xipos + 3 * base);
  const Wrench w = Applied(d.get(), base);
  EXPECT_LT((w.head<3>() - f).norm(), kExact);
  // the moment at the base's COM is not a small one (the whole-body COM is centimetres
  // from it), and about the whole-body COM the wrench has none:
  // tau_Com = tau_Body + (p_Body - p_Com) x f = 0
  EXPECT_GT((p_com - p_body).norm(), 0.01);
  EXPECT_GT(w.tail<3>().norm(), 0.1);
  EXPECT_LT((w.tail<3>() + (p_body - p_com).cross(w.head<3>())).norm(), kExact);
  ExpectNothingElse(d.get(), {base});
  EXPECT_EQ(disturbances.force_W(), f);
  EXPECT_EQ(disturbances.torque_W(), Eigen::Vector3d::Zero());
}

TEST(Disturbances, PushOnANamedBodyActsAtItsComAndATorqueOnTheBase) {
  const int base = Dodo().base_body();
  Push on_foot = Force({0, 1, 0}, 4, 0.0, 1.0);
  on_foot.body = "l_foot";
  Push torque = Force({1, 0, 0}, 3, 0.0, 1.0);
  torque.kind = PushKind::kTorque;
  Disturbances disturbances(Dodo().model(), base, {on_foot, torque});
  mujoco::DataPtr d = Standing();
  d->time = 0.5;
  disturbances.Apply(d.get());
  const int foot = mj_name2id(Dodo().model(), mjOBJ_BODY, "l_foot");
  ASSERT_GT(foot, 0);
  Wrench expected_foot, expected_base;
  expected_foot << 0, 4, 0, 0, 0, 0;
  expected_base << 0, 0, 0, 3, 0, 0;
  EXPECT_EQ(Applied(d.get(), foot), expected_foot);
  EXPECT_EQ(Applied(d.get(), base), expected_base);
  ExpectNothingElse(d.get(), {base, foot});
  EXPECT_EQ(disturbances.force_W(), Eigen::Vector3d(0, 4, 0));
  EXPECT_EQ(disturbances.torque_W(), Eigen::Vector3d(3, 0, 0));
}

TEST(Disturbances, InactiveOutsideItsWindowAndNothingLeftOver) {
  const int base = Dodo().base_body();
  Disturbances disturbances(Dodo().model(), base, {Force({1, 0, 0}, 10, 1.0, 0.1)});
  mujoco::DataPtr d = Standing();
  // [start, start + duration): active from its start, not at its end
  for (const auto& [time, active] :
       std::vector<std::pair<double, bool>>{{0.0, false}, {0.999, false}, {1.0, true},
                                            {1.099, true}, {1.1, false}, {2.0, false}}) {
    SCOPED_TRACE(time);
    for (int i = 0; i < 6 * Dodo().model()->nbody; ++i) d->xfrc_applied[i] = 99;  // stale
    d->time = time;
    disturbances.Apply(d.get());
    EXPECT_EQ(Applied(d.get(), base)(0), active ? 10.0 : 0.0);
    ExpectNothingElse(d.get(), {base});
    EXPECT_EQ(disturbances.force_W().x(), active ? 10.0 : 0.0);
  }
}

TEST(Disturbances, PerturbationIsAddedOnTopAndNotCountedAsAPush) {
  const int base = Dodo().base_body();
  Push torque = Force({0, 0, 1}, 2, 0.0, 1.0);
  torque.kind = PushKind::kTorque;
  Disturbances disturbances(Dodo().model(), base, {torque});
  disturbances.SetPerturbation(base, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6));
  mujoco::DataPtr d = Standing();
  d->time = 0.5;
  disturbances.Apply(d.get());
  Wrench expected;
  expected << 1, 2, 3, 4, 5, 6 + 2;
  EXPECT_EQ(Applied(d.get(), base), expected);
  EXPECT_EQ(disturbances.force_W(), Eigen::Vector3d::Zero());
  EXPECT_EQ(disturbances.torque_W(), Eigen::Vector3d(0, 0, 2));
  // body 0 clears it
  disturbances.SetPerturbation(0, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6));
  disturbances.Apply(d.get());
  expected << 0, 0, 0, 0, 0, 2;
  EXPECT_EQ(Applied(d.get(), base), expected);
  ExpectNothingElse(d.get(), {base});
  // ids out of range are refused
  EXPECT_THROW(disturbances.SetPerturbation(-1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(disturbances.SetPerturbation(Dodo().model()->nbody, Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

TEST(Disturbances, AddedPushesActAndResetDropsThemAndThePerturbation) {
  const int base = Dodo().base_body();
  Disturbances disturbances(Dodo().model(), base, {Force({1, 0, 0}, 10, 5.0, 0.1)});
  disturbances.Add(Force({0, 1, 0}, 3, 0.0, 1.0));
  disturbances.SetPerturbation(base, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero());
  ASSERT_EQ(disturbances.pushes().size(), 2u);
  mujoco::DataPtr d = Standing();
  d->time = 0.5;
  disturbances.Apply(d.get());
  EXPECT_EQ(Applied(d.get(), base).head<3>(), Eigen::Vector3d(0, 3, 1));
  disturbances.Reset();
  EXPECT_EQ(disturbances.pushes().size(), 1u);
  EXPECT_EQ(disturbances.force_W(), Eigen::Vector3d::Zero());
  disturbances.Apply(d.get());
  ExpectNothingElse(d.get(), {});
}

TEST(Disturbances, BadPushesAreRefusedNamingThem) {
  const int base = Dodo().base_body();
  const auto message = [&](const std::vector<Push>& pushes) {
    try {
      Disturbances disturbances(Dodo().model(), base, pushes);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const Push good = Force({1, 0, 0}, 10, 1.0, 0.1);
  Push wing = good;
  wing.body = "wing";
  EXPECT_EQ(message({good, wing}), "push 2: no body named 'wing'");
  Push world = good;
  world.body = "world";  // body 0 is not the robot's
  EXPECT_EQ(message({world}), "push 1: no body named 'world'");
  Push negative = good;
  negative.magnitude = -1;
  EXPECT_NE(message({negative}).find("push 1"), std::string::npos) << message({negative});
  // an added push is named by its number after the others, and not added
  Disturbances disturbances(Dodo().model(), base, {good, good});
  try {
    disturbances.Add(wing);
    ADD_FAILURE() << "accepted a push on 'wing'";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "push 3: no body named 'wing'");
  }
  EXPECT_EQ(disturbances.pushes().size(), 2u);
}

}  // namespace
}  // namespace poise::sim
