#include "poise/control/preset.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "poise/control/preset_fields.h"
#include "poise/control/push_observer.h"

namespace poise::control {

namespace {

// The report's step 1 gains as printed in its Fig. 5.
ComWrenchGains ReportGains() {
  ComWrenchGains g;
  g.K_t = Eigen::Vector3d(80.0, 80.0, 10000.0);
  g.D_t = Eigen::Vector3d(5.0, 5.0, 400.0);
  g.K_r = Eigen::Vector3d::Constant(100.0);
  g.D_r = Eigen::Vector3d::Constant(1.0);
  return g;
}

}  // namespace

std::vector<Preset> BuiltinPresets() {
  std::vector<Preset> presets;

  Preset pinv;
  pinv.name = "report-pinv";
  pinv.description = "report: gains of Fig. 5, pseudo-inverse distribution (eq. 10)";
  pinv.wrench = ReportGains();
  pinv.distribution.method = Distribution::kPseudoInverse;
  presets.push_back(pinv);

  Preset rqp;
  rqp.name = "report-qp";
  rqp.description =
      "report: gains of Fig. 5, QP of eq. 11 with Q = 38 I, alpha = 85, mu = 0.1 and the "
      "constraints of Fig. 13 as printed (|f_x + f_y| <= mu f_z)";
  rqp.wrench = ReportGains();
  rqp.distribution.method = Distribution::kReportQp;
  rqp.distribution.Q = Vector6d::Constant(38.0);
  rqp.distribution.alpha = 85.0;
  rqp.distribution.fixed_mu = 0.1;
  presets.push_back(rqp);

  // The default: the cost of eq. 11 weighted for tracking (the wrench is delivered, not
  // shrunk by alpha), with each foot's contact wrench cone enforced. The gains are the ones
  // tuned on Dodo (models/dodo/dodo.yaml, chosen with poise push-limit and push-sweep); a
  // robot's are derived from them by its size (model_gains.h).
  Preset qp;
  qp.name = "qp";
  qp.description =
      "sole-constrained QP: each foot's contact wrench cone (friction pyramid with the "
      "model's mu x margin, CoP inside the sole x margin, yaw torsion), tracking weights "
      "(large Q, small alpha), joint torque limits, load-aware tangential split; torques by "
      "whole-body inverse dynamics with the feet held";
  qp.wrench.K_t = Eigen::Vector3d(100.0, 100.0, 3000.0);
  qp.wrench.D_t = Eigen::Vector3d(20.0, 20.0, 100.0);
  qp.wrench.K_r = Eigen::Vector3d::Constant(20.0);
  qp.wrench.D_r = Eigen::Vector3d::Constant(2.0);
  qp.capture_point = CapturePointParams{40.0, std::nullopt};
  qp.push_observer_gain = 100.0;
  qp.distribution.method = Distribution::kSoleQp;
  qp.distribution.Q = Vector6d::Constant(1000.0);
  qp.distribution.alpha = 0.01;
  qp.distribution.friction_margin = 0.8;
  qp.distribution.torque_limits = true;
  qp.distribution.creep_rows = true;
  qp.distribution.tangential_weight = 1.0;
  qp.distribution.acceleration_weight = 0.1;
  qp.torques.method = TorqueMapping::kInverseDynamics;
  qp.torques.joint_damping = 0.1;
  qp.torques.inverse_dynamics = InverseDynamicsGains{400.0, 40.0, 100.0, 20.0, 1.0};
  presets.push_back(qp);

  // qp with the hip strategy: the whole body may supply a moment about the COM when the
  // centre of pressure is at the polygon's edge (the pivot up to 2 cm beyond it)
  Preset hip = qp;
  hip.name = "qp-hip";
  hip.base = "qp";
  hip.description = "qp with the hip strategy: beyond the ankle strategy's reach the "
                    "centroidal moment pivot leaves the support polygon (hip_reach) and the "
                    "body pitches into the push (sagittal plane)";
  hip.capture_point->hip = HipStrategy{0.02, 0.35};
  presets.push_back(hip);

  // qp that steps: when the capture point leaves the support polygon, a foot steps where it
  // can be stopped (sim/step_planner.h)
  Preset step = qp;
  step.name = "qp-step";
  step.base = "qp";
  step.description = "qp that steps: when a push takes the capture point out of the support "
                     "polygon, the foot on its side (or the trailing one) unloads, swings and "
                     "lands where the capture point will be, up to two steps";
  step.stepping = SteppingParams{};
  presets.push_back(step);

  return presets;
}

const Preset& FindPresetIn(const std::vector<Preset>& presets, const std::string& name) {
  std::string known;
  for (const Preset& p : presets) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown preset '" + name + "' (known: " + known + ")");
}

Preset FindBuiltinPreset(const std::string& name) { return FindPresetIn(BuiltinPresets(), name); }

void ValidatePreset(const Preset& p) {
  // every field inside its range
  for (const PresetField& f : PresetFields()) {
    const std::optional<Eigen::VectorXd> v = f.get(p);
    if (!v) continue;  // an optional feature that is off
    const std::string problem = CheckFieldValue(f, *v);
    if (!problem.empty()) {
      throw std::invalid_argument("preset '" + p.name + "': " + f.name + problem);
    }
  }
  // what the methods need
  if (p.distribution.method != Distribution::kPseudoInverse && p.distribution.alpha <= 0) {
    // the QP's Hessian G^T Q G + alpha I is singular (rank 6 < 6m) without alpha
    throw std::invalid_argument("preset '" + p.name +
                                "': alpha must be > 0 for a QP distribution");
  }
  if (p.distribution.method == Distribution::kReportQp && !p.distribution.fixed_mu) {
    throw std::invalid_argument("preset '" + p.name + "': report-qp needs a fixed mu > 0");
  }
}

void ValidatePresetForTimestep(const Preset& preset, double timestep) {
  // the observer's discrete update r += K dt (f - r) overshoots for K dt > 1 and diverges
  // past 2: its gain must be slower than the tick
  const double k = preset.push_observer_gain.value_or(0.0);
  if (timestep > 0 && k * timestep > kMaxObserverGainSteps) {
    std::ostringstream msg;
    msg << "push_observer_gain " << k << " 1/s: at a " << timestep
        << " s timestep it must be at most " << kMaxObserverGainSteps / timestep
        << " 1/s (gain x timestep <= " << kMaxObserverGainSteps << "; the observer diverges past 2)";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace poise::control
