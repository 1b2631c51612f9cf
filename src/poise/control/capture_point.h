#pragma once
// Capture-point (DCM) feedback for the horizontal COM force, with the centre of pressure it
// implies kept inside the support polygon. Not in the report: an option of the qp preset.
//
// With the linear inverted pendulum x'' = w^2 (x - p), w = sqrt(g / z), the capture point
// xi = x + x'/w diverges from the centre of pressure p as xi' = w (xi - p). Commanding
//     p_cmd = xi_d + (1 + k / w) (xi - xi_d),     xi_d = the COM target (at rest)
// makes xi converge to xi_d at rate k; p_cmd is clamped into the support polygon (the
// active soles, shrunk by the preset's sole margin; while a contact schedule limits a foot's
// load below the weight and that limit is not falling, the centres of pressure it allows,
// math::LoadSharedPolygon: a foot landing from a step takes the centre of pressure with it
// as its load ramps up; a foot being unloaded is left out at once),
// which is the best the feet can do when it lies outside -- the ankle strategy of
// docs/push_bounds.md. The horizontal ground force is then f_xy = m w^2 (x - p).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "poise/control/robot_state.h"
#include "poise/control/wrench_law.h"
#include "poise/math/support_polygon.h"

namespace poise::control {

// The hip strategy: beyond the clamped centre of pressure the centroidal moment pivot may go
// up to `reach` further along the base's heading, less as the base turns from its target.
struct HipStrategy {
  double reach = 0.02;     // m
  double max_tilt = 0.35;  // rad: the base's rotation from its target at which no reach is left
};

// The capture-point law's parameters.
struct CapturePointParams {
  double gain = 40.0;               // k, 1/s: the capture point's convergence rate
  std::optional<HipStrategy> hip;   // none: the ankle strategy alone
};

class CapturePointLaw {
 public:
  // Sizes the polygon buffers for the robot's contacts.
  explicit CapturePointLaw(const RobotInfo& info);

  // The horizontal ground force (x, y) on the robot, N; *cop receives the clamped centre
  // of pressure. external: an estimate of the other horizontal force on the robot (a push),
  // N, met by moving the centre of pressure by external / (m w^2) before the clamp. With no
  // active contact, returns zero. Allocates nothing.
  // sole_margin: the share of each sole's half sizes the polygon uses.
  // With the hip strategy (params.hip), the force follows the centroidal moment
  // pivot instead, up to hip_reach beyond the clamped centre of pressure p along the base's
  // heading (the sagittal plane), and *hip_moment
  // (when given) receives the moment about the COM this needs from the ground reaction at p,
  //     m_xy = m g e_z x (cmp - p)  (the x, y parts of (p - cmp) x (f_xy, m g));
  // zero otherwise.
  // Forgets the load limits seen so far (a new run).
  void Reset();

  Eigen::Vector2d HorizontalForce(const RobotInfo& info, const CapturePointParams& params,
                                  double sole_margin, const BalanceTargets& targets, const RobotState& state,
                                  const Eigen::Vector2d& external, Eigen::Vector2d* cop,
                                  Eigen::Vector2d* hip_moment = nullptr);

 private:
  // below this COM height (m) the pendulum model is meaningless; it bounds w
  static constexpr double kMinComHeight = 0.05;
  std::vector<Eigen::Vector2d> corners_;
  std::vector<double> shares_;  // each active sole's load limit / weight
  std::vector<double> previous_share_;  // each contact's share at the last call (inf: none)
  std::vector<Eigen::Vector2d> hull_;
  math::LoadSharedPolygon shared_;
};

}  // namespace poise::control
