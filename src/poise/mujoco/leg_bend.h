#pragma once
// Standing keyframes with straight legs. Many published models stand with every leg joint at
// zero: the knee straight, at its stop. That pose is singular: no leg joint moves the sole up
// or down against the base (each moves it along a circle whose tangent is horizontal there),
// so the controller cannot raise or lower a hip, a stance leg cannot push harder, and a
// lifted foot cannot be raised (the Unitree G1 fell off one foot within 2 s of lifting the
// other, which rose 1 cm of its 3). Standing up from such a keyframe, poise first lowers the
// base with the feet held where they are until the legs are well away from the singularity
// (kMinLever): the stance the robot starts in, and the joint posture it returns to.

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace poise::mujoco {

// A leg is singular when the least singular value of its sole's Jacobian over its joints
// (angular rows x the leg's length, so both are metres per radian) is below kSingularLever x
// its length: a straight knee gives 0 (the Unitree G1, Robotis OP3 and PAL Talos keyframes),
// the shared robots that stand with bent knees 0.064 (Booster T1) to 0.15.
inline constexpr double kSingularLever = 0.02;
// A singular stance is bent until every leg's least singular value is kMinLever x its length:
// a typically bent stance (Dodo 0.11). With 0.05 the Unitree G1 (bent 7.5 mm) still fell
// off one foot 2.5 s after lifting the other; with 0.08 (22 mm) 4.5 s after; with 0.1
// (30 mm) it stands.
inline constexpr double kMinLever = 0.1;
// The deepest the base is lowered to bend the legs, as a share of the leg's length.
inline constexpr double kMaxBendDrop = 0.15;

// A foot for the bend: its body and its contact frame's origin in that body's frame.
struct BendFoot {
  int body = -1;
  Eigen::Vector3d p_BodySole = Eigen::Vector3d::Zero();
};

// What BendStraightLegs did.
struct LegBend {
  double lever = 0;          // the legs' least singular value at the keyframe (LeastLever), m/rad
  double lever_after = 0;    // and after the bend
  double drop = 0;           // how far the base came down, m (0: the legs were bent enough)
};

// The hinge joints on the path from `foot` up to base_body (not its own), foot first: each
// body's joints from its last to its first, then its parent's.
std::vector<int> LegHinges(const mjModel* m, int base_body, int foot);

// The least, over the feet, of the least singular value (m/rad) of the sole's Jacobian (its
// angular rows x leg_length) over the leg's hinge joints (those on the path from the foot up
// to base_body; of a leg with fewer than 6, its last) at d's kinematics (mj_kinematics and
// mj_comPos done).
double LeastLever(const mjModel* m, mjData* d, int base_body, const std::vector<BendFoot>& feet,
                  double leg_length);

// If the legs' least lever at qpos is below kSingularLever x leg_length, bends each singular
// leg a little out of its singularity and lowers the base (a free joint at qpos[0..6]) in
// steps of 1% of leg_length, each time moving the legs' hinge joints (Gauss-Newton, within
// their ranges) so that every sole keeps its position and orientation, until the lever is
// kMinLever x leg_length or the drop kMaxBendDrop x leg_length (or the soles can no longer
// be kept), and writes the result into *qpos. Uses d as scratch (its kinematics are left at
// *qpos).
LegBend BendStraightLegs(const mjModel* m, mjData* d, int base_body, const std::vector<BendFoot>& feet,
                         double leg_length, Eigen::VectorXd* qpos);

}  // namespace poise::mujoco
