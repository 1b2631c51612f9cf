#pragma once
// What a picture of the balance shows, computed from a runner's last step: the whole-body
// COM and its ground projection, the support polygon, each foot's planned and measured
// contact force and centre of pressure, the capture point, and with a stepping preset what
// the stepper plans. The viewer draws it; this is where the numbers come from (world frame
// W, SI units).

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

// A sole lying on the ground: its contact point, heading and (shrunk) half sizes.
struct SolePicture {
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();  // contact frame origin, z = ground_z
  double yaw = 0;                                  // rad, its forward axis from +x of W
  double half_length = 0, half_width = 0;          // m (RobotInfo's sole)
};

// What the stepper (sim/step_planner.h) plans and has done; all empty, and stepping false,
// for a preset that does not step.
struct StepPicture {
  bool stepping = false;  // the preset steps
  // a foot in the air: which (index into BalancePicture::feet, else -1), when it lands (s of
  // simulated time), where (its sole at the planned target, on the ground), and its
  // reference from lift-off to the target, (kSwingPathPoints) points evenly spaced in time
  bool in_air = false;
  int swing_foot = -1;
  double touchdown = 0;
  SolePicture target;
  std::vector<Eigen::Vector3d> path;
  // where that step may land, the step reach (m) around the stance sole's contact point
  // (on the ground); 0 while no foot is in the air
  Eigen::Vector3d p_WReachCentre = Eigen::Vector3d::Zero();
  double reach = 0;
  // the steps taken since the reset: how many (the one under way too), the landed soles
  // (their feet's heading now: a landing is not recorded with one) and the last landed
  // step's length from its start (m, 0 before the first landing)
  int steps = 0;
  std::vector<SolePicture> footprints;
  double last_length = 0;
};

// The swing path's number of points: a 0.25 s swing sampled every 17 ms, smooth to the eye.
inline constexpr int kSwingPathPoints = 16;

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
  StepPicture step;  // for presets that step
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
