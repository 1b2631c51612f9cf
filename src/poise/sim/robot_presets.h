#pragma once
// A loaded robot's presets: its config's, with the gains derived from its model's size
// (config/presets.h, with mujoco::Robot::scale()).

#include <string>

#include "poise/config/presets.h"
#include "poise/control/preset.h"
#include "poise/mujoco/robot.h"

namespace poise::sim {

config::RobotPresets ResolvePresets(const mujoco::Robot& robot);
// The preset of that name (the config's default when empty); throws config::ConfigError
// listing the known names.
control::Preset FindPreset(const mujoco::Robot& robot, const std::string& name);

}  // namespace poise::sim
