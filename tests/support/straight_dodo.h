#pragma once
// Dodo standing with straight legs: its keyframe with every leg joint at 0 (the knees at their
// stops, the torso 0.54 m up so the soles touch the floor), as many published models stand:
// a singular stance, which poise bends before it balances (poise/mujoco/leg_bend.h).

#include <string>

#include "support/edited_dodo.h"

namespace poise::testing {

// The path of a robot config for that Dodo (written once per test process).
inline std::string StraightLeggedDodoConfig() {
  static const std::string path = EditedDodoConfig(
      "straight_dodo", {{"qpos=\"0 0 0.5221346 1 0 0 0", "qpos=\"0 0 0.54 1 0 0 0"},
                        {"0 0 -0.3 0.6 -0.3 0", "0 0 0 0 0 0"}});
  return path;
}

}  // namespace poise::testing
