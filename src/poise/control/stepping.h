#pragma once
// The stepping strategy's parameters (the qp-step preset): how fast and how high a foot
// steps when a push leaves the ankle strategy behind. The planner that decides when and
// where, and the schedule that moves the foot, are in sim/step_planner.h.

#include <algorithm>
#include <cmath>

namespace poise::control {

// A leg as a step sees it, measured at the standing keyframe (mujoco::Robot::leg): its
// straight length l from the hip pitch joint along its joints' anchors to the sole centre,
// and the hip's height h above the sole (m).
struct LegGeometry {
  double length = 0;
  double hip_height = 0;
};

// How far apart (m) two such legs can put their sole centres, both straight, with the hips
// `drop` below their standing height: 2 sqrt(l^2 - (h - drop)^2) (0 when h - drop > l).
inline double StepReach(const LegGeometry& leg, double drop) {
  const double h = leg.hip_height - drop;
  return 2.0 * std::sqrt(std::max(0.0, leg.length * leg.length - h * h));
}

// Dodo's values (the built-in qp-step); a robot's are scaled from them by its size
// (model_gains.h: the times x w_Dodo / w, the height x h / h_Dodo). Ranges: the times and
// the height > 0, max_steps >= 1, crouch in [0, 1) (preset_fields.h).
struct SteppingParams {
  double swing_time = 0.25;   // s from lift-off to touchdown, a step across the whole reach
                              // (shorter ones quicker: sim::SwingTime)
  double step_height = 0.03;  // m, the swing foot's highest rise
  double unload_time = 0.02;  // s, the swing foot's load limit ramping to zero before it lifts
  double load_time = 0.05;    // s, the landed foot's load limit ramping up to the weight
  int max_steps = 2;          // steps after one push (a further push may start again)
  // share of the standing COM height the COM target is lowered by while stepping: the hips
  // come down with it, which bends the legs and lengthens the step they reach (StepReach)
  double crouch = 0.08;
};

}  // namespace poise::control
