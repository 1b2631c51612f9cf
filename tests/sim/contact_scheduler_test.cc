// The one-foot schedule applied tick by tick (sim/contact_scheduler.h) on the hand-built
// biped of the control tests: nothing before the schedule, the COM shift captured while
// balancing, the load limit following the weight's share, the lifted foot's swing
// reference, the planted flags.

#include "poise/sim/contact_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "control/fictitious_biped.h"
#include "support/one_foot.h"
#include "poise/control/balance_controller.h"

namespace poise::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// a half cosine and a product or two in doubles
constexpr double kExact = 1e-12;
constexpr double kSettle = 0.2;  // s
constexpr int kLeft = 0;         // the biped's contacts: left (+y), right (-y)
constexpr int kRight = 1;

OneFootStance OnTheLeftFoot() { return testing::LeftFootSchedule(); }

class ContactSchedulerTest : public ::testing::Test {
 protected:
  ContactSchedulerTest()
      : info_(testing::MakeBipedInfo()),
        state_(testing::MakeBipedState(info_, rng_)),
        controller_(info_, control::FindBuiltinPreset("report-pinv"), Settle()) {
    // the COM off the feet's midpoint, so that the shift is not along y only
    state_.p_WCom = Eigen::Vector3d(0.02, -0.01, testing::kBipedComHeight);
  }

  static control::SettleConfig Settle() {
    control::SettleConfig s;
    s.duration = kSettle;
    return s;
  }

  // One tick of the controller after the settle phase: it captures its targets (the COM
  // at state_.p_WCom) and balances.
  void StartBalancing() {
    control::Command cmd = controller_.MakeCommand();
    control::RobotState s = state_;
    s.time = 2 * kSettle;
    controller_.Compute(s, &cmd);
    ASSERT_TRUE(controller_.balancing());
  }

  // The scheduler's tick at time t on a fresh copy of the state.
  control::RobotState ApplyAt(ContactScheduler* scheduler, double t) {
    control::RobotState s = state_;
    s.time = t;
    scheduler->Apply(&s, &controller_);
    return s;
  }

  // Both feet contacts without a load limit, the COM and the feet at their targets.
  void ExpectDoubleSupport(const ContactScheduler& scheduler, const control::RobotState& s) {
    for (int i : {kLeft, kRight}) {
      EXPECT_TRUE(s.contacts[i].active) << i;
      EXPECT_EQ(s.contacts[i].max_normal_force, kInf) << i;
      EXPECT_TRUE(scheduler.planted()[i]) << i;
    }
    EXPECT_EQ(controller_.com_offset(), Eigen::Vector3d::Zero());
    EXPECT_FALSE(scheduler.swing_reference().swing);
    EXPECT_EQ(scheduler.swing_reference().offset, Eigen::Vector3d::Zero());
  }

  std::mt19937 rng_{3};
  control::RobotInfo info_;
  control::RobotState state_;
  control::BalanceController controller_;
};

TEST_F(ContactSchedulerTest, WithoutAScheduleNothingChanges) {
  ContactScheduler scheduler(info_, kSettle, OneFootStance{});
  EXPECT_EQ(scheduler.stance_contact(), -1);
  StartBalancing();
  controller_.SetComOffset(Eigen::Vector3d(0.1, 0, 0));  // left alone, not cleared
  const control::RobotState s = ApplyAt(&scheduler, 2.0);
  EXPECT_EQ(controller_.com_offset(), Eigen::Vector3d(0.1, 0, 0));
  for (int i : {kLeft, kRight}) {
    EXPECT_TRUE(s.contacts[i].active);
    EXPECT_EQ(s.contacts[i].max_normal_force, kInf);
    EXPECT_TRUE(scheduler.planted()[i]);
  }
}

TEST_F(ContactSchedulerTest, FindsItsFootAndResolvesItsStart) {
  OneFootStance s = OnTheLeftFoot();
  s.foot = "right";
  s.start = -1;
  ContactScheduler scheduler(info_, kSettle, s);
  EXPECT_EQ(scheduler.stance_contact(), kRight);
  EXPECT_EQ(scheduler.schedule().start, kSettle + 0.5);  // stance_schedule.h's default
}

TEST_F(ContactSchedulerTest, RefusesAnUnknownFootNamingTheKnownOnesAndAStartWhileSettling) {
  OneFootStance s = OnTheLeftFoot();
  s.foot = "middle";
  try {
    ContactScheduler scheduler(info_, kSettle, s);
    ADD_FAILURE() << "accepted the foot 'middle'";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "one-foot stance: no contact named 'middle' (known: left, right)");
  }
  s = OnTheLeftFoot();
  s.start = kSettle / 2;
  EXPECT_THROW(ContactScheduler(info_, kSettle, s), std::invalid_argument);
  s = OnTheLeftFoot();
  s.lift = -0.01;
  EXPECT_THROW(ContactScheduler(info_, kSettle, s), std::invalid_argument);
}

TEST_F(ContactSchedulerTest, BeforeTheScheduleNothingChanges) {
  ContactScheduler scheduler(info_, kSettle, OnTheLeftFoot());
  scheduler.Reset(&controller_);
  StartBalancing();
  const control::RobotState s = ApplyAt(&scheduler, OnTheLeftFoot().start - 1e-3);
  ExpectDoubleSupport(scheduler, s);
  EXPECT_FALSE(scheduler.shift_captured());
}

