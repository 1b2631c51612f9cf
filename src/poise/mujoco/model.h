#pragma once
// Owning handles for mjModel and mjData, and model loading with clear errors.

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace poise::mujoco {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF (or MJB) file. Throws std::runtime_error naming the file and MuJoCo's
// message when it is missing or does not compile. Installs the MuJoCo handlers first.
ModelPtr LoadModel(const std::string& path);

// Throws std::runtime_error naming the file, the array and the element's object (body,
// joint, geom, keyframe, ...) when a real number of the model (an option, a body's mass, a
// joint's damping, a keyframe's qpos, ...) is not finite. MuJoCo's compiler accepts "nan"
// and "inf" in MJCF; such a model resets its simulation at the first step.
void CheckModelFinite(const mjModel* m, const std::string& path);

// The longest physics step poise balances with, s: the controller runs one tick per
// step, and at 50 Hz a biped's balance is already coarse.
inline constexpr double kMaxTimestep = 0.02;
// The shortest, s: 100 kHz; a shorter step is a typo, and a second of it a million ticks.
inline constexpr double kMinTimestep = 1e-5;

// What every model must be for poise to run a controller on it, whatever the config:
// every real number finite (CheckModelFinite), a timestep in [kMinTimestep, kMaxTimestep]
// (0 never advances, a negative one runs backwards), gravity along -z, actuators, no
// negative damping, armature, dry friction, stiffness or mass, none of contact, constraint,
// gravity, actuation or control clamping disabled (<flag>), and every plane fixed to the
// world that a moving geom can touch level at z = 0 and facing up. Throws
// std::runtime_error naming the file and what is wrong.
void CheckModelForControl(const mjModel* m, const std::string& path);

// Whether some plane fixed to the world (the floor) can touch a collision geom of a body
// marked in `foot_body` (indexed by body id): by their contype/conaffinity bits or an
// explicit pair.
bool HasFloorFor(const mjModel* m, const std::vector<bool>& foot_body);

// Whether geom g can touch the floor: some plane fixed to the world collides with it.
bool TouchesFloor(const mjModel* m, int g);

// The message for a model without a floor for its feet.
std::string NoFloorMessage(const std::string& path);

// A new mjData for the model (throws std::runtime_error if MuJoCo cannot allocate it).
DataPtr MakeData(const mjModel* m);

}  // namespace poise::mujoco
