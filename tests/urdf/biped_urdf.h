#pragma once
// A synthetic biped as a URDF, in the shapes published descriptions come in: a 12-joint
// biped (hip yaw, roll, pitch, knee, ankle pitch, roll per leg) on straight legs, with a
// sole frame on a fixed joint under each foot, and options for what such files get wrong.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "support/paths.h"

namespace poise::testing {

struct BipedUrdf {
  // the feet's collision: a box primitive, or a mesh file named by this reference
  // (package://..., a relative path or an absolute one), of a 0.18 x 0.09 x 0.03 m box
  std::string foot_mesh;
  bool world_link = false;       // a `world` root welded to the pelvis by a fixed joint
  bool zero_mass_link = false;   // the left hip-yaw link with mass 0
  bool negative_moment = false;  // the left shin's inertia with a negative moment
  bool triangle_violated = false;  // the right shin's moments 0.01, 0.01, 0.05
  bool no_inertial_link = false;   // the right hip-yaw link without <inertial>
  double effort = 60;            // every joint's effort limit, N m, at scale 1 (0: none given)
  // the pelvis's visual geometry: a box, or a mesh file by this reference (which may be
  // missing: published descriptions often ship without their visual meshes)
  std::string pelvis_visual_mesh;
  // the class of robot: every length times scale, every mass times mass_scale x scale^3
  // (the efforts with them, as m g l); a trunk on a waist yaw joint above the pelvis
  // carrying trunk_mass (kg at scale 1) and, with arms, two 2-joint arms
  double scale = 1;
  double mass_scale = 1;
  bool waist = false;
  double trunk_mass = 8;
  bool arms = false;
};

inline std::string BoxInertia(double m, double x, double y, double z) {
  return fmt::format(R"(<inertia ixx="{:.6g}" iyy="{:.6g}" izz="{:.6g}" ixy="0" ixz="0" iyz="0"/>)",
                     m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12);
}

inline std::string MakeBipedUrdf(const BipedUrdf& o) {
  const double k = o.scale;
  const double km = o.mass_scale * k * k * k;
  const auto L = [k](double x) { return x * k; };
  const auto M = [km](double m) { return m * km; };
  const auto V = [k](double x, double y, double z) {
    return fmt::format("{:.6g} {:.6g} {:.6g}", x * k, y * k, z * k);
  };
  // a link of mass m (at scale 1) with a box's inertia (x, y, z) about its COM at (cx, cy, cz)
  const auto inertial = [&](double m, double x, double y, double z, double cx, double cy, double cz) {
    return fmt::format(R"(<inertial><origin xyz="{}"/><mass value="{:.6g}"/>{}</inertial>)",
                       V(cx, cy, cz), M(m), BoxInertia(M(m), L(x), L(y), L(z)));
  };
  const double effort = o.effort * km * k;
  const auto limit = [&](double lo, double hi) {
    return o.effort > 0 ? fmt::format(R"(<limit lower="{:g}" upper="{:g}" effort="{:.6g}" velocity="20"/>)", lo, hi, effort)
                        : fmt::format(R"(<limit lower="{:g}" upper="{:g}" velocity="20"/>)", lo, hi);
  };
  const auto joint = [&](const std::string& name, const std::string& parent, const std::string& child,
                         const std::string& xyz, const std::string& axis, const std::string& lim) {
    return fmt::format(R"(<joint name="{}" type="revolute"><parent link="{}"/><child link="{}"/><origin xyz="{}"/><axis xyz="{}"/>{}<dynamics damping="0.05" friction="0.02"/></joint>
)",
                       name, parent, child, xyz, axis, lim);
  };
  std::string u = "<?xml version=\"1.0\"?>\n<robot name=\"synthbiped\">\n";
  if (o.world_link) {
    u += fmt::format(R"(<link name="world"/>
<joint name="weld" type="fixed"><parent link="world"/><child link="pelvis"/><origin xyz="{}"/></joint>
)",
                     V(0, 0, 0.8));
  }
  u += fmt::format(R"(<link name="pelvis">
  {}
  <visual><geometry>{}</geometry></visual>
  <collision><origin xyz="{}"/><geometry><box size="{}"/></geometry></collision>
</link>
)",
                   inertial(6, 0.2, 0.26, 0.14, 0, 0, 0.05),
                   o.pelvis_visual_mesh.empty()
                       ? fmt::format(R"(<box size="{}"/>)", V(0.2, 0.26, 0.14))
                       : fmt::format(R"(<mesh filename="{}"/>)", o.pelvis_visual_mesh),
                   V(0, 0, 0.05), V(0.2, 0.26, 0.14));
  if (o.waist) {
    u += joint("waist_yaw", "pelvis", "trunk", V(0, 0, 0.12), "0 0 1", limit(-1, 1));
    u += fmt::format(R"(<link name="trunk">
  {}
  <collision><origin xyz="{}"/><geometry><box size="{}"/></geometry></collision>
</link>
)",
                     inertial(o.trunk_mass, 0.18, 0.26, 0.3, 0, 0, 0.15), V(0, 0, 0.15), V(0.18, 0.26, 0.3));
    if (o.arms) {
      for (const char* side : {"left", "right"}) {
        const double y = std::string(side) == "left" ? 0.17 : -0.17;
        const std::string s(side);
        u += joint(s + "_shoulder_pitch", "trunk", s + "_upper_arm", V(0, y, 0.28), "0 1 0", limit(-2, 2));
        u += fmt::format(R"(<link name="{}_upper_arm">{}<collision><origin xyz="{}"/><geometry><cylinder radius="{:.6g}" length="{:.6g}"/></geometry></collision></link>
)",
                         s, inertial(0.8, 0.06, 0.06, 0.25, 0, 0, -0.12), V(0, 0, -0.12), L(0.03), L(0.2));
        u += joint(s + "_elbow", s + "_upper_arm", s + "_forearm", V(0, 0, -0.25), "0 1 0", limit(-2, 0));
        u += fmt::format(R"(<link name="{}_forearm">{}</link>
)",
                         s, inertial(0.5, 0.05, 0.05, 0.22, 0, 0, -0.1));
      }
    }
  }
  for (const char* side : {"left", "right"}) {
    const bool left = std::string(side) == "left";
    const std::string s(side);
    const double y = left ? 0.09 : -0.09;
    const auto small_link = [&](const std::string& name, bool zero_mass, bool no_inertial) {
      if (no_inertial) return fmt::format("<link name=\"{}_{}\"/>\n", side, name);
      if (zero_mass) {
        return fmt::format(R"(<link name="{}_{}"><inertial><mass value="0"/>{}</inertial></link>
)",
                           side, name, BoxInertia(M(0.3), L(0.06), L(0.06), L(0.06)));
      }
      return fmt::format("<link name=\"{}_{}\">{}</link>\n", side, name, inertial(0.3, 0.06, 0.06, 0.06, 0, 0, 0));
    };
    u += joint(s + "_hip_yaw", "pelvis", s + "_hip_yaw_link", V(0, y, -0.05), "0 0 1", limit(-1.5, 1.5));
    u += small_link("hip_yaw_link", left && o.zero_mass_link, !left && o.no_inertial_link);
    u += joint(s + "_hip_roll", s + "_hip_yaw_link", s + "_hip_roll_link", V(0, 0, -0.04), "1 0 0", limit(-1.5, 1.5));
    u += small_link("hip_roll_link", false, false);
    u += joint(s + "_hip_pitch", s + "_hip_roll_link", s + "_thigh", V(0, 0, 0), "0 1 0", limit(-1.5, 1.5));
    u += fmt::format(R"(<link name="{}_thigh">
  {}
  <collision><origin xyz="{}"/><geometry><cylinder radius="{:.6g}" length="{:.6g}"/></geometry></collision>
</link>
)",
                     side, inertial(1.5, 0.08, 0.08, 0.3, 0, 0, -0.15), V(0, 0, -0.15), L(0.04), L(0.22));
    u += joint(s + "_knee", s + "_thigh", s + "_shin", V(0, 0, -0.3), "0 1 0", limit(0, 2.4));
    std::string shin = inertial(1.0, 0.07, 0.07, 0.3, 0, 0, -0.15);
    if (left && o.negative_moment) {
      shin = fmt::format(R"(<inertial><origin xyz="{}"/><mass value="{:.6g}"/><inertia ixx="0.0079" iyy="-0.0079" izz="0.0008" ixy="0" ixz="0" iyz="0"/></inertial>)",
                         V(0, 0, -0.15), M(1.0));
    }
    if (!left && o.triangle_violated) {
      shin = fmt::format(R"(<inertial><origin xyz="{}"/><mass value="{:.6g}"/><inertia ixx="0.01" iyy="0.01" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>)",
                         V(0, 0, -0.15), M(1.0));
    }
    u += fmt::format(R"(<link name="{}_shin">
  {}
  <collision><origin xyz="{}"/><geometry><cylinder radius="{:.6g}" length="{:.6g}"/></geometry></collision>
</link>
)",
                     side, shin, V(0, 0, -0.15), L(0.035), L(0.2));
    u += joint(s + "_ankle_pitch", s + "_shin", s + "_ankle_link", V(0, 0, -0.3), "0 1 0", limit(-1.5, 1.5));
    u += small_link("ankle_link", false, false);
    u += joint(s + "_ankle_roll", s + "_ankle_link", s + "_foot", V(0, 0, 0), "1 0 0", limit(-1.5, 1.5));
    const std::string foot_geometry =
        o.foot_mesh.empty()
            ? fmt::format(R"(<box size="{}"/>)", V(0.18, 0.09, 0.03))
            : fmt::format(R"(<mesh filename="{}" scale="{:g} {:g} {:g}"/>)", o.foot_mesh, k, k, k);
    u += fmt::format(R"(<link name="{0}_foot">
  {1}
  <visual><origin xyz="{2}"/><geometry><box size="{3}"/></geometry></visual>
  <collision><origin xyz="{2}"/><geometry>{4}</geometry></collision>
</link>
<joint name="{0}_sole_joint" type="fixed"><parent link="{0}_foot"/><child link="{0}_sole"/><origin xyz="{5}"/></joint>
<link name="{0}_sole"/>
)",
                     side, inertial(0.4, 0.18, 0.09, 0.03, 0.02, 0, -0.03), V(0.02, 0, -0.03),
                     V(0.18, 0.09, 0.03), foot_geometry, V(0.02, 0, -0.045));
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


}  // namespace poise::testing
