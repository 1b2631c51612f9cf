#pragma once
// How fast the feet creep under a steady horizontal load. MuJoCo's contacts are soft: with
// its default pyramidal friction cone a foot slides at a speed proportional to the
// tangential force it carries, even far inside the friction cone (the cone's edges mix the
// normal and frictional directions, so the friction is as soft as the normal contact). A
// push the ankles can hold for a second can then slide a foot past the slip criterion; the
// model's <option cone="elliptic" impratio="..."> makes friction stiffer than the normal
// contact. This measures the creep on the robot as it balances.

#include "poise/control/preset.h"
#include "poise/mujoco/robot.h"
#include "poise/mujoco/robot_check.h"

namespace poise::sim {

struct CreepMeasurement {
  double load = 0;        // N, the steady horizontal push at the whole-body COM
  double speed = 0;       // m/s, the fastest foot's mean sliding speed under it
  double per_newton = 0;  // speed / load, m/s per N (creep is linear in the load)
};

// The load is `share` of the robot's weight along +x, held from 0.5 s after the settle
// phase for kCreepHold s; the speed is measured over its last kCreepWindow s, after the
// transient of its onset. Throws std::invalid_argument for a share outside (0, 0.5], and
// std::runtime_error if the robot falls under the load.
CreepMeasurement MeasureCreep(const mujoco::Robot& robot, const control::Preset& preset,
                              double share = 0.05);

inline constexpr double kCreepHold = 1.5;    // s
inline constexpr double kCreepWindow = 1.0;  // s

// Measures the creep with the robot's default preset and adds it to `report`: a derived
// line, and a note (CheckItem::kContactCreep) when a force push held 1 s at the sustained
// ankle-strategy bound along x would slide the feet further than kCreepNoteSlide.
void ReportCreep(const mujoco::Robot& robot, mujoco::RobotReport* report);

// A fifth of the push trials' slip criterion (TrialCriteria::max_slip): creep that eats
// more than that of it limits the push capacity, m.
inline constexpr double kCreepNoteSlide = 0.002;

}  // namespace poise::sim
