#pragma once
// The one-foot schedule the schedule tests share: on the left foot from t = 1 s, with
// round phase lengths (shift 1.5 s, ramp 0.5 s, lift 3 cm in 0.5 s, hold 2 s).

#include "poise/sim/stance_schedule.h"

namespace poise::testing {

inline sim::OneFootStance LeftFootSchedule() {
  sim::OneFootStance s;
  s.foot = "left";
  s.start = 1.0;
  s.shift = 1.5;
  s.ramp = 0.5;
  s.lift = 0.03;
  s.lift_time = 0.5;
  s.hold = 2.0;
  return s;
}

}  // namespace poise::testing
