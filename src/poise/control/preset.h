#pragma once
// Controller presets: a named set of gains, weights and a wrench distribution method.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/math/types.h"

namespace poise::control {

// How step 2 distributes the desired COM wrench over the contacts.
enum class Distribution {
  kPseudoInverse,  // F_c = G^+ F_COM   (report eq. 10)
  kReportQp,       // report eq. 11 with the constraint matrix exactly as in its Fig. 13
  kSoleQp,         // eq. 11 with a per-contact friction pyramid and the CoP inside each sole
};
const char* ToString(Distribution d);

// How step 3 turns the planned contact wrenches into joint torques.
enum class TorqueMapping {
  kJacobianTranspose,  // tau = -sum_i J_i^T F_i with COM-relative Jacobians (report eq. 14)
  kInverseDynamics,    // whole-body inverse dynamics with held feet (inverse_dynamics.h)
};
const char* ToString(TorqueMapping t);

struct Preset {
  std::string name;
  std::string description;
  // a preset built on another (qp-hip on qp): a robot config's overrides of the base apply
  // to it too, before its own ("" = none)
  std::string base;
  Distribution distribution = Distribution::kSoleQp;
  // step 1 gains, diagonal, on world axes (report eq. 3-5)
  Eigen::Vector3d K_t = Eigen::Vector3d::Zero();  // N/m
  Eigen::Vector3d D_t = Eigen::Vector3d::Zero();  // N s/m
  Eigen::Vector3d K_r = Eigen::Vector3d::Zero();  // N m (per unit of quaternion error)
  Eigen::Vector3d D_r = Eigen::Vector3d::Zero();  // N m s/rad
  // step 2 weights (report eq. 11): Q diagonal on the wrench error, alpha on |F_c|^2
  Vector6d Q = Vector6d::Ones();
  double alpha = 0;
  // the QP solver's limit on active-set changes per solve (0 = the solver's default); a
  // solve that reaches it keeps the last tick's wrenches and reports solver-failed
  int qp_max_iterations = 0;
  // sole-qp: weight of each foot's tangential force over its normal force of the last tick,
  // w |f_t|^2 / f_z (1/N): the free split of the horizontal force between the feet goes to
  // the loaded one instead of sliding the light one (0 = the plain alpha regulariser)
  double tangential_weight = 0;
  // QP distributions with inverse dynamics: keep every planned joint torque inside its
  // actuator's range (rows of the QP), rather than clamping downstream
  bool torque_limits = false;
  // friction: a fixed coefficient (the report's mu = 0.1), or, when mu = 0, the model's
  // coefficient times friction_margin
  double mu = 0;
  double friction_margin = 0.8;
  // share of each sole's half length and half width the centre of pressure may use
  // (sole-qp only), so planned wrenches stay clear of the edge the foot would tip about
  double sole_margin = 0.9;
  // capture-point feedback gain k, 1/s (0 = the report's PD of eq. 3 for the horizontal
  // force; > 0 = CapturePointLaw, which then replaces K_t and D_t along x and y)
  double dcm_gain = 0;
  // hip strategy (with dcm_gain > 0): how far beyond the clamped centre of pressure the
  // centroidal moment pivot may go along the base's heading, m (0 = off, the ankle strategy
  // alone). The horizontal
  // force then follows the unclamped pivot, and the moment that difference needs about the
  // COM is asked of the whole body (it pitches into the push); the reach shrinks
  // linearly to zero as the base turns hip_max_tilt (rad) away from its target
  double hip_reach = 0;
  double hip_max_tilt = 0.35;
  // bandwidth of the push observer (push_observer.h), 1/s: the capture-point law moves its
  // centre of pressure to meet the estimated external force (0 = no observer)
  double push_observer_gain = 0;
  // joint velocity damping added to the step 3 torques, N m s/rad (0 = none, as the report)
  double joint_damping = 0;
  // step 3
  TorqueMapping torque_mapping = TorqueMapping::kJacobianTranspose;
  // inverse dynamics only: the hold on each active foot's pose, as acceleration gains
  // (1/s^2, 1/s), and the joint posture reference in the null space of the contacts
  double foot_hold_kp = 0;
  double foot_hold_kd = 0;
  double posture_kp = 0;
  double posture_kd = 0;
};

// The presets poise ships: report-pinv, report-qp (both the report's values as printed),
// qp (the default), and qp-hip (qp with the hip strategy).
std::vector<Preset> BuiltinPresets();
// The built-in preset of that name; throws std::invalid_argument listing the known names.
Preset FindBuiltinPreset(const std::string& name);
inline constexpr const char* kDefaultPreset = "qp";

// Throws std::invalid_argument naming the preset and the field when a gain or weight is
// negative or not finite, or the method's required weights are missing.
void ValidatePreset(const Preset& preset);

}  // namespace poise::control
