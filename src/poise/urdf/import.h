#pragma once
// A URDF made into a MuJoCo scene poise can balance. MuJoCo 2.2.2 compiles URDF, but as a
// fixed-base model without actuators, with its fixed frames fused away and no floor; this
// does what a robot description leaves to its user:
//
//   - a floating base: a free joint on the root link (a `world` link's fixed joint to the
//     root becomes floating);
//   - every link kept as a body (fixed-joint frames such as soles and IMUs too);
//   - a torque motor on every revolute, continuous and prismatic joint, its range the
//     joint's effort limit; the joints' damping and dry friction from <dynamics>;
//   - inertials MuJoCo refuses (zero mass on a moving link, moments that are not positive
//     or break A + B >= C) repaired and reported per link (inertia.h);
//   - collision geometry only (a URDF without any collides with its visual geometry),
//     meshes found by ROS's rules (meshes.h), copied beside the scene, COLLADA and the
//     like converted to STL;
//   - elliptic friction cones (impratio 10: feet that do not creep), a floor, a light, and
//     collisions of every link with the floor and between the two legs (not within a leg
//     or with the trunk: a URDF's collision shapes overlap at the joints);
//   - a standing keyframe: the URDF's zero pose (each joint within its range) or a given
//     one, with the lowest collision point on the floor.

#include <string>
#include <utility>
#include <vector>

namespace poise::urdf {

struct ImportOptions {
  std::string urdf;                        // the URDF file
  std::string output_dir;  // the scene and its meshes go here (empty: ./<the URDF's robot name>)
  std::vector<std::string> package_paths;  // where package:// references are looked for
  // Go on without the geoms whose mesh files are missing (the link keeps its inertial);
  // otherwise a missing mesh is an error naming every one.
  bool skip_missing_meshes = false;
  // Overwrite the scene and config of an earlier import in output_dir (refused otherwise).
  bool force = false;
  // The armature (kg m^2, rotor inertia seen through the gearbox) of every joint the URDF
  // gives none (URDF has no such field); negative: kArmatureShare of the legs' mean joint
  // inertia at the keyframe.
  double armature = -1;
  // The standing keyframe's joint positions (rad or m) where not the zero pose: a joint of
  // the URDF, within its range.
  std::vector<std::pair<std::string, double>> pose;
};

// A motor's rotor adds its inertia times the gear ratio squared to its joint: on a
// geared robot as much as its light distal links have themselves or more. A URDF cannot
// say it, and without it MuJoCo integrates joints such as a foot's ankle with only the
// foot's small inertia, which chatter against the ground contact (an imported Booster T1
// slid its feet at a 6 N push; with 0.005 kg m^2 it takes 129 N). The default, a share of
// the legs' mean joint inertia (poise's scale for joint gains, docs/robots.md), is the
// armature the published MuJoCo models of the Booster T1 (0.005) and Unitree G1 (0.01) give.
inline constexpr double kArmatureShare = 0.025;

struct ImportReport {
  std::string name;   // the URDF's robot name
  std::string scene;  // the MJCF written (output_dir/<output_dir's name>.xml)
  // what the import did that the URDF did not say, one sentence each
  std::vector<std::string> notes;
  // skipped geoms: "link 'L': URI (not found: N places looked at)"
  std::vector<std::string> missing_meshes;
  // links left without any collision geometry by the skipped meshes
  std::vector<std::string> links_without_collision;
  std::string left_foot, right_foot;  // the feet's links (as `poise robot init` picks them)
  // of those, the links at the end of a chain (below them at most massless frames): a foot
  // that lost its shapes, perhaps, and the feet found above the wrong links
  std::vector<std::string> leg_ends_without_collision;
  std::string config;  // where the robot config goes: output_dir/<name>.yaml (not written here)
};

// Writes output_dir/<name>.xml (name: output_dir's own) and output_dir/meshes/. Throws std::runtime_error naming the
// file and what is wrong: a URDF that does not parse or is not a tree, missing meshes (each
// with the paths it looked for), a mesh that cannot be converted, a model MuJoCo refuses.
ImportReport ImportUrdf(const ImportOptions& options);

// Whether the file is a URDF: its root element is <robot> (an MJCF's is <mujoco>).
bool IsUrdf(const std::string& path);

}  // namespace poise::urdf
