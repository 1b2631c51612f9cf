#pragma once
// Limits on what a simulated scenario may ask for, shared by the runner and the parsers of
// its specs.

namespace poise::sim {

// The longest run, s of simulated time: a day (some 40 min of computing for Dodo, hours for
// a humanoid). A longer one, or a phase of a spec that long, is a typo or a hang.
inline constexpr double kMaxRunDuration = 86400;

}  // namespace poise::sim
