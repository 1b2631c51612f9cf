#pragma once
// A robot's presets, resolved: the built-in presets with the robot config's overrides, and
// the gains the config leaves unset derived from the model's size (model_gains.h) for the
// default preset and the presets built on it.

#include <map>
#include <string>
#include <vector>

#include "poise/config/robot_config.h"
#include "poise/control/model_gains.h"
#include "poise/control/preset.h"

namespace poise::config {

struct RobotPresets {
  std::vector<control::Preset> presets;
  std::string default_preset;
  // of the default preset: the fields derived from the model, and those the config set
  std::vector<std::string> derived_fields;
  std::vector<std::string> set_fields;
  // per preset derived from the model (the default one and those built on it): the fields
  // derived, in the table's order; a field of a feature the preset has off (qp's stepping)
  // is not
  std::map<std::string, std::vector<std::string>> derived_by_preset;

  // The preset of that name (the default one when name is empty); throws ConfigError
  // listing the known names.
  const control::Preset& Find(const std::string& name = "") const;
};

// Resolves the config's presets for a model of size s (mujoco::Robot::scale()). Throws
// ConfigError naming the config and the preset when a derived gain is out of range.
RobotPresets ResolvePresets(const RobotConfig& config, const control::ModelScale& s);

}  // namespace poise::config
