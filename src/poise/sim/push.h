#pragma once
// External disturbances: force or torque pushes with a start time and a duration.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace poise::sim {

enum class PushKind { kForce, kTorque };
const char* ToString(PushKind k);

struct Push {
  PushKind kind = PushKind::kForce;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit vector in W
  double magnitude = 0;   // N for a force, N m for a torque (>= 0)
  double start = 0;       // s, simulation time
  double duration = 0;    // s (> 0)
  // Body the push acts on; empty = the whole-body COM for a force, the base for a torque.
  std::string body;

  Eigen::Vector3d vector() const { return magnitude * direction; }
  double end() const { return start + duration; }
  bool ActiveAt(double t) const { return t >= start && t < end(); }
};

// Parses "force,dir=x,mag=20,start=1,dur=0.1[,body=torso]" (kind first: force or torque;
// dir: x, -x, y, -y, z, -z, an angle in the horizontal plane like 30deg, or ax:ay:az).
// Throws std::invalid_argument naming the spec and the bad field.
Push ParsePush(const std::string& spec);

// Throws std::invalid_argument when a field is non-finite or out of range.
void ValidatePush(const Push& push, const std::string& what);

// Throws std::invalid_argument, "<what> lasts D s: not a whole number of physics steps",
// unless a push of `duration` (s; an infinite one passes) acts for a whole number (>= 1) of
// steps of `timestep`: the simulation applies a push per step, so a fraction of one would
// act for a whole one (more impulse than it says) or for none.
void RequireWholeSteps(double duration, double timestep, const std::string& what);

// "force" or "torque"; throws std::invalid_argument "push kind '<text>': ...".
PushKind ParsePushKind(const std::string& text);

// The whole text as a number ("inf" and "nan" included); throws std::invalid_argument
// "<what>: '<text>' is not a number".
double ParseNumber(const std::string& text, const std::string& what);

// The text split at each `sep` ("a,b," -> "a", "b"), for the CLI's specs.
std::vector<std::string> SplitFields(const std::string& text, char sep);
// "key=value" -> (key, value); throws std::invalid_argument "<what>: field '<text>' is not
// key=value".
std::pair<std::string, std::string> SplitKeyValue(const std::string& field, const std::string& what);
// Throws std::invalid_argument "<what>: field '<key>' given twice" when two of the
// key=value fields from `first` on share a key: a spec means one thing, not the last of two.
void RefuseRepeatedKeys(const std::vector<std::string>& fields, size_t first,
                        const std::string& what);

// "x", "y", "-x", ..., "30deg" or "ax:ay:az" -> unit vector; throws std::invalid_argument.
Eigen::Vector3d ParseDirection(const std::string& text);

}  // namespace poise::sim
