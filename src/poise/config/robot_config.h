#pragma once
// The robot config: a small YAML file next to a model that tells poise which body is the
// floating base, which sites are the foot contacts, the sole sizes, the actuators and the
// gains. Nothing about a particular robot is compiled into poise.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/control/balance_controller.h"
#include "poise/control/preset.h"

namespace poise::config {

// A bad robot config; the message names the file and the key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One foot contact: a site (its frame is the contact frame), or a body whose contact frame
// poise derives from the body's collision geoms at the standing keyframe (foot_geometry.h).
struct ContactConfig {
  std::string name;     // contact name, e.g. "left"
  std::string site;     // MJCF site at the sole centre, z axis along the sole normal, or
  std::string body;     // the foot body (exactly one of site and body is set)
  // the sole's size along the frame's x and y axes (length, width), m; none: derived
  // from the foot's collision geoms
  std::optional<Eigen::Vector2d> sole;
};

struct RobotConfig {
  std::string config_path;                 // the YAML file
  std::string name;                        // robot name (default: the file's stem)
  std::string model_path;                  // resolved model file
  std::string keyframe;                    // standing keyframe name (empty = the first key,
                                           // or qpos0 set on the floor if there is none)
  std::string base_body;                   // floating base body (empty = the free joint's)
  std::vector<std::string> actuators;      // torque actuators to drive; empty = all
  std::vector<ContactConfig> contacts;     // foot contacts
  control::SettleConfig settle;            // without a settle section: duration 0
  // the built-in presets with this robot's overrides, before the gains derived from the
  // model: not the presets to run (config/presets.h resolves those, sim::ResolvePresets
  // for a loaded robot)
  std::vector<control::Preset> unresolved_presets;
  // per preset name, the fields the config sets (they win over model-derived defaults)
  std::map<std::string, std::set<std::string>> overrides;
  std::string default_preset = control::kDefaultPreset;
  // what `poise robot init` did to make the model from a URDF (repaired inertials, left-out
  // meshes, stand-ins), one sentence each, for `robot check` to repeat
  std::vector<std::string> import_notes;
};

// Reads and validates a robot config (keys, types, ranges; names are checked against the
// model when a Robot is built). Throws ConfigError.
RobotConfig LoadRobotConfig(const std::string& path);
// The same from YAML text; path names the file in messages and anchors a relative model.
RobotConfig ParseRobotConfig(const std::string& text, const std::string& path);


}  // namespace poise::config
