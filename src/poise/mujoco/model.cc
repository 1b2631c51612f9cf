#include "poise/mujoco/model.h"

#include <algorithm>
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

std::string GeomName(const mjModel* m, int g) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  return name && *name ? "'" + std::string(name) + "'" : "#" + std::to_string(g);
}

// Whether geoms a and b can collide: their contype/conaffinity bits or an explicit pair.
bool CanCollide(const mjModel* m, int a, int b) {
  if ((m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a])) {
    return true;
  }
  for (int k = 0; k < m->npair; ++k) {
    if ((m->pair_geom1[k] == a && m->pair_geom2[k] == b) ||
        (m->pair_geom1[k] == b && m->pair_geom2[k] == a)) {
      return true;
    }
  }
  return false;
}

bool FixedToWorld(const mjModel* m, int g) { return m->body_weldid[m->geom_bodyid[g]] == 0; }

// Largest height of a floor plane from z = 0, m, and tilt of its normal from +z, rad: what
// MJCF's decimal numbers and a quaternion's rounding leave of an exact placement.
constexpr double kFloorHeightTolerance = 1e-6;
constexpr double kFloorTiltTolerance = 1e-6;

// Throws unless every plane fixed to the world that a moving geom can touch lies at z = 0
// facing up: poise stands the keyframe on z = 0 and measures heights from it, and a plane
// is a half-space (one facing down holds everything above it).
void CheckFloorPlanes(const mjModel* m, const std::string& path) {
  std::vector<int> planes;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE || !FixedToWorld(m, g)) continue;
    for (int o = 0; o < m->ngeom; ++o) {
      if (!FixedToWorld(m, o) && CanCollide(m, g, o)) {
        planes.push_back(g);
        break;
      }
    }
  }
  if (planes.empty()) return;
  // geoms fixed to the world are where the model puts them at any qpos
  DataPtr data = MakeData(m);
  mj_kinematics(m, data.get());
  for (const int g : planes) {
    const mjtNum z = data->geom_xpos[3 * g + 2];
    const mjtNum normal_z = data->geom_xmat[9 * g + 8];  // the plane's z axis, in W
    std::ostringstream what;
    if (normal_z < 0) {
      what << "faces down (its normal is -z, so it holds everything above it)";
    } else if (std::acos(std::min<mjtNum>(normal_z, 1)) > kFloorTiltTolerance) {
      what << "is tilted " << std::acos(std::min<mjtNum>(normal_z, 1)) * 180 / M_PI
           << " deg from level";
    } else if (std::abs(z) > kFloorHeightTolerance) {
      what << "lies at z = " << z << " m";
    } else {
      continue;
    }
    throw std::runtime_error("model file '" + path + "': floor plane " + GeomName(m, g) + " " +
                             what.str() +
                             ": poise stands the robot on a level floor at z = 0 facing up "
                             "(a tilted floor is the floor-tilt fault)");
  }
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
  // what the simulation leaves out: poise balances against gravity, on contact forces, with
  // the motors' torques up to their control range
  static const struct {
    int flag;
    const char* name;
    const char* why;
  } kNeeded[] = {
      {mjDSBL_CONTACT, "contact", "the feet would pass through the floor"},
      {mjDSBL_CONSTRAINT, "constraint", "no constraint force (contact included) holds the feet"},
      {mjDSBL_GRAVITY, "gravity", "the robot would weigh nothing, while poise balances its weight"},
      {mjDSBL_ACTUATION, "actuation", "the motors would apply no torque"},
      {mjDSBL_CLAMPCTRL, "clampctrl",
       "the motors' controls would not be clamped to ctrlrange, the torque limits poise plans "
       "with"},
  };
  for (const auto& n : kNeeded) {
    if (m->opt.disableflags & n.flag) {
      throw std::runtime_error("model file '" + path + "': <flag " + n.name +
                               "=\"disable\"/> in <option>: " + n.why);
    }
  }
  CheckFloorPlanes(m, path);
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
  // a plane: other geoms (a box, a height field) are where the keyframe's placement on
  // z = 0 and the heights poise measures do not know the floor to be
  for (int w = 0; w < m->ngeom; ++w) {
    if (m->geom_type[w] != mjGEOM_PLANE || !FixedToWorld(m, w)) continue;
    for (int f = 0; f < m->ngeom; ++f) {
      if (foot_body[m->geom_bodyid[f]] && CanCollide(m, f, w)) return true;
    }
  }
  return false;
}

bool TouchesFloor(const mjModel* m, int g) {
  for (int w = 0; w < m->ngeom; ++w) {
    if (m->geom_type[w] == mjGEOM_PLANE && FixedToWorld(m, w) && CanCollide(m, g, w)) return true;
  }
  return false;
}

std::string NoFloorMessage(const std::string& path) {
  return "model file '" + path +
         "': no floor: no plane fixed to the world collides with the feet (add a plane at "
         "z = 0 facing up, or check the contype/conaffinity bits)";
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(d);
}

}  // namespace poise::mujoco
