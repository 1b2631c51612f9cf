#pragma once
// The bundled Dodo robot for the simulation tests, loaded once per test executable, and
// its default preset (with Dodo's overrides).

#include "poise/mujoco/robot.h"
#include "poise/config/robot_config.h"
#include "poise/sim/robot_presets.h"
#include "support/paths.h"

namespace poise::testing {

inline const mujoco::Robot& Dodo() {
  static const mujoco::Robot robot(config::LoadRobotConfig(DodoConfig()));
  return robot;
}

inline const control::Preset& Qp() {
  static const control::Preset preset = sim::FindPreset(Dodo(), "qp");
  return preset;
}

}  // namespace poise::testing
