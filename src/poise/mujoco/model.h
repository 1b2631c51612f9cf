#pragma once
// Owning handles for mjModel and mjData, and model loading with clear errors.

#include <memory>
#include <string>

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

// A new mjData for the model (throws std::runtime_error if MuJoCo cannot allocate it).
DataPtr MakeData(const mjModel* m);

}  // namespace poise::mujoco
