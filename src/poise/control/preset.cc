#include "poise/control/preset.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace poise::control {

const char* ToString(Distribution d) {
  switch (d) {
    case Distribution::kPseudoInverse: return "pinv";
    case Distribution::kReportQp: return "report-qp";
    case Distribution::kSoleQp: return "sole-qp";
  }
  return "?";
}

const char* ToString(TorqueMapping t) {
  switch (t) {
    case TorqueMapping::kJacobianTranspose: return "jacobian-transpose";
    case TorqueMapping::kInverseDynamics: return "inverse-dynamics";
  }
  return "?";
}

namespace {

// The report's step 1 gains as printed in its Fig. 5.
Preset ReportGains() {
  Preset p;
  p.K_t = Eigen::Vector3d(80.0, 80.0, 10000.0);
  p.D_t = Eigen::Vector3d(5.0, 5.0, 400.0);
  p.K_r = Eigen::Vector3d::Constant(100.0);
  p.D_r = Eigen::Vector3d::Constant(1.0);
  return p;
}

}  // namespace

std::vector<Preset> BuiltinPresets() {
  std::vector<Preset> presets;

  Preset pinv = ReportGains();
  pinv.name = "report-pinv";
  pinv.description = "report: gains of Fig. 5, pseudo-inverse distribution (eq. 10)";
  pinv.distribution = Distribution::kPseudoInverse;
  presets.push_back(pinv);

  Preset rqp = ReportGains();
  rqp.name = "report-qp";
  rqp.description =
      "report: gains of Fig. 5, QP of eq. 11 with Q = 38 I, alpha = 85, mu = 0.1 and the "
      "constraints of Fig. 13 as printed (|f_x + f_y| <= mu f_z)";
  rqp.distribution = Distribution::kReportQp;
  rqp.Q = Vector6d::Constant(38.0);
  rqp.alpha = 85.0;
  rqp.mu = 0.1;
  presets.push_back(rqp);

  // The default: the cost of eq. 11 weighted for tracking (the wrench is delivered, not
  // shrunk by alpha), with each foot's friction pyramid and centre of pressure enforced.
  // Its gains are robot-specific; these are placeholders a robot config overrides.
  Preset qp;
  qp.name = "qp";
  qp.description =
      "sole-constrained QP: each foot's contact wrench cone (friction pyramid with the "
      "model's mu x margin, CoP inside the sole x margin, yaw torsion), tracking weights "
      "(large Q, small alpha), joint torque limits, load-aware tangential split; torques by "
      "whole-body inverse dynamics with the feet held";
  qp.distribution = Distribution::kSoleQp;
  qp.K_t = Eigen::Vector3d(300.0, 300.0, 3000.0);
  qp.D_t = Eigen::Vector3d(30.0, 30.0, 100.0);
  qp.K_r = Eigen::Vector3d::Constant(60.0);
  qp.D_r = Eigen::Vector3d::Constant(3.0);
  qp.Q = Vector6d::Constant(1000.0);
  qp.alpha = 0.01;
  qp.mu = 0;
  qp.friction_margin = 0.8;
  qp.joint_damping = 0.1;
  qp.torque_mapping = TorqueMapping::kInverseDynamics;
  qp.torque_limits = true;
  qp.tangential_weight = 1.0;
  qp.foot_hold_kp = 400.0;
  qp.foot_hold_kd = 40.0;
  qp.posture_kp = 100.0;
  qp.posture_kd = 20.0;
  presets.push_back(qp);

  // qp with the hip strategy: the whole body may supply a moment about the COM when the
  // centre of pressure is at the polygon's edge (the pivot up to 2 cm beyond it)
  Preset hip = qp;
  hip.name = "qp-hip";
  hip.base = "qp";
  hip.description = "qp with the hip strategy: beyond the ankle strategy's reach the "
                    "centroidal moment pivot leaves the support polygon (hip_reach) and the "
                    "body pitches into the push (sagittal plane)";
  hip.hip_reach = 0.02;
  presets.push_back(hip);

  return presets;
}

