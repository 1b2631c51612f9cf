#include "poise/math/push_bounds.h"

#include <algorithm>
#include <cmath>

namespace poise::math {

double PendulumFrequency(const StanceGeometry& s) { return std::sqrt(s.gravity / s.com_height); }

double AnkleStrategyForceBound(const StanceGeometry& s, double d, double T) {
  const double w = PendulumFrequency(s);
  // F_max(T) = m w^2 d / (1 - e^(-w T)); e^(-inf) = 0 gives the sustained limit m g d / z
  // (expm1 keeps the digits of 1 - e^(-w T) for short pushes)
  const double growth = std::isinf(T) ? 1.0 : -std::expm1(-w * T);
  return s.mass * w * w * d / growth;
}

double AnkleStrategyImpulseBound(const StanceGeometry& s, double d) {
  return s.mass * PendulumFrequency(s) * d;
}

namespace {

// The lever a step adds to d: the reach, shrunk by the capture point's growth e^(w t_td)
// while the foot is in the air (the divergent component the new polygon must stop grows
// by that factor from the push's start to the touchdown). StepStrategyLever with no lever
// lost in the swing.
double StepLever(const StanceGeometry& s, double d, double reach, double t_td) {
  return StepStrategyLever(s, d, OneStep{reach, 0.0, t_td, t_td});
}

}  // namespace

double StepStrategyForceBound(const StanceGeometry& s, double d, double reach, double t_td,
                              double T) {
  return AnkleStrategyForceBound(s, StepLever(s, d, reach, t_td), T);
}

double StepStrategyImpulseBound(const StanceGeometry& s, double d, double reach, double t_td) {
  return AnkleStrategyImpulseBound(s, StepLever(s, d, reach, t_td));
}

double StepStrategyLever(const StanceGeometry& s, double d, const OneStep& step) {
  const double w = PendulumFrequency(s);
  const double at_lift_off = std::exp(-w * std::max(step.lift_off, 0.0));
  const double at_touchdown = std::exp(-w * std::max(step.touchdown, step.lift_off));
  return d + step.gain * at_touchdown - step.stance_loss * (at_lift_off - at_touchdown);
}

double StepStrategyForceBound(const StanceGeometry& s, double d, const OneStep& step, double T) {
  return AnkleStrategyForceBound(s, StepStrategyLever(s, d, step), T);
}

double FrictionForceBound(const StanceGeometry& s, double mu) { return mu * s.mass * s.gravity; }

double StaticTorqueBound(const StanceGeometry& s, double d) { return s.mass * s.gravity * d; }

}  // namespace poise::math
