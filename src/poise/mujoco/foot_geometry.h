#pragma once
// Sole geometry from a foot's collision geoms: the contact frame and the sole rectangle
// poise uses when a robot config names a foot body instead of a site, or leaves out the
// sole size.

#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace poise::mujoco {

struct SoleGeometry {
  Eigen::Vector3d p_FC = Eigen::Vector3d::Zero();       // contact frame origin in the foot frame
  Eigen::Matrix3d R_FC = Eigen::Matrix3d::Identity();   // contact frame axes in the foot frame
  double length = 0;  // sole size along the contact frame's x axis, m
  double width = 0;   // along its y axis, m
  int points = 0;     // support points the rectangle spans
  double lowest_z = 0;   // height in W of the lowest support point at d, m
  double tilt_deg = 0;   // angle of the sole normal from W's z at d
};

// The collision geoms of the foot body's subtree (contype or conaffinity set) give support
// points at d (boxes: corners; spheres, capsules: their lowest points; cylinders: rim
// points; meshes: vertices). The sole normal is the axis of the reference frame nearest
// to W's z at d, where the reference is the lowest geom's frame if it is a box and the
// foot body's frame otherwise. The support points within 2 mm (or 2% of the foot's extent,
// if more) of the lowest along that normal form the sole; its bounding rectangle, with x
// the axis nearest to heading (a horizontal unit vector in W, BaseHeading), gives the frame (origin at the
// rectangle's centre, on the sole plane) and the size. d must have current kinematics.
// Returns points = 0 when the foot has no collision geometry.
SoleGeometry DeriveSole(const mjModel* m, const mjData* d, int foot_body,
                        const Eigen::Vector3d& heading);

// The sole rectangle centred on a given frame (a site at the sole centre, z the normal):
// twice the smaller of the support points' extents on either side of the origin, so the
// rectangle lies inside the sole.
SoleGeometry SoleAroundFrame(const mjModel* m, const mjData* d, int foot_body,
                             const Eigen::Vector3d& p_WC, const Eigen::Matrix3d& R_WC);

// The names of the collision geoms in the foot body's subtree ('#id' when unnamed), in
// model order, as one quoted, comma-separated list; only those of type geom_type (an
// mjtGeom) when it is not -1, and only those that can touch the floor (TouchesFloor) when
// floor_only. Empty when there are none.
std::string FootCollisionGeoms(const mjModel* m, int foot_body, int geom_type = -1,
                               bool floor_only = false);

// The joints between the foot body and the collision geoms of its subtree (those of the
// bodies below it that move against it), by name in model order, as one quoted,
// comma-separated list. Empty when every collision geom of the subtree is fixed to the foot
// body, as a contact frame on it needs.
std::string JointsBelowFoot(const mjModel* m, int foot_body);

// Whether geom g collides: contype or conaffinity set, or named in an explicit <pair>.
bool IsCollisionGeom(const mjModel* m, int g);
// Its sliding friction coefficient: the largest of the <pair>s naming it, if any, else the
// geom's own.
double GeomFriction(const mjModel* m, int g);

// The robot's forward direction on the ground at d: the base body's x axis projected onto
// the horizontal plane (a base frame that is not z-up, such as y-up, still has x forward
// in the common conventions); when that axis is (nearly) vertical, its y axis turned by -90
// degrees about W's z. A unit vector in W with zero z.
Eigen::Vector3d BaseHeading(const mjData* d, int base_body);

// The height in W of the lowest point of the robot's collision geoms (those of bodies
// other than the world), at d.
double LowestCollisionPoint(const mjModel* m, const mjData* d);

}  // namespace poise::mujoco
