#include "poise/urdf/inertia.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

namespace poise::urdf {

Inertial SphereInertial(double mass, double radius) {
  Inertial s;
  s.mass = mass;
  s.inertia = Eigen::Matrix3d::Identity() * (0.4 * mass * radius * radius);
  return s;
}

std::optional<InertialRepair> RepairInertial(const Inertial& in, const Inertial& stand_in) {
  if (!std::isfinite(in.mass) || !in.inertia.allFinite()) {
    return InertialRepair{stand_in, "a mass or inertia that is not a number"};
  }
  if (in.mass <= 0) return InertialRepair{stand_in, fmt::format("mass {:g} kg", in.mass)};
  // the principal moments and axes of the symmetric part (URDF gives the upper triangle)
  const Eigen::Matrix3d I = 0.5 * (in.inertia + in.inertia.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Vector3d moments = eig.eigenvalues();  // ascending
  const double largest = std::max(moments(2), 0.0);
  const double floor = largest > 0 ? kMinMomentShare * largest : stand_in.inertia(0, 0);
  const bool positive = moments(0) >= floor;
  // the two smaller moments must add up to the largest (a flat plate's do exactly)
  const bool triangle = moments(0) + moments(1) >= moments(2) * (1 - 1e-9);
  if (positive && triangle) return std::nullopt;
  const std::string before = fmt::format("{:.4g}, {:.4g}, {:.4g}", moments(0), moments(1), moments(2));
  for (int i = 0; i < 3; ++i) moments(i) = std::max(moments(i), floor);
  // raise the two smaller ones equally until they reach the largest together
  const double short_by = moments(2) - moments(0) - moments(1);
  if (short_by > 0) {
    moments(0) += 0.5 * short_by;
    moments(1) += 0.5 * short_by;
  }
  InertialRepair r;
  r.fixed.mass = in.mass;
  r.fixed.inertia = eig.eigenvectors() * moments.asDiagonal() * eig.eigenvectors().transpose();
  r.what = fmt::format("principal moments {} kg m^2 ({}) became {:.4g}, {:.4g}, {:.4g}", before,
                       positive ? "break A + B >= C" : "not all positive", moments(0), moments(1),
                       moments(2));
  return r;
}

}  // namespace poise::urdf
