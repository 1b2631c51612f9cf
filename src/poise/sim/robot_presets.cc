#include "poise/sim/robot_presets.h"

namespace poise::sim {

config::RobotPresets ResolvePresets(const mujoco::Robot& robot) {
  return config::ResolvePresets(robot.config(), robot.scale());
}

control::Preset FindPreset(const mujoco::Robot& robot, const std::string& name) {
  return ResolvePresets(robot).Find(name);
}

}  // namespace poise::sim
