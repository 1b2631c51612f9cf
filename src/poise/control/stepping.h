#pragma once
// The stepping strategy's parameters (the qp-step preset): how fast and how high a foot
// steps when a push leaves the ankle strategy behind. The planner that decides when and
// where, and the schedule that moves the foot, are in sim/step_planner.h.

namespace poise::control {

struct SteppingParams {
  double swing_time = 0.25;   // s from lift-off to touchdown
  double step_height = 0.03;  // m, the swing foot's highest rise
  double unload_time = 0.02;  // s, the swing foot's load limit ramping to zero before it lifts
  double load_time = 0.05;    // s, the landed foot's load limit ramping up to the weight
  int max_steps = 2;          // steps after one push (a further push may start again)
};

}  // namespace poise::control
