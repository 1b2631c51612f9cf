#include "poise/control/capture_point.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "poise/math/support_polygon.h"

namespace poise::control {

CapturePointLaw::CapturePointLaw(const RobotInfo& info)
    : shared_(static_cast<int>(info.contacts.size())) {
  corners_.reserve(4 * info.contacts.size());
  shares_.reserve(info.contacts.size());
  previous_share_.assign(info.contacts.size(), std::numeric_limits<double>::infinity());
  hull_.reserve(64 * info.contacts.size() + 32);
}

void CapturePointLaw::Reset() {
  std::fill(previous_share_.begin(), previous_share_.end(), std::numeric_limits<double>::infinity());
}

Eigen::Vector2d CapturePointLaw::HorizontalForce(const RobotInfo& info,
                                                 const CapturePointParams& params,
                                                 double sole_margin,
                                                 const BalanceTargets& targets,
                                                 const RobotState& state,
                                                 const Eigen::Vector2d& external,
                                                 Eigen::Vector2d* cop,
                                                 Eigen::Vector2d* hip_moment) {
  if (hip_moment) hip_moment->setZero();
  // support polygon: the centres of pressure the active soles (shrunk by the sole margin,
  // in W) can make with the load limits a schedule sets (math::LoadSharedPolygon)
  const double weight = info.mass * info.gravity;
  corners_.clear();
  shares_.clear();
  double ground_z = 0;
  int active = 0;
  for (size_t i = 0; i < state.contacts.size(); ++i) {
    const ContactState& c = state.contacts[i];
    if (!c.active) continue;
    math::AppendSoleCorners(info.contacts[i].sole, c.p_WC, c.R_WC, sole_margin, &corners_);
    // a foot whose limit has fallen since the last tick is unloading (lifting off): the
    // centre of pressure leaves it at once, so the COM starts over the stance sole before the
    // lift; a rising or steady limit (a landed foot loading) shares the centre of pressure
    const double share = c.max_normal_force / weight;
    shares_.push_back(share < 1 && share < previous_share_[i] ? 0.0 : share);
    previous_share_[i] = share;
    ground_z += c.p_WC.z();
    ++active;
  }
  const Eigen::Vector2d x = state.p_WCom.head<2>();
  if (active == 0) {
    *cop = x;
    return Eigen::Vector2d::Zero();
  }
  ground_z /= active;
  const double z = std::max(state.p_WCom.z() - ground_z, kMinComHeight);
  const double w = std::sqrt(info.gravity / z);

  // p_cmd = xi_d + (1 + k / w) (xi - xi_d),  xi = x + v / w
  const Eigen::Vector2d xi = x + state.v_WCom.head<2>() / w;
  const Eigen::Vector2d xi_d = targets.p_WCom.head<2>();
  // x'' = w^2 (x - p) + f_ext / m: the push is cancelled by p += f_ext / (m w^2)
  const Eigen::Vector2d p_cmd =
      xi_d + (1.0 + params.gain / w) * (xi - xi_d) + external / (info.mass * w * w);

  // clamp into the polygon along the ray from its vertex centroid (inside a convex polygon);
  // limits that cannot carry the weight together are ignored (every active sole)
  shared_.Compute(corners_, shares_, &hull_);
  if (hull_.empty()) math::ConvexHullInto(&corners_, &hull_);
  Eigen::Vector2d p = p_cmd;
  if (hull_.size() >= 3) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& v : hull_) centre += v;
    centre /= static_cast<double>(hull_.size());
    const Eigen::Vector2d ray = p_cmd - centre;
    const double length = ray.norm();
    if (length > 1e-12) {
      const double reach = math::DistanceToEdge(hull_, centre, ray / length);
      p = centre + std::min(length, reach) * ray / length;
    }
  }
  *cop = p;
  // hip strategy: the pivot goes beyond p by at most the reach left by the base's rotation
  Eigen::Vector2d cmp = p;
  if (params.hip && hull_.size() >= 3) {
    const double tilt = state.q_WB.normalized().angularDistance(targets.q_WB);
    const double reach = params.hip->reach * std::max(0.0, 1.0 - tilt / params.hip->max_tilt);
    // in the sagittal plane only (the base's heading): rolling the whole body sideways
    // in double support unloads a foot, and costs more than it gains
    const Eigen::Vector3d x_B = state.q_WB.normalized() * Eigen::Vector3d::UnitX();
    Eigen::Vector2d heading(x_B.x(), x_B.y());
    if (heading.norm() > 1e-9) heading.normalize();
    const Eigen::Vector2d beyond = (p_cmd - p).dot(heading) * heading;
    const double n = beyond.norm();
    if (n > 1e-12) cmp = p + std::min(n, reach) * beyond / n;
    if (hip_moment) {
      // (p - cmp, 0) x (f_x, f_y, m g): its x, y parts
      *hip_moment = weight * Eigen::Vector2d(-(cmp - p).y(), (cmp - p).x());
    }
  }
  // f_xy = m w^2 (x - cmp), cmp = p without the hip strategy
  return info.mass * w * w * (x - cmp);
}

}  // namespace poise::control
