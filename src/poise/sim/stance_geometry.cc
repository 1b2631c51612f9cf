#include "poise/sim/stance_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "poise/control/static_stance.h"
#include "poise/math/support_polygon.h"
#include "poise/sim/runner.h"

namespace poise::sim {

double SettledStance::EdgeDistance(const Eigen::Vector2d& dir) const {
  return math::DistanceToEdge(polygon, com_xy, dir.normalized());
}

double SettledStance::ForceBound(const Eigen::Vector3d& direction, double duration) const {
  const Eigen::Vector2d h = direction.head<2>();
  if (h.norm() < 1e-9) return 0;
  // friction caps the ground's horizontal reaction m g (x - p) / z at mu m g, so the lever
  // between the COM and the centre of pressure is at most mu z
  const double lever =
      std::min(EdgeDistance(h), mu * geometry.com_height) * ActuationShare(h);
  // the push's horizontal part is what the feet must resist
  return math::AnkleStrategyForceBound(geometry, lever, duration) / h.norm();
}

double SettledStance::ActuationShare(const Eigen::Vector2d& dir) const {
  if (!statics) return 1.0;
  return control::ActuationShare(statics->info, statics->state,
                                 Eigen::Vector3d(dir.x(), dir.y(), 0.0));
}

double SettledStance::TorqueBound(const Eigen::Vector3d& axis) const {
  const Eigen::Vector3d a = axis.normalized();
  if (std::abs(a.z()) > 1.0 - 1e-9) {
    // about the vertical: friction torsion mu m g r, with the weight shared equally by the
    // polygon's corners at mean distance r from the COM projection
    double r = 0;
    for (const Eigen::Vector2d& p : polygon) r += (p - com_xy).norm();
    return polygon.empty() ? 0 : mu * geometry.mass * geometry.gravity * r / polygon.size();
  }
  // about a horizontal axis: the centre of pressure moves along axis x e_z
  const Eigen::Vector3d shift = a.cross(Eigen::Vector3d::UnitZ());
  if (std::abs(a.z()) > 1e-9) return 0;  // tilted axes: no bound is computed
  return math::StaticTorqueBound(geometry, EdgeDistance(shift.head<2>())) /
         shift.head<2>().norm();
}

SettledStance MeasureSettledStance(const mujoco::Robot& robot, const control::Preset& preset,
                                   double quiet, const OneFootStance& one_foot) {
  RunOptions options;
  options.duration = robot.config().settle.duration + quiet;
  if (!one_foot.foot.empty()) {
    options.one_foot = EndingInTheHold(one_foot, robot.config().settle.duration);
    options.one_foot.hold = quiet;
    options.duration = options.one_foot.HoldEnd();
  }
  Runner runner(robot, preset, options);
  const RunSummary summary = runner.Run();
  if (summary.fell) {
    throw std::runtime_error("robot '" + robot.config().name + "' does not stand with preset '" +
                             preset.name + "'");
  }
  const mjModel* m = robot.model();
  const mjData* d = runner.data();
  // the feet touching the ground (contact points between a foot and anything else)
  const int feet = static_cast<int>(robot.info().contacts.size());
  std::vector<int> touching(feet, 0);
  int points = 0;
  double ground_z = 0;
  for (int j = 0; j < d->ncon; ++j) {
    const mjContact& c = d->contact[j];
    const int foot1 = robot.FootOfBody(m->geom_bodyid[c.geom1]);
    const int foot2 = robot.FootOfBody(m->geom_bodyid[c.geom2]);
    if ((foot1 >= 0) == (foot2 >= 0)) continue;  // not a foot, or foot on foot
    ++touching[foot1 >= 0 ? foot1 : foot2];
    ++points;
    ground_z += c.pos[2];
  }
  if (points < 3) {
    throw std::runtime_error("robot '" + robot.config().name +
                             "' has fewer than 3 foot contact points at its settled stance");
  }
  // The support polygon: the soles of the touching feet (the rectangles poise derived from
  // their geometry or the config gave), at their settled poses. Not the hull of the
  // simulator's contact points: on a box they are the sole's corners, but on a mesh foot
  // they are the few vertices MuJoCo picks, which change as the load moves.
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < feet; ++i) {
    if (touching[i] == 0) continue;
    math::AppendSoleCorners(robot.info().contacts[i].sole, robot.ContactPosition(d, i),
                            robot.ContactRotation(d, i), 1.0, &corners);
  }
  SettledStance s;
  s.contact_points = points;
  ground_z /= static_cast<double>(points);
  s.polygon = math::ConvexHull(corners);
  const Eigen::Vector3d com(d->subtree_com + 3 * robot.base_body());
  s.com_xy = com.head<2>();
  s.geometry.mass = robot.info().mass;
  s.geometry.gravity = robot.info().gravity;
  s.geometry.com_height = com.z() - ground_z;
  s.mu = robot.info().contacts.front().sole.mu;
  for (const control::ContactInfo& c : robot.info().contacts) s.mu = std::min(s.mu, c.sole.mu);
  auto statics = std::make_shared<SettledStance::Statics>();
  statics->info = robot.info();
  statics->state = runner.state();
  for (int i = 0; i < feet; ++i) statics->state.contacts[i].active = touching[i] > 0;
  s.statics = std::move(statics);
  return s;
}

}  // namespace poise::sim
