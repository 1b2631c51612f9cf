#include "poise/mujoco/model.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <type_traits>
#include <stdexcept>

#include <mujoco/mjxmacro.h>

#include "poise/io/files.h"
#include "poise/mujoco/error_handlers.h"

namespace poise::mujoco {

ModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::runtime_error("model file '" + path + "' does not exist");
  }
  io::RequireRegularFile(path, "model file");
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

namespace {

// The kind of object whose rows an mjModel array named with this prefix holds.
mjtObj ObjectOfArray(const std::string& array) {
  static const struct {
    const char* prefix;
    mjtObj type;
  } kPrefixes[] = {{"body_", mjOBJ_BODY},         {"jnt_", mjOBJ_JOINT},      {"geom_", mjOBJ_GEOM},
                   {"site_", mjOBJ_SITE},         {"cam_", mjOBJ_CAMERA},     {"light_", mjOBJ_LIGHT},
                   {"actuator_", mjOBJ_ACTUATOR}, {"tendon_", mjOBJ_TENDON},  {"sensor_", mjOBJ_SENSOR},
                   {"key_", mjOBJ_KEY},           {"eq_", mjOBJ_EQUALITY},    {"pair_", mjOBJ_PAIR},
                   {"mesh_", mjOBJ_MESH},         {"hfield_", mjOBJ_HFIELD},  {"tex_", mjOBJ_TEXTURE},
                   {"mat_", mjOBJ_MATERIAL},      {"skin_", mjOBJ_SKIN},      {"numeric_", mjOBJ_NUMERIC}};
  for (const auto& p : kPrefixes) {
    if (array.rfind(p.prefix, 0) == 0) return p.type;
  }
  return mjOBJ_UNKNOWN;
}

// "joint 'l_knee'" for row `row` of `array` (dof rows name their joint).
std::string RowName(const mjModel* m, const std::string& array, int row) {
  mjtObj type = ObjectOfArray(array);
  int id = row;
  if (array.rfind("dof_", 0) == 0) {
    type = mjOBJ_JOINT;
    id = m->dof_jntid[row];
  }
  if (type == mjOBJ_UNKNOWN) return "element " + std::to_string(row);
  const char* name = mj_id2name(m, type, id);
  const char* kind = mju_type2Str(type);  // "joint", "key", ...
  const std::string label = name && name[0] ? "'" + std::string(name) + "'" : "#" + std::to_string(id);
  return std::string(kind ? kind : "element") + " " + label;
}

// The *_user arrays, <numeric> and <tuple> data: numbers MuJoCo stores and never uses.
bool IsUserData(const std::string& array) {
  const std::string suffix = "_user";
  return array.rfind("numeric_", 0) == 0 || array.rfind("tuple_", 0) == 0 ||
         (array.size() > suffix.size() &&
          array.compare(array.size() - suffix.size(), suffix.size(), suffix) == 0);
}

}  // namespace

void CheckModelFinite(const mjModel* m, const std::string& path) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("model file '" + path + "': " + what +
                             " is not finite (MuJoCo accepts nan and inf, its simulation does not)");
  };
#define X(type, name)                                                        \
  if (!std::isfinite(m->opt.name)) fail("option " #name);
  MJOPTION_FLOATS
#undef X
#define X(name, n)                                                           \
  for (int k = 0; k < (n); ++k) {                                             \
    if (!std::isfinite(m->opt.name[k])) fail("option " #name);               \
  }
  MJOPTION_VECTORS
#undef X
  MJMODEL_POINTERS_PREAMBLE(m)
  // user data is the model author's, not the simulation's: left alone
#define X(type, name, nr, nc)                                                \
  if constexpr (std::is_same_v<type, mjtNum>) {                              \
    const std::string array = #name;                                         \
    if (!IsUserData(array)) {                                                \
      for (int r = 0; r < m->nr; ++r) {                                      \
        for (int c = 0; c < (nc); ++c) {                                     \
          if (!std::isfinite(m->name[r * (nc) + c])) {                       \
            fail(array + " of " + RowName(m, array, r));                     \
          }                                                                  \
        }                                                                    \
      }                                                                      \
    }                                                                        \
  }
  MJMODEL_POINTERS
#undef X
}

void CheckModelForControl(const mjModel* m, const std::string& path) {
  CheckModelFinite(m, path);
  const double dt = m->opt.timestep;
  if (dt < kMinTimestep || dt > kMaxTimestep) {
    std::ostringstream msg;
    msg << "model file '" << path << "': timestep " << dt << " s: must be in [" << kMinTimestep
        << ", " << kMaxTimestep << "] s (poise runs one control tick per physics step)";
    throw std::runtime_error(msg.str());
  }
  // gravity down the world z axis (the feet stand on a level floor), and motors to drive
  const mjtNum* g = m->opt.gravity;
  if (!(g[2] < 0) || std::abs(g[0]) + std::abs(g[1]) > 1e-9 * std::abs(g[2])) {
    std::ostringstream msg;
    msg << "model file '" << path << "': gravity (" << g[0] << ", " << g[1] << ", " << g[2]
        << ") must point along -z";
    throw std::runtime_error(msg.str());
  }
  if (m->nu == 0) throw std::runtime_error("model file '" + path + "': the model has no actuators");
  // what no physical joint or body has: negative damping feeds energy in, and so on
  const auto negative = [&](const mjtNum* values, int n, const char* array, mjtObj type,
                            const int* object_of_row) {
    for (int k = 0; k < n; ++k) {
      if (values[k] < 0) {
        const int id = object_of_row ? object_of_row[k] : k;
        const char* name = mj_id2name(m, type, id);
        std::ostringstream msg;
        msg << "model file '" << path << "': " << array << " of " << mju_type2Str(type) << " '"
            << (name ? name : "#" + std::to_string(id)) << "' is " << values[k]
            << ": must be >= 0";
        throw std::runtime_error(msg.str());
      }
    }
  };
  negative(m->dof_damping, m->nv, "dof_damping", mjOBJ_JOINT, m->dof_jntid);
  negative(m->dof_armature, m->nv, "dof_armature", mjOBJ_JOINT, m->dof_jntid);
  negative(m->dof_frictionloss, m->nv, "dof_frictionloss", mjOBJ_JOINT, m->dof_jntid);
  negative(m->jnt_stiffness, m->njnt, "jnt_stiffness", mjOBJ_JOINT, nullptr);
  negative(m->body_mass, m->nbody, "body_mass", mjOBJ_BODY, nullptr);
}

bool HasFloorFor(const mjModel* m, const std::vector<bool>& foot_body) {
  const auto on_foot = [&](int geom) { return foot_body[m->geom_bodyid[geom]]; };
  const auto fixed = [&](int geom) { return m->body_weldid[m->geom_bodyid[geom]] == 0; };
  for (int f = 0; f < m->ngeom; ++f) {
    if (!on_foot(f)) continue;
    for (int w = 0; w < m->ngeom; ++w) {
      if (fixed(w) && ((m->geom_contype[f] & m->geom_conaffinity[w]) ||
                       (m->geom_contype[w] & m->geom_conaffinity[f]))) {
        return true;
      }
    }
  }
  for (int k = 0; k < m->npair; ++k) {
    const int a = m->pair_geom1[k], b = m->pair_geom2[k];
    if ((on_foot(a) && fixed(b)) || (on_foot(b) && fixed(a))) return true;
  }
  return false;
}

std::string NoFloorMessage(const std::string& path) {
  return "model file '" + path +
         "': no floor: no geom fixed to the world collides with the feet (add a plane, or "
         "check the contype/conaffinity bits)";
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(d);
}

}  // namespace poise::mujoco
