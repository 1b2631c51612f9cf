// The run metrics' foot slip: a foot put down counts its slip from where the ground first
// bears it, not from where a step's schedule declared it down.

#include "poise/sim/metrics.h"

#include <gtest/gtest.h>

#include <vector>

namespace poise::sim {
namespace {

class SlipTicks {
 public:
  SlipTicks() { tracker_.Reset("r", "p", FallCriteria{}, RecoveryCriteria{}, {}, 1.0); }
  // one tick with the second foot at (x, 0, z), planted or not, touching or not
  void Add(double x, double z, bool planted, bool touching, bool report_touch = true) {
    positions_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d(x, 0.0, z)};
    planted_ = {true, planted};
    touching_ = {true, touching};
    MetricsTracker::Tick t{};
    t.time = time_;
    time_ += 0.001;
    t.balancing = true;
    t.com_error.setZero();
    t.base_height = 1.0;
    t.contact_positions = &positions_;
    t.planted = &planted_;
    t.touching = report_touch ? &touching_ : nullptr;
    tracker_.Add(t);
  }
  double slip() const { return tracker_.Summary().max_foot_slip; }

 private:
  MetricsTracker tracker_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<bool> planted_, touching_;
  double time_ = 0;
};

// A step: the foot lifts at x = 0, is declared down at x = 0.20 still 5 mm up and moving,
// touches at x = 0.206 and slides on to x = 0.209 while loaded.
void Step(SlipTicks* s, bool report_touch) {
  s->Add(0.0, 0.0, true, true, report_touch);
  s->Add(0.1, 0.03, false, false, report_touch);
  s->Add(0.200, 0.005, true, false, report_touch);
  s->Add(0.203, 0.002, true, false, report_touch);
  s->Add(0.206, 0.0, true, true, report_touch);
  s->Add(0.209, 0.0, true, true, report_touch);
}

TEST(Metrics, ALandedFootsSlipCountsFromWhereItTouchedDown) {
  SlipTicks s;
  Step(&s, true);
  // 3 mm on the ground; the 6 mm it moved in the air before are no slip
  EXPECT_NEAR(s.slip(), 0.003, 1e-12);
}

TEST(Metrics, WithoutTouchReportsASlipCountsFromWhereTheFootWasPutDown) {
  SlipTicks s;
  Step(&s, false);
  EXPECT_NEAR(s.slip(), 0.009, 1e-12);
}

TEST(Metrics, AFootSlidingOnTheGroundAfterTouchingCountsAllOfIt) {
  SlipTicks s;
  s.Add(0.0, 0.0, true, true);
  // touching all along: every millimetre from the first tick counts
  for (int k = 1; k <= 12; ++k) s.Add(0.001 * k, 0.0, true, true);
  EXPECT_NEAR(s.slip(), 0.012, 1e-12);
}

}  // namespace
}  // namespace poise::sim
