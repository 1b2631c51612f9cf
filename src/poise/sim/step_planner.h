#pragma once
// Stepping to recover from a push (presets with `stepping`, e.g. qp-step): when a foot steps,
// which one, where to, and the swing that takes it there. ContactScheduler (contact_scheduler.h)
// runs it through the same load ramps and foot references as the one-foot stance.
//
// With the capture point xi = x + v / w (capture_point.h, w = sqrt(g / z)), the robot cannot
// be stopped in place once xi lies outside the support polygon (the soles shrunk by the
// preset's sole margin) by more than kStepTriggerMargin: the ankle strategy's centre of
// pressure is at the edge and xi still runs away (docs/push_bounds.md). It steps then, and
// already when xi comes within kStepTriggerShare of a sole's half width of the edge if that
// step can catch it. Then
//   crouch  the COM target comes down by crouch x the standing COM height (the legs bend and
//           reach farther: PlannedStepReach), back up slowly once the COM is at rest
//   choose  the swing foot: the one on the capture point's side of the feet's midline when it
//           is off to a side (a sideways step, never crossing the other leg), otherwise the
//           one trailing behind it (a forward or backward step)
//   unload  its load limit ramps to zero (unload_time): the capture-point law moves the
//           centre of pressure onto the stance sole
//   swing   it rises by step_height and moves to the target in a time set at lift-off from
//           how far it travels (SwingTime: swing_time for a step across the whole reach,
//           shorter steps quicker): a quintic in the horizontal (no speed or acceleration at
//           either end) and a bump h 16 s^2 (1 - s)^2 in height, aimed again every tick for
//           the first kReplanShare of the swing, as the capture point moves
//   land    it is a contact again, held where it landed, its load ramping up (load_time); the
//           COM target goes where the COM can rest (xi, or the new polygon's point nearest
//           to it), then on to over the feet's midpoint (kComRelaxSpeedShare, kComRelaxAccelShare)
// and if the capture point is still outside the new polygon, the other foot steps (at most
// max_steps after one push).
//
// The target: the capture point predicted halfway through the landed foot's load ramp, with
// the centre of pressure until then at the stance sole's point nearest to it,
//     xi_td = p + (xi - p) e^(w dt) + a (e^(w dt) - 1),   a = f_push / (m w^2)
// (the observed push taken to last), with the swing foot kept at least its standing distance
// from the stance foot along the feet's lateral axis and within the planned step reach of
// the stance foot.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/control/robot_state.h"
#include "poise/control/stepping.h"
#include "poise/math/wrench_cone.h"

