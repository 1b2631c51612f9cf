#pragma once
// A URDF link's inertial as MuJoCo must have it: a positive mass and an inertia matrix
// whose principal moments are positive and satisfy the triangle inequality (A + B >= C,
// what any rigid body's do). Published URDFs often break it (a zero-mass link, a matrix
// typed with a wrong sign, moments of a shape that cannot exist); MuJoCo then refuses the
// model. The repair here is explicit and reported per link, never silent.

#include <optional>
#include <string>

#include <Eigen/Core>

namespace poise::urdf {

struct Inertial {
  double mass = 0;                                   // kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the COM, in the inertial frame
};

// The smallest principal moment kept, relative to the largest: a link lighter than a
// screw is still a link, but a moment of exactly zero (a rod, a point) is not a body
// MuJoCo integrates.
inline constexpr double kMinMomentShare = 1e-4;

// What was wrong with an inertial and what it became.
struct InertialRepair {
  Inertial fixed;
  std::string what;  // "mass 0 kg", "principal moments 0.1, 0.2, -0.01 (not positive)", ...
};

// The inertial repaired, or nothing when it is valid. stand_in: the inertial given to a
// moving link whose mass is missing, zero or negative (its inertia is then the stand-in's
// too). A non-finite entry is repaired as a missing inertial.
std::optional<InertialRepair> RepairInertial(const Inertial& in, const Inertial& stand_in);

// A stand-in for a moving link without mass: a solid sphere of this mass and radius.
Inertial SphereInertial(double mass, double radius);

}  // namespace poise::urdf
