// Push specs from the command line: parsed exactly, and refused with the bad field named.

#include <gtest/gtest.h>

#include <cmath>

#include "poise/sim/push.h"

namespace poise::sim {
namespace {

// parsing decimal text: exact to a few ulps
constexpr double kParse = 1e-12;

TEST(Push, ParsesEveryField) {
  const Push p = ParsePush("force,dir=-y,mag=40,start=1.5,dur=0.2,body=torso");
  EXPECT_EQ(p.kind, PushKind::kForce);
  EXPECT_LT((p.direction - Eigen::Vector3d(0, -1, 0)).norm(), kParse);
  EXPECT_NEAR(p.magnitude, 40.0, kParse);
  EXPECT_NEAR(p.start, 1.5, kParse);
  EXPECT_NEAR(p.duration, 0.2, kParse);
  EXPECT_NEAR(p.end(), 1.7, kParse);
  EXPECT_EQ(p.body, "torso");
  EXPECT_TRUE(p.ActiveAt(1.5));
  EXPECT_FALSE(p.ActiveAt(1.7));
}

TEST(Push, Directions) {
  EXPECT_LT((ParseDirection("90deg") - Eigen::Vector3d(0, 1, 0)).norm(), kParse);
  EXPECT_LT((ParseDirection("1:1:0") - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), kParse);
  const Push t = ParsePush("torque,dir=x,mag=3,start=1,dur=0.1");
  EXPECT_EQ(t.kind, PushKind::kTorque);
  EXPECT_LT((t.vector() - Eigen::Vector3d(3, 0, 0)).norm(), kParse);
}

void ExpectRefused(const std::string& spec, const std::string& needle) {
  try {
    ParsePush(spec);
    ADD_FAILURE() << "accepted " << spec;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(spec), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg << " lacks " << needle;
  }
}

TEST(Push, RefusesNonsense) {
  ExpectRefused("shove,dir=x,mag=1,start=0,dur=1", "force' or 'torque");
  ExpectRefused("force,dir=w,mag=1,start=0,dur=1", "direction 'w'");
  ExpectRefused("force,dir=0:0:0,mag=1,start=0,dur=1", "non-zero");
  ExpectRefused("force,dir=x,mag=-5,start=0,dur=1", "magnitude");
  ExpectRefused("force,dir=x,mag=nan,start=0,dur=1", "magnitude");
  ExpectRefused("force,dir=x,mag=inf,start=0,dur=1", "magnitude");
  ExpectRefused("force,dir=x,mag=1,start=-1,dur=1", "start");
  ExpectRefused("force,dir=x,mag=1,start=0,dur=0", "duration");
  ExpectRefused("force,dir=x,mag=ten,start=0,dur=1", "not a number");
  ExpectRefused("force,dir=x,mag=1,start=0", "needs");
  ExpectRefused("force,dir=x,mag=1,start=0,dur=1,speed=2", "unknown field 'speed'");
}

}  // namespace
}  // namespace poise::sim
