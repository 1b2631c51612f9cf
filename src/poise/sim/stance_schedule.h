#pragma once
// A contact schedule: standing on one foot and back, with the load moved, not switched.
//
// From `start` (s of simulated time, while balancing in double support):
//   shift    the COM target moves over the stance foot's sole centre      (shift s)
//   unload   the other foot's normal-force limit ramps from the weight to 0 (ramp s)
//   lift     that foot leaves the contacts and rises by `lift` m          (lift_time s)
//   hold     balance on one foot                                           (hold s)
//   lower    the foot comes down to where it was                           (lift_time s)
//   load     it is a contact again, its limit ramping from 0 to the weight (ramp s)
//   return   the COM target moves back                                     (shift s)
// Each motion follows a half cosine (zero velocity at both ends). With `return_to_double`
// false the schedule ends in the hold.

#include <string>

namespace poise::sim {

struct OneFootStance {
  std::string foot;           // the contact the robot stands on (e.g. "left"); empty: none
  double start = -1;          // s; < 0: 0.5 s after the settle phase
  double shift = 1.5;         // s
  double ramp = 0.5;          // s
  double lift = 0.03;         // m
  double lift_time = 0.5;     // s
  double hold = 5.0;          // s
  bool return_to_double = true;

  // Times (s of simulated time) once start is resolved (>= 0).
  double HoldStart() const { return start + shift + ramp + lift_time; }
  double HoldEnd() const { return HoldStart() + hold; }
  double End() const { return return_to_double ? HoldEnd() + lift_time + ramp + shift : HoldEnd(); }
};

// What the schedule asks at one time.
struct StanceSetpoint {
  double com_share = 0;       // 0: the captured COM target, 1: over the stance foot
  double com_share_rate = 0;  // 1/s
  double load_share = 1;      // the other feet's normal-force limit over the weight; 1 = none
  bool lifted = false;        // the other feet are not contacts
  double height = 0;          // m, the other feet's rise
  double height_rate = 0;     // m/s
  bool scheduled = false;     // inside [start, End()): the other feet follow the schedule
};

// A start < 0 becomes 0.5 s after the settle phase (settle_duration s); a start inside the
// settle phase is refused (std::invalid_argument).
void ResolveStart(double settle_duration, OneFootStance* s);

// The schedule for measuring on one foot: it ends in its hold (no return), with its start
// resolved as by ResolveStart.
OneFootStance EndingInTheHold(OneFootStance s, double settle_duration);

// start must be resolved (>= 0).
StanceSetpoint Evaluate(const OneFootStance& s, double time);

// Parses "left[,start=S][,shift=S][,ramp=S][,lift=M][,lift-time=S][,hold=S][,return=yes|no]".
// Throws std::invalid_argument naming the spec and the bad field.
OneFootStance ParseOneFootStance(const std::string& spec);

// Throws std::invalid_argument naming the field when a value is non-finite or out of range:
// durations > 0 (hold >= 0), lift in (0, 0.5] m.
void ValidateOneFootStance(const OneFootStance& s);

// Throws std::invalid_argument naming the field when shift, ramp or lift-time is shorter
// than one physics step of `timestep` (s): such a phase falls between two ticks, so the COM
// jumps over the foot at once or the foot never rises. hold may be 0. The phases need not be
// whole numbers of steps: each is a smooth function of time, sampled at every tick. A
// stance without a foot (none asked for) passes.
void RequireStepLongPhases(const OneFootStance& s, double timestep);

}  // namespace poise::sim
