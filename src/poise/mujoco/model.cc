#include "poise/mujoco/model.h"

#include <filesystem>
#include <stdexcept>

#include "poise/mujoco/error_handlers.h"

namespace poise::mujoco {

ModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("model file '" + path + "' does not exist or is not a file");
  }
  char error[1024] = "";
  const bool binary = path.size() > 4 && path.substr(path.size() - 4) == ".mjb";
  mjModel* m = binary ? mj_loadModel(path.c_str(), nullptr)
                      : mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) {
    throw std::runtime_error("model file '" + path + "' could not be loaded: " +
                             (error[0] ? std::string(error) : std::string("unknown error")));
  }
  if (error[0]) {
    // mj_loadXML reports compiler warnings in the same buffer while still succeeding;
    // route them through the warning handler so they are printed and counted
    const std::string warning = "while loading '" + path + "': " + error;
    mju_warning(warning.c_str());
  }
  return ModelPtr(m);
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(d);
}

}  // namespace poise::mujoco
