#pragma once
// What a picture of the balance shows, computed from a runner's last step: the whole-body
// COM and its ground projection, the support polygon, each foot's planned and measured
// contact force and centre of pressure, and the capture point. The viewer draws it; this
// is where the numbers come from (world frame W, SI units).

#include <vector>

#include <Eigen/Core>

#include "poise/sim/runner.h"

namespace poise::sim {

struct FootPicture {
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();        // contact frame origin (sole centre)
  Eigen::Vector3d f_planned_W = Eigen::Vector3d::Zero(); // the controller's plan, N
  Eigen::Vector3d f_measured_W = Eigen::Vector3d::Zero();// MuJoCo's contact force, N
  bool in_contact = false;                               // MuJoCo reports contact points
  // centre of pressure of the measured wrench, on the sole plane; valid when in_contact
  // and the measured normal force exceeds kMinCopForce
  bool has_cop = false;
  Eigen::Vector3d p_WCop = Eigen::Vector3d::Zero();
};

struct BalancePicture {
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();      // the simulated whole-body COM
  Eigen::Vector3d p_WComGround = Eigen::Vector3d::Zero();// its projection on the ground
  double ground_z = 0;       // mean height of the soles in contact (or of all soles), m
  Eigen::Vector3d com_error = Eigen::Vector3d::Zero();   // controller's COM target - COM
                                                         // (0 before it balances)
  // support polygon: convex hull of the sole corners of the feet in contact, CCW, at
  // ground_z; empty when no foot touches
  std::vector<Eigen::Vector2d> support_polygon;
  std::vector<FootPicture> feet;                         // (m) in the robot's contact order
  // capture point xi = x + v / w, w = sqrt(g / z), on the ground; only for presets whose
  // controller feeds it back (a preset with the capture-point law)
  bool has_capture_point = false;
  Eigen::Vector3d p_WCapture = Eigen::Vector3d::Zero();
  // the centre of pressure the capture-point law commanded (same condition)
  Eigen::Vector3d p_WCopCommand = Eigen::Vector3d::Zero();
};

// Below this measured normal force (N) a foot's centre of pressure is not shown: it is
// ill-conditioned (a ratio of two small numbers).
inline constexpr double kMinCopForce = 0.5;

// Fills the picture from the runner's state after its last Step() (or Reset()).
BalancePicture DescribeBalance(const Runner& runner);

// xi = p + v / w with w = sqrt(g / height); height is clamped to >= 0.05 m, below which
// the pendulum model means nothing (as in the capture-point law).
Eigen::Vector2d CapturePoint(const Eigen::Vector2d& p_xy, const Eigen::Vector2d& v_xy,
                             double height, double gravity);

}  // namespace poise::sim
