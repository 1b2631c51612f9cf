#include "poise/control/model_gains.h"

#include <cmath>
#include <stdexcept>

namespace poise::control {

namespace {

// Dodo at keyframe stand (models/dodo/dodo.xml), as `poise robot check` prints them.
constexpr double kDodoMass = 4.02;               // kg (models/dodo/README.md)
constexpr double kDodoComHeight = 0.378046;      // m above the soles
constexpr double kDodoRotationalInertia = 0.127759;  // kg m^2
constexpr double kDodoLegInertia = 0.0277936;    // kg m^2

}  // namespace

double ModelScale::NaturalFrequency() const { return std::sqrt(gravity / com_height); }

ModelScale DodoScale() {
  // measured on models/dodo/dodo.xml at keyframe stand (poise robot check)
  ModelScale s;
  s.mass = kDodoMass;
  s.com_height = kDodoComHeight;
  s.gravity = 9.81;
  s.rotational_inertia = kDodoRotationalInertia;
  s.leg_inertia = kDodoLegInertia;
  return s;
}

Preset DodoTunedGains() {
  Preset p = FindBuiltinPreset(kDefaultPreset);
  p.K_t = Eigen::Vector3d(100.0, 100.0, 3000.0);
  p.D_t = Eigen::Vector3d(20.0, 20.0, 100.0);
  p.K_r = Eigen::Vector3d::Constant(20.0);
  p.D_r = Eigen::Vector3d::Constant(2.0);
  p.joint_damping = 0.1;
  p.dcm_gain = 40.0;
  p.push_observer_gain = 100.0;
  p.foot_hold_kp = 400.0;
  p.foot_hold_kd = 40.0;
  p.posture_kp = 100.0;
  p.posture_kd = 20.0;
  return p;
}

const std::vector<std::string>& DerivedGainFields() {
  static const std::vector<std::string> fields = {
      "K_t", "D_t", "K_r", "D_r", "dcm_gain", "push_observer_gain", "joint_damping",
      "foot_hold_kp", "foot_hold_kd", "posture_kp", "posture_kd"};
  return fields;
}

double RoundToThreeDigits(double x) {
  if (x == 0 || !std::isfinite(x)) return x;
  const int e = static_cast<int>(std::floor(std::log10(std::abs(x)))) - 2;
  // divide by an exact power of ten so that e.g. 0.1 comes back as the double nearest 0.1
  if (e >= 0) {
    const double s = std::pow(10.0, e);
    return std::round(x / s) * s;
  }
  const double s = std::pow(10.0, -e);
  return std::round(x * s) / s;
}

namespace {

void CheckPositive(const char* what, double v) {
  if (!std::isfinite(v) || v <= 0) {
    throw std::invalid_argument(std::string("derived gains: ") + what +
                                " must be finite and > 0, got " + std::to_string(v));
  }
}

}  // namespace

Preset DeriveGains(const ModelScale& s, Preset p) {
  CheckPositive("mass", s.mass);
  CheckPositive("COM height", s.com_height);
  CheckPositive("gravity", s.gravity);
  CheckPositive("rotational inertia", s.rotational_inertia);
  CheckPositive("leg inertia", s.leg_inertia);
  const ModelScale dodo = DodoScale();
  const Preset tuned = DodoTunedGains();
  // ratios to Dodo: mass, rotational inertia, leg inertia, natural frequency
  const double rm = s.mass / dodo.mass;
  const double rI = s.rotational_inertia / dodo.rotational_inertia;
  const double rL = s.leg_inertia / dodo.leg_inertia;
  const double rw = s.NaturalFrequency() / dodo.NaturalFrequency();
  const auto scaled = [](const Eigen::Vector3d& v, double f) {
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) out(i) = RoundToThreeDigits(v(i) * f);
    return out;
  };
  // K ~ m w^2, D ~ m w (translation); the same with I for rotation
  p.K_t = scaled(tuned.K_t, rm * rw * rw);
  p.D_t = scaled(tuned.D_t, rm * rw);
  p.K_r = scaled(tuned.K_r, rI * rw * rw);
  p.D_r = scaled(tuned.D_r, rI * rw);
  // rates ~ w; acceleration gains ~ w^2 (stiffness) and w (damping)
  p.dcm_gain = RoundToThreeDigits(tuned.dcm_gain * rw);
  p.push_observer_gain = RoundToThreeDigits(tuned.push_observer_gain * rw);
  p.foot_hold_kp = RoundToThreeDigits(tuned.foot_hold_kp * rw * rw);
  p.foot_hold_kd = RoundToThreeDigits(tuned.foot_hold_kd * rw);
  p.posture_kp = RoundToThreeDigits(tuned.posture_kp * rw * rw);
  p.posture_kd = RoundToThreeDigits(tuned.posture_kd * rw);
  // joint damping torque per velocity ~ L w
  p.joint_damping = RoundToThreeDigits(tuned.joint_damping * rL * rw);
  return p;
}

void CopyGainFields(const Preset& from, const std::vector<std::string>& fields, Preset* to) {
  for (const std::string& f : fields) {
    if (f == "K_t") to->K_t = from.K_t;
    else if (f == "D_t") to->D_t = from.D_t;
    else if (f == "K_r") to->K_r = from.K_r;
    else if (f == "D_r") to->D_r = from.D_r;
    else if (f == "dcm_gain") to->dcm_gain = from.dcm_gain;
    else if (f == "push_observer_gain") to->push_observer_gain = from.push_observer_gain;
    else if (f == "joint_damping") to->joint_damping = from.joint_damping;
    else if (f == "foot_hold_kp") to->foot_hold_kp = from.foot_hold_kp;
    else if (f == "foot_hold_kd") to->foot_hold_kd = from.foot_hold_kd;
    else if (f == "posture_kp") to->posture_kp = from.posture_kp;
    else if (f == "posture_kd") to->posture_kd = from.posture_kd;
    else throw std::invalid_argument("not a derived gain field: '" + f + "'");
  }
}

}  // namespace poise::control
