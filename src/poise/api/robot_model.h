#pragma once
// Internal to the api layer: what a poise::Robot handle shares, the loaded robot (its
// MuJoCo adapter and resolved presets) and the names of its state's entries.

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "poise/api/controller.h"
#include "poise/config/presets.h"
#include "poise/config/robot_config.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/robot_presets.h"

namespace poise::detail {

// The loaded robot, shared by the Robot handles and the controllers built on it.
struct RobotModel {
  explicit RobotModel(const std::string& path)
      : robot(config::LoadRobotConfig(path)), presets(sim::ResolvePresets(robot)) {
    const mjModel* m = robot.model();
    for (int j = 0; j < m->njnt; ++j) {
      const char* n = mj_id2name(m, mjOBJ_JOINT, j);
      const std::string name = n != nullptr ? n : "joint" + std::to_string(j);
      switch (m->jnt_type[j]) {
        case mjJNT_FREE:
          for (const char* a : {"x", "y", "z", "qw", "qx", "qy", "qz"}) position_names.push_back(name + ":" + a);
          for (const char* a : {"vx", "vy", "vz", "wx", "wy", "wz"}) velocity_names.push_back(name + ":" + a);
          break;
        case mjJNT_BALL:
          for (const char* a : {"qw", "qx", "qy", "qz"}) position_names.push_back(name + ":" + a);
          for (const char* a : {"wx", "wy", "wz"}) velocity_names.push_back(name + ":" + a);
          break;
        default:
          position_names.push_back(name);
          velocity_names.push_back(name);
      }
    }
    for (const control::ContactInfo& c : robot.info().contacts) contact_names.push_back(c.name);
    for (const control::Preset& p : presets.presets) preset_names.push_back(p.name);
  }
  mujoco::Robot robot;
  config::RobotPresets presets;
  std::vector<std::string> position_names, velocity_names, contact_names, preset_names;
};

}  // namespace poise::detail
