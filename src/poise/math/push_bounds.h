#pragma once
// Physical limits of push recovery, without stepping and with one step
// (docs/push_bounds.md derives them).

#include <limits>

namespace poise::math {

// The robot at its settled stance, reduced to what the bounds need.
struct StanceGeometry {
  double mass = 0;        // kg
  double gravity = 9.81;  // m/s^2
  double com_height = 0;  // z of the COM above the support polygon, m
};

inline constexpr double kSustained = std::numeric_limits<double>::infinity();

// Natural frequency of the linear inverted pendulum, w = sqrt(g / z), 1/s.
double PendulumFrequency(const StanceGeometry& s);

// Ankle-strategy bound on a horizontal force push of duration T (s; kSustained for a
// push that never ends) at the COM, with the COM at rest a distance d (m) from the
// polygon's edge in the push direction, no stepping and no angular momentum:
//     F_max(T) = m w^2 d / (1 - exp(-w T))
// tending to the impulse m w d / T for short pushes and to m g d / z when sustained.
double AnkleStrategyForceBound(const StanceGeometry& s, double d, double T);

// Its short-push limit: the largest impulse F T, m w d (N s).
double AnkleStrategyImpulseBound(const StanceGeometry& s, double d);

// One-step bound on the same push (N-step capturability, Koolen et al. 2012, for N = 1):
// the centre of pressure at the stance polygon's edge (d ahead of the COM) until a step
// touches down t_td (s) after the push began, then at the edge of the new polygon, which
// reaches `reach` (m) beyond the stance edge. The capture point must be inside the new
// polygon when the push ends (or at touchdown, if later); for every T:
//     F_max(T) = m w^2 (d + reach e^(-w t_td)) / (1 - exp(-w T))
// the ankle bound with d grown by the step's reach, discounted by how long it takes.
// reach 0 (or t_td -> inf) gives AnkleStrategyForceBound.
double StepStrategyForceBound(const StanceGeometry& s, double d, double reach, double t_td,
                              double T);

// Its short-push limit: the largest impulse, m w (d + reach e^(-w t_td)) (N s).
double StepStrategyImpulseBound(const StanceGeometry& s, double d, double reach, double t_td);

// One step as the one-step bound sees it, along the push: lengths in m, times in s after
// the push's onset.
struct OneStep {
  // How far the new polygon's edge lies beyond the double-support polygon's (the step's
  // gain, L).
  double gain = 0;
  // How far the double-support polygon's edge lies beyond the stance sole's alone (0 when
  // the stance sole makes that edge, as forward and backward with the feet side by side):
  // the lever lost while the swing foot is off the ground.
  double stance_loss = 0;
  double lift_off = 0;   // t_lo
  double touchdown = 0;  // t_td >= t_lo
};

// The lever of the ankle bound that a step gives, with the centre of pressure at the
// double-support edge (d) until the lift-off, at the stance sole's edge (d - stance_loss)
// until the touchdown and at the new polygon's edge (d + gain) after it:
//     d_1 = d + gain e^(-w t_td) - stance_loss (e^(-w t_lo) - e^(-w t_td))
// (the centre of pressure's positions weighted by w e^(-w t) over the times they hold; the
// push is caught while that weighted lever covers its own, a (1 - e^(-w T))).
double StepStrategyLever(const StanceGeometry& s, double d, const OneStep& step);

// The one-step bound with that lever: m w^2 d_1 / (1 - exp(-w T)) (N).
double StepStrategyForceBound(const StanceGeometry& s, double d, const OneStep& step, double T);

// Friction caps the ground's horizontal reaction at mu m g (N). In the pendulum model that
// reaction is m g (x - p) / z, so friction limits the COM-to-CoP lever to mu z; a sustained
// push is then bounded by min(m g d / z, mu m g).
double FrictionForceBound(const StanceGeometry& s, double mu);

// Static bound on a torque push about a horizontal axis: the ground can counter at most
// m g d, with d the distance from the COM's projection to the polygon's edge along
// (axis x e_z) -- where the centre of pressure must move. Assumes the push is slow enough
// that the robot stays in static equilibrium (no angular momentum is built up), which
// makes it conservative for short pushes.
double StaticTorqueBound(const StanceGeometry& s, double d);

}  // namespace poise::math
