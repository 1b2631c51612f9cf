#pragma once
// The world not being the model: sensor noise, control delay, mass mismatch, a slippery or
// tilted floor, weaker motors. A scenario option of every run; the controller is never told.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"

namespace poise::sim {

// The longest control delay a fault may set, ticks.
inline constexpr int kMaxControlDelay = 1000;

struct Faults {
  // sensors: zero-mean Gaussian noise, standard deviations, drawn afresh every tick
  double joint_position_noise = 0;    // rad
  double joint_velocity_noise = 0;    // rad/s
  double base_orientation_noise = 0;  // rad, a random rotation of the base
  int control_delay = 0;              // ticks between the state a command is computed from
                                      // and the tick it is applied (0 = none)
  // the simulated robot differs from the controller's model
  double mass_scale = 1.0;            // every body's mass and inertia times this
  double payload_mass = 0;            // kg added to the base body ...
  Eigen::Vector3d payload_offset = Eigen::Vector3d::Zero();  // ... at this point, base frame
  // the world
  double floor_friction = 0;          // > 0: the floor's and the soles' sliding friction
  double floor_tilt_deg = 0;          // floor pitched about the y axis (the robot placed on it)
  double torque_scale = 1.0;          // every actuator's control range times this
  unsigned seed = 1;                  // of the noise

  bool Any() const;
  // Whether the simulated model differs from the robot's (a copy is needed).
  bool ChangesModel() const;
  // Whether the controller's state must come from its own model and noisy sensors rather
  // than from the simulation's data.
  bool ChangesEstimate() const;
};

// Parses one "name=value" fault and sets it in *faults: joint-noise (rad), joint-vel-noise
// (rad/s), base-noise (rad), delay (ticks), mass-scale, payload (kg), payload-offset
// (x:y:z, m), friction, floor-tilt (deg), torque-scale, seed. Throws std::invalid_argument
// naming the spec and the reason for an unknown name or an out-of-range value.
void ParseFault(const std::string& spec, Faults* faults);
// Throws std::invalid_argument naming the field when a value is out of range.
void ValidateFaults(const Faults& faults);
// The names ParseFault knows, with their units, for --help texts.
const char* FaultHelp();
// "mass-scale=1.2, delay=5" (empty for none).
std::string ToString(const Faults& faults);

// The fault suite: the faults a balance controller must survive, each at the size a
// test and the README's matrix use.
struct FaultCase {
  std::string name;  // e.g. "control delay 5 ticks"
  Faults faults;
};
std::vector<FaultCase> StandardFaultCases();

// A copy of the robot's model with the model faults applied (masses, payload, friction,
// floor tilt, actuator ranges).
mujoco::ModelPtr MakeFaultyModel(const mujoco::Robot& robot, const Faults& faults);
// After a reset to the keyframe on the faulty model: places the robot on the tilted floor
// (rotates the free base about the point between the feet) and recomputes kinematics.
void PlaceOnFloor(const mujoco::Robot& robot, const Faults& faults, const mjModel* m, mjData* d);

}  // namespace poise::sim
