#pragma once
// A synthetic biped as a URDF, in the shapes published descriptions come in: a 12-joint
// biped (hip yaw, roll, pitch, knee, ankle pitch, roll per leg) on straight legs, with a
// sole frame on a fixed joint under each foot, and options for what such files get wrong.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

namespace poise::testing {

struct BipedUrdf {
  // the feet's collision: a box primitive, or a mesh file named by this reference
  // (package://..., a relative path or an absolute one)
  std::string foot_mesh;
  bool world_link = false;       // a `world` root welded to the pelvis by a fixed joint
  bool zero_mass_link = false;   // the left hip-yaw link with mass 0
  bool negative_moment = false;  // the left shin's inertia with a negative moment
  bool triangle_violated = false;  // the right shin's moments 0.01, 0.01, 0.05
  bool no_inertial_link = false;   // the right hip-yaw link without <inertial>
  double effort = 60;            // every joint's effort limit, N m (0: none given)
  // the pelvis's visual geometry: a box, or a mesh file by this reference (which may be
  // missing: published descriptions often ship without their visual meshes)
  std::string pelvis_visual_mesh;
};

inline std::string BoxInertia(double m, double x, double y, double z) {
  return fmt::format(R"(<inertia ixx="{:.6g}" iyy="{:.6g}" izz="{:.6g}" ixy="0" ixz="0" iyz="0"/>)",
                     m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12);
}

inline std::string MakeBipedUrdf(const BipedUrdf& o) {
  std::string u = "<?xml version=\"1.0\"?>\n<robot name=\"synthbiped\">\n";
  if (o.world_link) {
    u += R"(<link name="world"/>
<joint name="weld" type="fixed"><parent link="world"/><child link="pelvis"/><origin xyz="0 0 0.8"/></joint>
)";
  }
  u += fmt::format(R"(<link name="pelvis">
  <inertial><origin xyz="0 0 0.05"/><mass value="6"/>{}</inertial>
  <visual><geometry>{}</geometry></visual>
  <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.26 0.14"/></geometry></collision>
</link>
)",
                   BoxInertia(6, 0.2, 0.26, 0.14),
                   o.pelvis_visual_mesh.empty()
                       ? std::string(R"(<box size="0.2 0.26 0.14"/>)")
                       : fmt::format(R"(<mesh filename="{}"/>)", o.pelvis_visual_mesh));
  const std::string limit =
      o.effort > 0 ? fmt::format(R"(<limit lower="-1.5" upper="1.5" effort="{:g}" velocity="20"/>)", o.effort)
                   : std::string(R"(<limit lower="-1.5" upper="1.5" velocity="20"/>)");
  const std::string knee_limit =
      o.effort > 0 ? fmt::format(R"(<limit lower="0" upper="2.4" effort="{:g}" velocity="20"/>)", o.effort)
                   : std::string(R"(<limit lower="0" upper="2.4" velocity="20"/>)");
  for (const char* side : {"left", "right"}) {
    const bool left = std::string(side) == "left";
    const double y = left ? 0.09 : -0.09;
    const auto joint = [&](const std::string& name, const std::string& parent,
                           const std::string& child, const std::string& xyz,
                           const std::string& axis, const std::string& lim) {
      return fmt::format(R"(<joint name="{0}_{1}" type="revolute"><parent link="{2}"/><child link="{0}_{3}"/><origin xyz="{4}"/><axis xyz="{5}"/>{6}<dynamics damping="0.05" friction="0.02"/></joint>
)",
                         side, name, parent, child, xyz, axis, lim);
    };
    const auto small_link = [&](const std::string& name, bool zero_mass, bool no_inertial) {
      if (no_inertial) return fmt::format("<link name=\"{}_{}\"/>\n", side, name);
      return fmt::format(R"(<link name="{}_{}"><inertial><mass value="{}"/>{}</inertial></link>
)",
                         side, name, zero_mass ? "0" : "0.3", BoxInertia(0.3, 0.06, 0.06, 0.06));
    };
    u += joint("hip_yaw", "pelvis", "hip_yaw_link", fmt::format("0 {} -0.05", y), "0 0 1", limit);
    u += small_link("hip_yaw_link", left && o.zero_mass_link, !left && o.no_inertial_link);
    u += joint("hip_roll", std::string(side) + "_hip_yaw_link", "hip_roll_link", "0 0 -0.04", "1 0 0", limit);
    u += small_link("hip_roll_link", false, false);
    u += joint("hip_pitch", std::string(side) + "_hip_roll_link", "thigh", "0 0 0", "0 1 0", limit);
    u += fmt::format(R"(<link name="{}_thigh">
  <inertial><origin xyz="0 0 -0.15"/><mass value="1.5"/>{}</inertial>
  <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
</link>
)",
                     side, BoxInertia(1.5, 0.08, 0.08, 0.3));
    u += joint("knee", std::string(side) + "_thigh", "shin", "0 0 -0.3", "0 1 0", knee_limit);
    std::string shin_inertia = BoxInertia(1.0, 0.07, 0.07, 0.3);
    if (left && o.negative_moment) {
      shin_inertia = R"(<inertia ixx="0.0079" iyy="-0.0079" izz="0.0008" ixy="0" ixz="0" iyz="0"/>)";
    }
    if (!left && o.triangle_violated) {
      shin_inertia = R"(<inertia ixx="0.01" iyy="0.01" izz="0.05" ixy="0" ixz="0" iyz="0"/>)";
    }
    u += fmt::format(R"(<link name="{}_shin">
  <inertial><origin xyz="0 0 -0.15"/><mass value="1.0"/>{}</inertial>
  <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.035" length="0.2"/></geometry></collision>
</link>
)",
                     side, shin_inertia);
    u += joint("ankle_pitch", std::string(side) + "_shin", "ankle_link", "0 0 -0.3", "0 1 0", limit);
    u += small_link("ankle_link", false, false);
    u += joint("ankle_roll", std::string(side) + "_ankle_link", "foot", "0 0 0", "1 0 0", limit);
    const std::string foot_geometry =
        o.foot_mesh.empty() ? std::string(R"(<box size="0.18 0.09 0.03"/>)")
                            : fmt::format(R"(<mesh filename="{}"/>)", o.foot_mesh);
    u += fmt::format(R"(<link name="{0}_foot">
  <inertial><origin xyz="0.02 0 -0.03"/><mass value="0.4"/>{1}</inertial>
  <visual><origin xyz="0.02 0 -0.03"/><geometry><box size="0.18 0.09 0.03"/></geometry></visual>
  <collision><origin xyz="0.02 0 -0.03"/><geometry>{2}</geometry></collision>
</link>
<joint name="{0}_sole_joint" type="fixed"><parent link="{0}_foot"/><child link="{0}_sole"/><origin xyz="0.02 0 -0.045"/></joint>
<link name="{0}_sole"/>
)",
                     side, BoxInertia(0.4, 0.18, 0.09, 0.03), foot_geometry);
  }
  u += "</robot>\n";
  return u;
}

