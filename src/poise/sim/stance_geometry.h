#pragma once
// What the push bounds need, measured on the model at its settled stance: mass, COM
// height above the ground, the support polygon (convex hull of the soles of the feet in
// contact, at their settled poses), and the sole friction.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "poise/control/robot_state.h"

#include "poise/control/preset.h"
#include "poise/math/push_bounds.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/stance_schedule.h"

namespace poise::sim {

struct SettledStance {
  math::StanceGeometry geometry;
  Eigen::Vector2d com_xy = Eigen::Vector2d::Zero();  // COM ground projection, m
  std::vector<Eigen::Vector2d> polygon;              // support polygon, CCW, m
  double mu = 0;                                     // smallest sole friction coefficient
  int contact_points = 0;
  // The robot at the settled stance (its description and state, the touching feet active),
  // for the share of the polygon's reach its actuators can hold (ActuationShare); null
  // when unknown, then taken as 1.
  struct Statics {
    control::RobotInfo info;
    control::RobotState state;
  };
  std::shared_ptr<const Statics> statics;

  // Of the largest horizontal force along `dir` at the COM that the soles alone could hold
  // at rest, the share the torque limits also allow (control::MaxStaticPush with and
  // without them), in [0, 1]: weak ankles hold the centre of pressure short of the edge.
  double ActuationShare(const Eigen::Vector2d& dir) const;

  // Distance from the COM projection to the polygon edge along a horizontal direction.
  double EdgeDistance(const Eigen::Vector2d& dir) const;
  // The ankle-strategy (force) or static (torque) bound for a push; friction caps the lever
  // of the ground reaction, and for a force the actuators' share (ActuationShare) scales it
  // (see docs/push_bounds.md).
  // For a force, the bound is on the magnitude of a push along `direction`, of which only
  // the horizontal part loads the feet. For a torque the axis must be horizontal (static
  // CoP bound) or vertical (friction torsion bound); 0 is returned for other axes.
  double ForceBound(const Eigen::Vector3d& direction, double duration) const;
  double TorqueBound(const Eigen::Vector3d& axis) const;
};

// Settles the robot with the preset (its settle phase, then `quiet` s of balancing; with a
// one-foot schedule, until `quiet` s into its hold) and measures the stance. Throws
// std::runtime_error if it does not stand or has no contact.
SettledStance MeasureSettledStance(const mujoco::Robot& robot, const control::Preset& preset,
                                   double quiet = 0.5, const OneFootStance& one_foot = {});

}  // namespace poise::sim
