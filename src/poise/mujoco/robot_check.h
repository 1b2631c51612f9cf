#pragma once
// What poise derives from a robot model and config, and the problems that keep it from
// balancing the robot (`poise robot check`); and a first config for a model it has never
// seen (`poise robot init`).

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "poise/config/robot_config.h"

namespace poise::mujoco {

// What a problem or a note of `robot check` is about.
enum class CheckItem {
  kServoActuators,     // actuators that are position or velocity servos
  kFootNotAnArea,      // a point or line foot
  kLegConstraints,     // equality constraints on the legs (coupled joints, closed chains)
  kOtherConstraints,   // equality constraints away from the legs
  kSprings,            // joints with passive springs
  kDryFriction,        // joints with dry friction (frictionloss), fed forward by qp
  kMeshSole,           // a foot whose collision geometry includes a mesh: few contact points
  kFootOffFloor,       // a foot above the floor at the keyframe
  kSoleTilted,         // a sole tilted from the floor at the keyframe
  kComOutsidePolygon,  // the COM's ground projection outside the support polygon
  kPassiveJoints,      // joints without an actuator
  kFewLegJoints,       // a foot driven by fewer than six actuated joints from the base
  kTorqueTooWeak,      // the torque limits cannot hold the keyframe
  kStaticResidual,     // a static load on the unactuated rows that nothing holds
  kContactCreep,       // soft friction: the feet creep under a steady horizontal load
  kActuationReach,     // the torque limits hold the centre of pressure short of the soles
  kDoesNotStand,       // balanced by the default preset, the robot does not stand
  kLegsPassThrough,    // no geoms of two legs can collide: legs pass through each other
  kUnlimitedTorque,    // actuators without a torque limit (no ctrlrange)
  kImported,           // what the URDF import did (the config's import_notes)
};
const char* ToString(CheckItem item);

struct Finding {
  CheckItem item;
  std::string subject;  // the foot, actuator or list of names it concerns, or empty
  std::string message;  // one sentence, for people
};

// One item of what poise derived: "mass" and "4.02 kg  COM height: ...".
struct ReportLine {
  std::string label;
  std::string value;
};

struct RobotReport {
  std::vector<ReportLine> derived;  // what was derived, in order
  std::vector<Finding> problems;    // each makes balancing impossible
  std::vector<Finding> notes;       // worth a look, but poise can balance the robot
  // Whether a problem of that kind was found.
  bool HasProblem(CheckItem item) const;
};

// Loads the model and resolves the config (throws config::ConfigError or std::runtime_error for a
// config or model that does not load, as Robot does) and reports: mass, sizes, COM
// height, contacts and soles, support polygon, actuated, passive and coupled joints,
// torque limits, static feasibility of the keyframe, derived gains. Problems: position
// servos, coupled joints (equality constraints), a foot off the floor at the keyframe
// (after the keyframe is stood on its lowest sole point, Robot::floor_offset()),
// the COM outside the support polygon, torque limits too weak to hold the keyframe.
RobotReport CheckRobot(const config::RobotConfig& config);

// The static torque of the keyframe above this share of a joint's limit is a problem:
// standing needs headroom on top of the static load to reject any push.
inline constexpr double kMaxStaticShare = 0.9;
// A foot's lowest point further than this from the floor at the keyframe is a problem, m.
inline constexpr double kMaxFootGap = 0.01;
// A static push the torque limits hold to less than this share of what the soles allow
// gets a note (actuation reach).
inline constexpr double kMinActuationShare = 0.98;

// A first robot config for the model (YAML text): the free joint's body as base, the first
// keyframe, the torque motors, and two feet: the lowest collision geoms of two separate
// leaf chains, named left and right by their side of the base. model_ref is the model
// path as the config should write it. Throws std::runtime_error when the model does not
// load or has no free joint or no two feet.
std::string InitialConfig(const std::string& model_path, const std::string& model_ref);

// The two feet `poise robot init` picks (body ids): on the two separate leaf chains of the
// base's subtree whose collision geoms reach lowest at d (current kinematics), the body
// with the lowest geom on each; left is the one on the left of the base's heading. Throws
// std::runtime_error naming model_path when there is no collision geometry below the base
// or no second foot.
struct LegFeet {
  int left = -1;
  int right = -1;
};
LegFeet FindFeet(const mjModel* m, const mjData* d, int base, const std::string& model_path);

}  // namespace poise::mujoco