// An ASCII STL of a box (size x, y, z) centred at the origin.
inline std::string BoxStl(double x, double y, double z) {
  const double a = x / 2, b = y / 2, c = z / 2;
  const double v[8][3] = {{-a, -b, -c}, {a, -b, -c}, {a, b, -c}, {-a, b, -c},
                          {-a, -b, c},  {a, -b, c},  {a, b, c},  {-a, b, c}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string s = "solid box\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      s += fmt::format("   vertex {} {} {}\n", v[t[k]][0], v[t[k]][1], v[t[k]][2]);
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid box\n";
}

// The same box as a binary STL (what MuJoCo 2.2.2 reads).
inline std::string BoxStlBinary(double x, double y, double z) {
  const float a = static_cast<float>(x / 2), b = static_cast<float>(y / 2), c = static_cast<float>(z / 2);
  const float v[8][3] = {{-a, -b, -c}, {a, -b, -c}, {a, b, -c}, {-a, b, -c},
                         {-a, -b, c},  {a, -b, c},  {a, b, c},  {-a, b, c}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string s(80, ' ');
  const uint32_t n = 12;
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : f) {
    const float normal[3] = {0, 0, 0};
    s.append(reinterpret_cast<const char*>(normal), 12);
    for (int k = 0; k < 3; ++k) s.append(reinterpret_cast<const char*>(v[t[k]]), 12);
    s.append(2, '\0');
  }
  return s;
}

inline void WriteFile(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace poise::testing
