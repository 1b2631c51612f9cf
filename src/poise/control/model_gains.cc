#include "poise/control/model_gains.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "poise/control/preset_fields.h"
#include "poise/control/push_observer.h"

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

Preset DodoTunedGains() { return FindBuiltinPreset(kDefaultPreset); }

const std::vector<std::string>& DerivedGainFields() {
  static const std::vector<std::string> fields = [] {
    std::vector<std::string> names;
    for (const PresetField& f : PresetFields()) {
      if (f.scaling != GainScaling::kNone) names.push_back(f.name);
    }
    return names;
  }();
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
  // Dodo's stepping values are qp-step's (the qp preset does not step)
  Preset tuned = DodoTunedGains();
  tuned.stepping = FindBuiltinPreset("qp-step").stepping;
  // ratios to Dodo: mass, COM height, rotational inertia, leg inertia, natural frequency
  const double rm = s.mass / dodo.mass;
  const double rh = s.com_height / dodo.com_height;
  const double rI = s.rotational_inertia / dodo.rotational_inertia;
  const double rL = s.leg_inertia / dodo.leg_inertia;
  const double rw = s.NaturalFrequency() / dodo.NaturalFrequency();
  // K ~ m w^2, D ~ m w (translation); the same with I for rotation; rates ~ w;
  // acceleration gains ~ w^2 (stiffness) and w (damping); joint damping ~ L w; the
  // stepping times ~ 1/w (a pendulum's fall time), its height ~ h (the legs' length)
  const auto scale = [&](GainScaling kind, double x) {
    switch (kind) {
      case GainScaling::kMassStiffness: return x * (rm * rw * rw);
      case GainScaling::kMassDamping: return x * (rm * rw);
      case GainScaling::kInertiaStiffness: return x * (rI * rw * rw);
      case GainScaling::kInertiaDamping: return x * (rI * rw);
      case GainScaling::kRate: return x * rw;
      case GainScaling::kRateSquared: return x * rw * rw;
      case GainScaling::kLegDamping: return x * rL * rw;
      case GainScaling::kInertiaSquared: return x * rI * rI;
      case GainScaling::kTime: return x / rw;
      case GainScaling::kLength: return x * rh;
      case GainScaling::kNone: break;
    }
    return x;
  };
  for (const PresetField& f : PresetFields()) {
    if (f.scaling == GainScaling::kNone) continue;
    // a feature the preset has off stays off (qp does not step)
    if (!f.get(p)) continue;
    std::optional<Eigen::VectorXd> v = f.get(tuned);
    if (v) {
      for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = RoundToThreeDigits(scale(f.scaling, (*v)(i)));
    }
    f.set(v, &p);
  }
  if (s.timestep > 0 && p.push_observer_gain) {
    p.push_observer_gain =
        std::min(*p.push_observer_gain, RoundToThreeDigits(0.5 * kMaxObserverGainSteps / s.timestep));
  }
  return p;
}

void CopyGainFields(const Preset& from, const std::vector<std::string>& fields, Preset* to) {
  for (const std::string& name : fields) {
    const PresetField* f = FindPresetField(name);
    if (f == nullptr || f->scaling == GainScaling::kNone) {
      throw std::invalid_argument("not a derived gain field: '" + name + "'");
    }
    f->set(f->get(from), to);
  }
}

}  // namespace poise::control