Preset FindBuiltinPreset(const std::string& name) {
  std::ostringstream known;
  for (const Preset& p : BuiltinPresets()) {
    if (p.name == name) return p;
    known << (known.tellp() > 0 ? ", " : "") << p.name;
  }
  throw std::invalid_argument("unknown preset '" + name + "' (known: " + known.str() + ")");
}

namespace {

void CheckNonNegative(const std::string& preset, const char* field, double value) {
  if (!std::isfinite(value) || value < 0) {
    std::ostringstream msg;
    msg << "preset '" << preset << "': " << field << " = " << value
        << " must be finite and >= 0";
    throw std::invalid_argument(msg.str());
  }
}

template <typename Vec>
void CheckNonNegative(const std::string& preset, const char* field, const Vec& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i)) || v(i) < 0) {
      std::ostringstream msg;
      msg << "preset '" << preset << "': " << field << "[" << i << "] = " << v(i)
          << " must be finite and >= 0";
      throw std::invalid_argument(msg.str());
    }
  }
}

}  // namespace

void ValidatePreset(const Preset& p) {
  CheckNonNegative(p.name, "K_t", p.K_t);
  CheckNonNegative(p.name, "D_t", p.D_t);
  CheckNonNegative(p.name, "K_r", p.K_r);
  CheckNonNegative(p.name, "D_r", p.D_r);
  CheckNonNegative(p.name, "Q", p.Q);
  CheckNonNegative(p.name, "alpha", p.alpha);
  CheckNonNegative(p.name, "tangential_weight", p.tangential_weight);
  CheckNonNegative(p.name, "qp_max_iterations", static_cast<double>(p.qp_max_iterations));
  CheckNonNegative(p.name, "mu", p.mu);
  CheckNonNegative(p.name, "joint_damping", p.joint_damping);
  CheckNonNegative(p.name, "dcm_gain", p.dcm_gain);
  CheckNonNegative(p.name, "push_observer_gain", p.push_observer_gain);
  CheckNonNegative(p.name, "hip_reach", p.hip_reach);
  CheckNonNegative(p.name, "hip_max_tilt", p.hip_max_tilt);
  if (p.hip_reach > 0 && !(p.hip_max_tilt > 0)) {
    throw std::invalid_argument("preset '" + p.name + "': hip_reach needs hip_max_tilt > 0");
  }
  CheckNonNegative(p.name, "foot_hold_kp", p.foot_hold_kp);
  CheckNonNegative(p.name, "foot_hold_kd", p.foot_hold_kd);
  CheckNonNegative(p.name, "posture_kp", p.posture_kp);
  CheckNonNegative(p.name, "posture_kd", p.posture_kd);
  if (!std::isfinite(p.friction_margin) || p.friction_margin <= 0 || p.friction_margin > 1) {
    throw std::invalid_argument("preset '" + p.name +
                                "': friction_margin must be in (0, 1], got " +
                                std::to_string(p.friction_margin));
  }
  if (!std::isfinite(p.sole_margin) || p.sole_margin <= 0 || p.sole_margin > 1) {
    throw std::invalid_argument("preset '" + p.name + "': sole_margin must be in (0, 1], got " +
                                std::to_string(p.sole_margin));
  }
  if (p.distribution != Distribution::kPseudoInverse && p.alpha <= 0) {
    // the QP's Hessian G^T Q G + alpha I is singular (rank 6 < 6m) without alpha
    throw std::invalid_argument("preset '" + p.name +
                                "': alpha must be > 0 for a QP distribution");
  }
  if (p.distribution == Distribution::kReportQp && p.mu <= 0) {
    throw std::invalid_argument("preset '" + p.name + "': report-qp needs a fixed mu > 0");
  }
}

}  // namespace poise::control