TEST_F(ContactSchedulerTest, ShiftIsCapturedAtTheFirstScheduledTickWhileBalancing) {
  const OneFootStance o = OnTheLeftFoot();
  ContactScheduler scheduler(info_, kSettle, o);
  scheduler.Reset(&controller_);
  const double mid_shift = o.start + o.shift / 2;
  // not balancing yet: no targets to shift from, nothing scheduled
  ExpectDoubleSupport(scheduler, ApplyAt(&scheduler, mid_shift));
  EXPECT_FALSE(scheduler.shift_captured());
  // balancing: the COM target goes half way (a half cosine at half time) to the left sole
  StartBalancing();
  ApplyAt(&scheduler, mid_shift);
  ASSERT_TRUE(scheduler.shift_captured());
  const Eigen::Vector2d shift = state_.contacts[kLeft].p_WC.head<2>() - state_.p_WCom.head<2>();
  EXPECT_LT((scheduler.stance_shift() - shift).norm(), kExact);
  EXPECT_LT((controller_.com_offset() - Eigen::Vector3d(shift.x() / 2, shift.y() / 2, 0)).norm(),
            kExact);
  // the shift stays as captured when the feet move later
  state_.contacts[kLeft].p_WC.x() += 0.05;
  ApplyAt(&scheduler, o.start + o.shift);
  EXPECT_LT((controller_.com_offset().head<2>() - shift).norm(), kExact);
}

TEST_F(ContactSchedulerTest, DuringTheRampTheLoadLimitFollowsTheShareOfTheWeight) {
  const OneFootStance o = OnTheLeftFoot();
  ContactScheduler scheduler(info_, kSettle, o);
  scheduler.Reset(&controller_);
  StartBalancing();
  ApplyAt(&scheduler, o.start);  // captures the shift
  const double weight = testing::kBipedMass * info_.gravity;
  for (double u : {0.25, 0.5, 0.75}) {
    SCOPED_TRACE(u);
    const control::RobotState s = ApplyAt(&scheduler, o.start + o.shift + u * o.ramp);
    // the right foot's share falls on a half cosine from 1 to 0; the left's is unlimited
    const double share = 0.5 + 0.5 * std::cos(M_PI * u);
    EXPECT_NEAR(s.contacts[kRight].max_normal_force, share * weight, kExact * weight);
    EXPECT_EQ(s.contacts[kLeft].max_normal_force, kInf);
    for (int i : {kLeft, kRight}) {
      EXPECT_TRUE(s.contacts[i].active);
      EXPECT_TRUE(scheduler.planted()[i]);
    }
    // the COM is over the left sole, the right foot is still where it was captured
    EXPECT_LT((controller_.com_offset().head<2>() - scheduler.stance_shift()).norm(), kExact);
    EXPECT_EQ(scheduler.swing_reference().offset, Eigen::Vector3d::Zero());
  }
}

TEST_F(ContactSchedulerTest, LiftedFootIsInactiveWithASwingReference) {
  const OneFootStance o = OnTheLeftFoot();
  ContactScheduler scheduler(info_, kSettle, o);
  scheduler.Reset(&controller_);
  StartBalancing();
  ApplyAt(&scheduler, o.start);
  // half way up: half the lift, rising
  const double lift_start = o.start + o.shift + o.ramp;
  control::RobotState s = ApplyAt(&scheduler, lift_start + o.lift_time / 2);
  const control::FootReference& foot = scheduler.swing_reference();
  EXPECT_TRUE(foot.swing);
  EXPECT_NEAR(foot.offset.z(), o.lift / 2, kExact);
  EXPECT_GT(foot.velocity.z(), 0);
  EXPECT_FALSE(s.contacts[kRight].active);
  EXPECT_FALSE(scheduler.planted()[kRight]);
  // in the hold: up by the lift, still; the stance foot carries everything
  s = ApplyAt(&scheduler, o.HoldStart() + o.hold / 2);
  EXPECT_TRUE(foot.swing);
  EXPECT_EQ(foot.offset, Eigen::Vector3d(0, 0, o.lift));
  EXPECT_EQ(foot.velocity, Eigen::Vector3d::Zero());
  EXPECT_FALSE(s.contacts[kRight].active);
  EXPECT_EQ(s.contacts[kRight].max_normal_force, 0.0);
  EXPECT_FALSE(scheduler.planted()[kRight]);
  EXPECT_TRUE(s.contacts[kLeft].active);
  EXPECT_EQ(s.contacts[kLeft].max_normal_force, kInf);
  EXPECT_TRUE(scheduler.planted()[kLeft]);
}

TEST_F(ContactSchedulerTest, AfterTheScheduleBothFeetCarryLoadAgain) {
  const OneFootStance o = OnTheLeftFoot();
  ContactScheduler scheduler(info_, kSettle, o);
  scheduler.Reset(&controller_);
  StartBalancing();
  ApplyAt(&scheduler, o.start);
  ApplyAt(&scheduler, o.HoldStart());
  ExpectDoubleSupport(scheduler, ApplyAt(&scheduler, o.End()));
}

TEST_F(ContactSchedulerTest, ResetPlantsTheFeetAndCapturesAgain) {
  const OneFootStance o = OnTheLeftFoot();
  ContactScheduler scheduler(info_, kSettle, o);
  scheduler.Reset(&controller_);
  StartBalancing();
  ApplyAt(&scheduler, o.start);
  ApplyAt(&scheduler, o.HoldStart());
  ASSERT_FALSE(scheduler.planted()[kRight]);
  ASSERT_NE(controller_.com_offset(), Eigen::Vector3d::Zero());
  scheduler.Reset(&controller_);
  EXPECT_FALSE(scheduler.shift_captured());
  EXPECT_TRUE(scheduler.planted()[kLeft] && scheduler.planted()[kRight]);
  EXPECT_EQ(controller_.com_offset(), Eigen::Vector3d::Zero());
  EXPECT_FALSE(scheduler.swing_reference().swing);
}

}  // namespace
}  // namespace poise::sim