namespace poise::sim {

// One step taken (times in s of simulated time, positions of the contact frame in W, m).
struct StepRecord {
  std::string foot;             // the swing contact's name
  double trigger = 0;           // the capture point left the polygon
  double lift_off = 0;
  double touchdown = -1;        // -1 while in the air
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // the last aim
  Eigen::Vector2d landed = Eigen::Vector2d::Zero();
};

// A step starts once the capture point is closer to the polygon's edge than this share of
// the (shrunk) soles' half width, or beyond it: with the centre of pressure at the edge, xi
// returns only at w times its distance inside, so a capture point just inside leaves the
// robot leaning on its toes for seconds, and any further disturbance tips it. 0.15: 5 mm on
// Dodo's soles, a few times what sensor noise moves xi by (v / w ~ 1 mm).
inline constexpr double kStepTriggerShare = 0.15;
// Beyond the polygon by more than this (m), a step starts even if it cannot catch the capture
// point (the ankle strategy surely cannot): a margin above sensor noise.
inline constexpr double kStepTriggerMargin = 0.002;
// ChooseSwingFoot's foot gives way to the other one when the other's step moves the
// polygon's edge towards the capture point (SwingEdgeGain) more than this many times as far:
// a diagonal push, where the foot on the capture point's side steps out along it, not the
// trailing one straight back or ahead. Forward and backward the two differ by the feet's
// separation only (22.5 deg off the axis on Dodo: 1.2 times), and there the trailing foot
// keeps the pendulum's centre of pressure on the push's side during the swing.
inline constexpr double kSwingFootGainRatio = 1.3;
// The share of a swing after which the foot may touch down (the ground found before the
// swing's end: it lands there); before it a swinging foot on the ground scuffs.
inline constexpr double kEarliestTouchdownShare = 0.8;
// The share of the swing during which the target follows the capture point.
inline constexpr double kReplanShare = 0.7;
// A later step (the second after a push, and on) whose capture point already lies on the
// stance sole at lift-off is swung this many times slower than sim::SwingTime: the stance
// sole holds the capture point, so the step need not race it, and its reaction, the
// moment the stance sole must give to swing the leg, falls with the square of the time.
// On Dodo pushed back and to the side (135 deg) the second step swings 0.3 m across behind
// the stance leg; at its full speed the sole could not give that moment, the base turned
// 48 deg and the robot fell (0.02 s: 79% of the one-step bound; 1.5x: 81%; forward and
// backward it cost 2-3% of the capacity, docs/stepping.md).
inline constexpr double kHeldSwingSlowdown = 1.5;
// How far below the stance sole (m) the swing aims at touchdown: it lands pressing, not
// hovering.
inline constexpr double kLandingDepth = 0.002;
// The share of the legs' straight reach at the crouched height (control::StepReach) a step
// may use: a leg is never planned straight, where its knee is singular and the swing of the
// trailing leg can no longer follow its reference.
inline constexpr double kReachShare = 0.8;
// How fast the COM target moves on, once a step has landed, from where the COM could come to
// rest to over the feet's midpoint, as a share of sqrt(g h) (h the standing COM height: the
// pendulum's speed scale): slowly enough to ask for no more than the standing controller's
// tracking gives (a few mm of error). 0.026: Dodo's 5 cm/s, the Booster T1's 6.2 cm/s.
inline constexpr double kComRelaxSpeedShare = 0.026;
// Its acceleration, at most this share of g, fed forward with its speed. Starting and stopping
// at once, at a constant speed, the Booster T1 was still moving at 2.2 cm/s 3 s after a 0.1 s
// push backward at its ankle bound (the COM speed at rest must be below 2 cm/s); with 0.05 it
// recovers from 1.03 x that bound.
inline constexpr double kComRelaxAccelShare = 0.05;
// The COM target's drop when a step starts, and its rise after, accelerate at most this share
// of g (fed forward: the feet's load falls by this share at most). A drop at a constant speed
// from rest asked for that speed at once and the PD on height cut the planned vertical force:
// the Unitree G1's lowest fell to 0.20 of its weight (80 N backward, 0.1 s; 0.47 with this
// bound), and its stance foot slid. 0.15: Dodo's 3 cm crouch is down in 0.29 s (about when
// its foot lands), the G1's 5.4 cm in 0.38 s; 0.2 and 0.3 cost Dodo 4-6% of its capacity
// 22.5 deg off forward.
inline constexpr double kCrouchAccelShare = 0.15;
// The COM target's rise after the steps, back to the standing height, goes no faster than
// the drop over this many swing times.
inline constexpr double kRiseShare = 2.0;
// Below this COM speed (m/s) the robot is at rest again and may take max_steps new steps.
inline constexpr double kRestSpeed = 0.02;

// A step aims for the capture point this share of the (shrunk) soles' half width inside the
// polygon of the stance and the landed sole, not on its edge: with the capture point on the
// edge the centre of pressure has no room left to bring it back, and the robot ends leaning
// on it (the Booster T1 drifted off a diagonal stance's edge 1 s after its second step).
inline constexpr double kAimMarginShare = 0.5;
// Bisections of the aim's move outwards (to a thousandth of the reach).
inline constexpr int kAimBisections = 10;
// When no aim within the reach brings the capture point kAimMarginShare inside, the aim is
// sampled at this many steps along its line, and the shortest that leaves the capture point
// within kAimGainTolerance (m) of the least far outside is taken.
inline constexpr int kAimSamples = 16;
inline constexpr double kAimGainTolerance = 1e-3;

// How far (m, in [0, room]) along its line the closing step aims, with gap(d) how far the
// capture point would lie outside the margin with the aim d along (> 0: outside; gap(0) > 0):
// the shortest d with gap(d) <= 0 (bisection, kAimBisections, erring long), or, when even
// gap(room) > 0, the shortest of kAimSamples + 1 samples whose gap is within
// kAimGainTolerance of the least (a capture point beyond the stance sole's outer side gains
// nothing from a long step ahead; the stance foot's ankle has to hold it).
template <class Gap>
double AimDistance(const Gap& gap, double room) {
  const double end = gap(room);
  if (end > 0) {
    double samples[kAimSamples + 1];
    samples[kAimSamples] = end;
    double least = end;
    for (int k = 0; k < kAimSamples; ++k) {
      samples[k] = gap(room * k / kAimSamples);
      least = samples[k] < least ? samples[k] : least;
    }
    int k = 0;
    while (samples[k] > least + kAimGainTolerance) ++k;
    return room * k / kAimSamples;
  }
  double lo = 0, hi = room;
  for (int k = 0; k < kAimBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}
// A swing is never shorter than this share of the nominal swing time (SwingTime).
inline constexpr double kMinSwingShare = 0.75;
// Passes of the fixed point between a swing's time and its length (the capture point runs on
// while the foot is in the air, so a longer swing needs a longer step): ContactScheduler.
inline constexpr int kSwingTimePasses = 3;

// A value moving to a goal with bounded acceleration and speed and coming to rest on it (the
// crouch's height): each tick it heads for the goal at the speed from which it can still brake
// to rest there, min(max_speed, sqrt(2 max_accel |goal - value|)), changing speed by at most
// max_accel dt.
struct SmoothFollower {
  double value = 0;         // now
  double speed = 0;         // d/dt
  double acceleration = 0;  // over the last tick
  void Step(double goal, double dt, double max_accel, double max_speed);
};

// A swing from `start` to `target` (contact frame origins, W) beginning at lift_off.
struct SwingPlan {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double lift_off = 0;  // s
  double duration = 0;  // s, > 0
  double height = 0;    // m, the highest rise above the straight line from start to target
};

struct SwingPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // W, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
};

// How high a swing's reference rises above its start-to-target line at progress s in [0, 1],
// as a share of its height: 16 s^2 (1 - s)^2 (1 at s = 1/2, 0 with zero slope at both ends).
inline double SwingRiseShare(double s) { return 16 * s * s * (1 - s) * (1 - s); }

// The swing's reference at time t (held at the ends outside [lift_off, lift_off + duration]).
SwingPoint EvaluateSwing(const SwingPlan& plan, double t);

// How long (s) a swing of this horizontal travel (m) takes: the quintic's peak acceleration,
// 10 / sqrt(3) travel / T^2, bounded by that of a step across the whole planned reach in the
// nominal swing time (a foot acceleration of the robot's size: the reach scales with its
// height, the nominal time with 1 / w), i.e. nominal sqrt(travel / reach), within
// [kMinSwingShare, 1] x nominal. Short steps are quick: the capture point runs on for a
// shorter time, and the step it needs is shorter still.
double SwingTime(double travel, double reach, double nominal);

// The capture point after dt (s) with the centre of pressure held at cop and a push's offset
// a = f / (m w^2) (m) acting throughout: cop + (xi - cop) e^(w dt) + a (e^(w dt) - 1).
Eigen::Vector2d PredictCapturePoint(const Eigen::Vector2d& xi, const Eigen::Vector2d& cop,
                                    const Eigen::Vector2d& push_offset, double w, double dt);

// A rectangular sole in the plane: centre, unit forward axis, half sizes (m).
struct SoleRect {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  double half_length = 0;
  double half_width = 0;
};

// A contact's sole in the plane: centred on its contact frame, along the frame's x axis
// (projected; W's x when the frame points straight up or down), its half sizes x margin.
SoleRect SoleRectOf(const control::ContactState& contact, const math::SoleLimits& sole,
                    double margin = 1.0);

// Appends the sole's four corners to *corners.
void AppendCorners(const SoleRect& sole, std::vector<Eigen::Vector2d>* corners);

// The point of the sole nearest to p.
Eigen::Vector2d NearestPointOnSole(const SoleRect& sole, const Eigen::Vector2d& p);

// Where the swing foot's contact frame lands: `aim` (the predicted capture point), moved out
// along `outward` (unit, from the stance foot towards the swing foot's side) until it is at
// least min_separation from the stance contact; when that is beyond `reach` of it, pulled back
// along the line towards the point min_separation straight out until within reach.
Eigen::Vector2d StepTarget(const Eigen::Vector2d& aim, const Eigen::Vector2d& stance,
                           const Eigen::Vector2d& outward, double min_separation, double reach);

// The reach (m, between the sole centres) a stepping preset plans its steps within, for a
// robot with this (shortest) leg standing with its COM com_height above the soles:
// kReachShare of the legs' straight reach with the hips lowered by the crouch
// (control::StepReach at params.crouch x com_height).
double PlannedStepReach(const control::SteppingParams& params, const control::LegGeometry& leg,
                        double com_height);

// The length (m) a leg has, hip to sole centre, on a step across the whole planned reach in
// the crouch: sqrt((reach / 2)^2 + (hip_height - drop)^2), the feet symmetric under the hips.
// At rest the legs are kept no more stretched than that (RestDrop).
double PlannedLegLength(const control::LegGeometry& leg, double reach, double drop);

// How far below its standing height (m) the COM stays once at rest so that a leg reaches a
// foot `span` (m) out horizontally from its hip without stretching past `length` (m):
// hip_height - sqrt(length^2 - span^2), within [0, max_drop] (max_drop when the foot is out of
// reach altogether). After a wide step the COM comes to rest over one foot, the other leg
// out to its side: risen to the standing height there, that leg goes straight (a singular
// knee, the joint torques chatter and the base rolls over it).
double RestDrop(double hip_height, double length, double span, double max_drop);

// How far a step of the swing foot, the stance foot staying, can move the support polygon's
// edge out along the unit horizontal direction u (m): StepEdgeGain's for one of its feet.
double SwingEdgeGain(const SoleRect& stance, const SoleRect& swing, double reach,
                     const Eigen::Vector2d& u);

// How far the two soles' polygon reaches beyond the stance sole's alone along the unit
// horizontal direction u (m, >= 0): the lever the centre of pressure loses while the swing
// foot is off the ground (math::OneStep::stance_loss).
double StanceEdgeLoss(const SoleRect& stance, const SoleRect& swing, const Eigen::Vector2d& u);

// How far one step can move the support polygon's edge out along the unit horizontal
// direction u (m), for feet standing on these soles: either foot stays, the other lands with
// its sole centre within `reach` of the stance sole's centre and at least their standing
// distance out to its own side (StepTarget's region), its sole turned as before; the gain is
// the new polygon's extent along u beyond the old one's (0 when no step extends it). The
// stepping bound's l (math::StepStrategyForceBound).
double StepEdgeGain(const SoleRect& foot0, const SoleRect& foot1, double reach,
                    const Eigen::Vector2d& u);

// How far p lies outside a convex counter-clockwise polygon: the largest distance beyond
// one of its edges' lines (<= 0 inside; for a polygon of fewer than three points, the
// distance to the nearest point).
double DistanceOutside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

// Which of two feet (contact frame origins, horizontal) swings towards the capture point xi,
// with `lateral` the robot's unit sideways axis and half_width the soles' half width (m): when
// xi is out beyond a foot's outer side, or lies more to the side of the feet's midpoint than
// ahead of or behind it, the foot on xi's side (a sideways step, never crossing the other
// leg); otherwise the foot farther behind xi (a forward or backward step; ties: the foot on
// xi's side). 0 or 1.
int ChooseSwingFoot(const Eigen::Vector2d& foot0, const Eigen::Vector2d& foot1,
                    const Eigen::Vector2d& lateral, double half_width, const Eigen::Vector2d& xi);

}  // namespace poise::sim
