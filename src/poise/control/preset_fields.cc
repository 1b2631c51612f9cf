#include "poise/control/preset_fields.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace poise::control {

namespace {

using Value = std::optional<Eigen::VectorXd>;

// No count (solver iterations) is meaningfully larger.
constexpr double kLargestCount = 100000;

Eigen::VectorXd One(double x) {
  Eigen::VectorXd v(1);
  v(0) = x;
  return v;
}

// The row's common part.
PresetField Row(std::string name, std::string unit, std::string component, std::string help,
                FieldType type, FieldRange range, GainScaling scaling) {
  PresetField f;
  f.name = std::move(name);
  f.unit = std::move(unit);
  f.component = std::move(component);
  f.help = std::move(help);
  f.type = type;
  f.range = range;
  f.scaling = scaling;
  return f;
}

// access(preset) -> double& (a generic lambda, so it serves a const preset too)
template <typename Access>
PresetField Real(std::string name, std::string unit, std::string component, std::string help,
                 FieldRange range, GainScaling scaling, Access access) {
  PresetField f = Row(std::move(name), std::move(unit), std::move(component), std::move(help),
                      FieldType::kNumber, range, scaling);
  f.get = [access](const Preset& p) -> Value { return One(access(p)); };
  f.set = [access](const Value& v, Preset* p) { access(*p) = (*v)(0); };
  return f;
}

// access(preset) -> std::optional<double>&
template <typename Access>
PresetField OptionalReal(std::string name, std::string unit, std::string component,
                         std::string help, FieldRange range, GainScaling scaling, Access access) {
  PresetField f = Row(std::move(name), std::move(unit), std::move(component), std::move(help),
                      FieldType::kNumber, range, scaling);
  f.optional = true;
  f.get = [access](const Preset& p) -> Value {
    const std::optional<double>& x = access(p);
    return x ? Value(One(*x)) : std::nullopt;
  };
  f.set = [access](const Value& v, Preset* p) {
    access(*p) = v ? std::optional<double>((*v)(0)) : std::nullopt;
  };
  return f;
}

// access(preset) -> Eigen::Matrix<double, n, 1>&
template <int n, typename Access>
PresetField Vector(std::string name, std::string unit, std::string component, std::string help,
                   GainScaling scaling, Access access) {
  PresetField f =
      Row(std::move(name), std::move(unit), std::move(component), std::move(help),
          n == 3 ? FieldType::kVector3 : FieldType::kVector6, FieldRange::kNonNegative, scaling);
  f.get = [access](const Preset& p) -> Value { return Eigen::VectorXd(access(p)); };
  f.set = [access](const Value& v, Preset* p) { access(*p) = *v; };
  return f;
}

// access(preset) -> bool&
template <typename Access>
PresetField Flag(std::string name, std::string component, std::string help, Access access) {
  PresetField f = Row(std::move(name), "", std::move(component), std::move(help), FieldType::kFlag,
                      FieldRange::kNonNegative, GainScaling::kNone);
  f.get = [access](const Preset& p) -> Value { return One(access(p) ? 1.0 : 0.0); };
  f.set = [access](const Value& v, Preset* p) { access(*p) = (*v)(0) != 0; };
  return f;
}

// access(preset) -> Enum&, with the enum's names in its order
template <typename Enum, typename Access>
PresetField Choice(std::string name, std::string component, std::string help,
                   std::vector<std::string> choices, Access access) {
  PresetField f = Row(std::move(name), "", std::move(component), std::move(help),
                      FieldType::kChoice, FieldRange::kNonNegative, GainScaling::kNone);
  f.choices = std::move(choices);
  f.get = [access](const Preset& p) -> Value { return One(static_cast<int>(access(p))); };
  f.set = [access](const Value& v, Preset* p) {
    access(*p) = static_cast<Enum>(static_cast<int>((*v)(0)));
  };
  return f;
}

// The capture-point law's fields: its gain switches the law on and off; the hip strategy
// lives inside it.
PresetField CapturePointGain() {
  PresetField f = Row("dcm_gain", "1/s", "capture point",
                      "capture-point feedback rate k; off: the report's PD (eq. 3) along x, y",
                      FieldType::kNumber, FieldRange::kPositive, GainScaling::kRate);
  f.optional = true;
  f.get = [](const Preset& p) -> Value {
    return p.capture_point ? Value(One(p.capture_point->gain)) : std::nullopt;
  };
  f.set = [](const Value& v, Preset* p) {
    if (!v) {
      p->capture_point.reset();
      return;
    }
    if (!p->capture_point) p->capture_point.emplace();
    p->capture_point->gain = (*v)(0);
  };
  return f;
}

PresetField HipReach() {
  PresetField f = Row("hip_reach", "m", "capture point",
                      "hip strategy: how far the pivot may go beyond the clamped CoP; off: "
                      "the ankle strategy alone",
                      FieldType::kNumber, FieldRange::kPositive, GainScaling::kNone);
  f.optional = true;
  f.get = [](const Preset& p) -> Value {
    return p.capture_point && p.capture_point->hip ? Value(One(p.capture_point->hip->reach))
                                                   : std::nullopt;
  };
  f.set = [](const Value& v, Preset* p) {
    if (!v) {
      if (p->capture_point) p->capture_point->hip.reset();
      return;
    }
    if (!p->capture_point) {
      throw std::invalid_argument("the hip strategy needs the capture-point law (dcm_gain)");
    }
    if (!p->capture_point->hip) p->capture_point->hip.emplace();
    p->capture_point->hip->reach = (*v)(0);
  };
  return f;
}

PresetField HipMaxTilt() {
  PresetField f = Row("hip_max_tilt", "rad", "capture point",
                      "hip strategy: the base's rotation from its target at which no reach "
                      "is left",
                      FieldType::kNumber, FieldRange::kPositive, GainScaling::kNone);
  f.get = [](const Preset& p) -> Value {
    return p.capture_point && p.capture_point->hip ? Value(One(p.capture_point->hip->max_tilt))
                                                   : std::nullopt;
  };
  f.set = [](const Value& v, Preset* p) {
    if (!p->capture_point || !p->capture_point->hip) {
      throw std::invalid_argument("the hip strategy is off in this preset (set hip_reach)");
    }
    p->capture_point->hip->max_tilt = (*v)(0);
  };
  return f;
}

PresetField MaxIterations() {
  PresetField f = Row("qp_max_iterations", "", "distribution",
                      "the QP's limit on active-set changes per solve; off: the solver's own",
                      FieldType::kCount, FieldRange::kPositive, GainScaling::kNone);
  f.optional = true;
  f.get = [](const Preset& p) -> Value {
    const std::optional<int>& n = p.distribution.max_iterations;
    return n ? Value(One(*n)) : std::nullopt;
  };
  f.set = [](const Value& v, Preset* p) {
    p->distribution.max_iterations =
        v ? std::optional<int>(static_cast<int>((*v)(0))) : std::nullopt;
  };
  return f;
}

// The stepping strategy's fields. swing_time switches it: off never steps, and a value on a
// preset that does not step turns stepping on with the other fields at Dodo's values
// (SteppingParams), as dcm_gain does for the capture-point law. The other fields need
// stepping on and say so: a step height alone does not make a preset step.
PresetField SwingTime() {
  PresetField f = Row("swing_time", "s", "stepping",
                      "time from lift-off to touchdown of a step across the whole reach "
                      "(shorter steps quicker, down to 0.75 of it); off: never step (a value "
                      "turns stepping on, the other stepping fields at their defaults)",
                      FieldType::kNumber, FieldRange::kPositive, GainScaling::kTime);
  f.optional = true;
  f.get = [](const Preset& p) -> Value {
    return p.stepping ? Value(One(p.stepping->swing_time)) : std::nullopt;
  };
  f.set = [](const Value& v, Preset* p) {
    if (!v) {
      p->stepping.reset();
      return;
    }
    if (!p->stepping) p->stepping.emplace();
    p->stepping->swing_time = (*v)(0);
  };
  return f;
}

// access(SteppingParams) -> double& or int&
template <typename Access>
PresetField SteppingField(std::string name, std::string unit, std::string help, FieldType type,
                          FieldRange range, GainScaling scaling, Access access) {
  PresetField f = Row(name, std::move(unit), "stepping", std::move(help), type, range, scaling);
  f.get = [access](const Preset& p) -> Value {
    return p.stepping ? Value(One(access(*p.stepping))) : std::nullopt;
  };
  f.set = [access, name](const Value& v, Preset* p) {
    // off where stepping is off already: nothing to set
    if (!v && !p->stepping) return;
    if (!v) {
      throw std::invalid_argument(name + " cannot be off (swing_time: off turns stepping off)");
    }
    if (!p->stepping) {
      throw std::invalid_argument("stepping is off in this preset (swing_time turns it on; "
                                  "qp-step steps)");
    }
    using T = std::remove_reference_t<decltype(access(*p->stepping))>;
    access(*p->stepping) = static_cast<T>((*v)(0));
  };
  return f;
}

std::vector<PresetField> MakeFields() {
  std::vector<PresetField> t;
  // step 1: the COM wrench law (report eq. 3-5)
  const std::string law = "wrench law";
  t.push_back(Vector<3>(
      "K_t", "N/m", law, "COM position stiffness (eq. 3), world axes", GainScaling::kMassStiffness,
      [](auto& p) -> auto& { return p.wrench.K_t; }));
  t.push_back(Vector<3>(
      "D_t", "N s/m", law, "COM velocity damping (eq. 3)", GainScaling::kMassDamping,
      [](auto& p) -> auto& { return p.wrench.D_t; }));
  t.push_back(Vector<3>(
      "K_r", "N m", law, "orientation spring per unit of quaternion error (eq. 4)",
      GainScaling::kInertiaStiffness, [](auto& p) -> auto& { return p.wrench.K_r; }));
  t.push_back(Vector<3>(
      "D_r", "N m s/rad", law, "angular velocity damping (eq. 5)", GainScaling::kInertiaDamping,
      [](auto& p) -> auto& { return p.wrench.D_r; }));
  // the capture-point law and the push observer
  t.push_back(CapturePointGain());
  t.push_back(HipReach());
  t.push_back(HipMaxTilt());
  t.push_back(OptionalReal(
      "push_observer_gain", "1/s", "push observer",
      "bandwidth of the external force estimate the CoP meets; off: none", FieldRange::kPositive,
      GainScaling::kRate, [](auto& p) -> auto& { return p.push_observer_gain; }));
  // step 2: the distribution (eq. 9-13)
  const std::string dist = "distribution";
  t.push_back(Choice<Distribution>(
      "distribution", dist, "how the COM wrench is distributed",
      {ToString(Distribution::kPseudoInverse), ToString(Distribution::kReportQp),
       ToString(Distribution::kSoleQp)},
      [](auto& p) -> auto& { return p.distribution.method; }));
  t.push_back(Vector<6>(
      "Q", "", dist, "weight of the wrench error (eq. 11), force then moment", GainScaling::kNone,
      [](auto& p) -> auto& { return p.distribution.Q; }));
  t.push_back(Real(
      "alpha", "", dist, "weight of |F_c|^2 (eq. 11)", FieldRange::kNonNegative, GainScaling::kNone,
      [](auto& p) -> auto& { return p.distribution.alpha; }));
  t.push_back(OptionalReal(
      "mu", "", dist, "a fixed friction coefficient; off: the model's x friction_margin",
      FieldRange::kPositive, GainScaling::kNone,
      [](auto& p) -> auto& { return p.distribution.fixed_mu; }));
  t.push_back(Real(
      "friction_margin", "", dist, "share of the model's friction the plan uses",
      FieldRange::kShare, GainScaling::kNone,
      [](auto& p) -> auto& { return p.distribution.friction_margin; }));
  t.push_back(Real(
      "sole_margin", "", dist, "share of each sole's half sizes the centre of pressure may use",
      FieldRange::kShare, GainScaling::kNone,
      [](auto& p) -> auto& { return p.distribution.sole_margin; }));
  t.push_back(OptionalReal(
      "tangential_weight", "1/N", dist,
      "load-aware split of the horizontal force, w |f_t|^2 / f_z; off: none", FieldRange::kPositive,
      GainScaling::kNone, [](auto& p) -> auto& { return p.distribution.tangential_weight; }));
  t.push_back(Flag(
      "torque_limits", dist, "keep every planned joint torque in its actuator's range",
      [](auto& p) -> auto& { return p.distribution.torque_limits; }));
  t.push_back(Flag(
      "creep_rows", dist,
      "keep each foot's inner edge loaded to carry its share of the foot's horizontal force "
      "(soft-friction models)",
      [](auto& p) -> auto& { return p.distribution.creep_rows; }));
  t.push_back(OptionalReal(
      "acceleration_weight", "N^2 s^4", dist,
      "with inverse dynamics: weight of the accelerations the wrenches imply; off: none",
      FieldRange::kPositive, GainScaling::kInertiaSquared,
      [](auto& p) -> auto& { return p.distribution.acceleration_weight; }));
  t.push_back(MaxIterations());
  // step 3: the torques (eq. 14, or inverse dynamics)
  const std::string tq = "torques";
  t.push_back(Choice<TorqueMapping>(
      "torque_mapping", tq, "how the wrenches become torques",
      {ToString(TorqueMapping::kJacobianTranspose), ToString(TorqueMapping::kInverseDynamics)},
      [](auto& p) -> auto& { return p.torques.method; }));
  t.push_back(Real(
      "joint_damping", "N m s/rad", tq, "joint velocity damping (capped per joint so a light joint stays stable)",
      FieldRange::kNonNegative, GainScaling::kLegDamping,
      [](auto& p) -> auto& { return p.torques.joint_damping; }));
  t.push_back(Real(
      "friction_compensation", "", tq,
      "inverse dynamics: share of each joint's dry friction (the model's frictionloss) fed forward while it moves",
      FieldRange::kNonNegative, GainScaling::kNone,
      [](auto& p) -> auto& { return p.torques.inverse_dynamics.friction_compensation; }));
  t.push_back(Real(
      "foot_hold_kp", "1/s^2", tq, "inverse dynamics: stiffness of the feet's hold",
      FieldRange::kNonNegative, GainScaling::kRateSquared,
      [](auto& p) -> auto& { return p.torques.inverse_dynamics.foot_hold_kp; }));
  t.push_back(Real(
      "foot_hold_kd", "1/s", tq, "inverse dynamics: damping of the feet's hold",
      FieldRange::kNonNegative, GainScaling::kRate,
      [](auto& p) -> auto& { return p.torques.inverse_dynamics.foot_hold_kd; }));
  t.push_back(Real(
      "posture_kp", "1/s^2", tq, "inverse dynamics: stiffness of the joint posture",
      FieldRange::kNonNegative, GainScaling::kRateSquared,
      [](auto& p) -> auto& { return p.torques.inverse_dynamics.posture_kp; }));
  t.push_back(Real(
      "posture_kd", "1/s", tq, "inverse dynamics: damping of the joint posture",
      FieldRange::kNonNegative, GainScaling::kRate,
      [](auto& p) -> auto& { return p.torques.inverse_dynamics.posture_kd; }));
  // stepping (sim/step_planner.h): times scale with the fall time 1/w, the height with h
  t.push_back(SwingTime());
  t.push_back(SteppingField(
      "step_height", "m", "the swing foot's highest rise", FieldType::kNumber,
      FieldRange::kPositive, GainScaling::kLength,
      [](auto& s) -> auto& { return s.step_height; }));
  t.push_back(SteppingField(
      "unload_time", "s", "the swing foot's load limit ramping to zero before it lifts",
      FieldType::kNumber, FieldRange::kPositive, GainScaling::kTime,
      [](auto& s) -> auto& { return s.unload_time; }));
  t.push_back(SteppingField(
      "load_time", "s", "the landed foot's load limit ramping up to the weight",
      FieldType::kNumber, FieldRange::kPositive, GainScaling::kTime,
      [](auto& s) -> auto& { return s.load_time; }));
  t.push_back(SteppingField(
      "max_steps", "", "steps after one push (a further push may start again)",
      FieldType::kCount, FieldRange::kPositive, GainScaling::kNone,
      [](auto& s) -> auto& { return s.max_steps; }));
  t.push_back(SteppingField(
      "crouch", "", "share of the standing COM height the COM target is lowered by while "
      "stepping (bent legs reach further)",
      FieldType::kNumber, FieldRange::kPartShare, GainScaling::kNone,
      [](auto& s) -> auto& { return s.crouch; }));
  return t;
}

std::string Number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

std::string ExactNumber(double x) {
  // the fewest significant digits that round-trip (17 always do)
  for (int digits = 1; digits < 17; ++digits) {
    std::ostringstream s;
    s.precision(digits);
    s << x;
    if (std::strtod(s.str().c_str(), nullptr) == x) return s.str();
  }
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

int PresetField::size() const {
  switch (type) {
    case FieldType::kVector3:
      return 3;
    case FieldType::kVector6:
      return 6;
    default:
      return 1;
  }
}

const std::vector<PresetField>& PresetFields() {
  static const std::vector<PresetField> fields = MakeFields();
  return fields;
}

const PresetField* FindPresetField(const std::string& name) {
  for (const PresetField& f : PresetFields()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string DescribeRange(const PresetField& f) {
  switch (f.type) {
    case FieldType::kFlag:
      return "true or false";
    case FieldType::kChoice: {
      std::string s = "one of ";
      for (size_t i = 0; i < f.choices.size(); ++i) s += (i ? ", " : "") + f.choices[i];
      return s;
    }
    case FieldType::kCount:
      return "a whole number in [1, 100000]";
    default:
      break;
  }
  switch (f.range) {
    case FieldRange::kNonNegative:
      return "finite and >= 0";
    case FieldRange::kPositive:
      return "finite and > 0";
    case FieldRange::kShare:
      return "in (0, 1]";
    case FieldRange::kPartShare:
      return "in [0, 1)";
  }
  return "?";
}

bool ValueInRange(const PresetField& f, double x) {
  if (!std::isfinite(x)) return false;
  switch (f.type) {
    case FieldType::kFlag:
      return x == 0 || x == 1;
    case FieldType::kChoice:
      return x >= 0 && x < static_cast<double>(f.choices.size()) && x == std::floor(x);
    case FieldType::kCount:
      return x >= 1 && x <= kLargestCount && x == std::floor(x);
    default:
      break;
  }
  switch (f.range) {
    case FieldRange::kNonNegative:
      return x >= 0;
    case FieldRange::kPositive:
      return x > 0;
    case FieldRange::kShare:
      return x > 0 && x <= 1;
    case FieldRange::kPartShare:
      return x >= 0 && x < 1;
  }
  return false;
}

std::string CheckFieldValue(const PresetField& f, const Eigen::VectorXd& v) {
  if (v.size() != f.size()) {
    return ": expected " + std::to_string(f.size()) + " numbers, got " + std::to_string(v.size());
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = v(i);
    const bool ok = ValueInRange(f, x);
    if (!ok) {
      const std::string entry = f.size() > 1 ? "[" + std::to_string(i) + "]" : "";
      return entry + " = " + ExactNumber(x) + " must be " + DescribeRange(f);
    }
  }
  return "";
}

std::string FormatFieldValue(const PresetField& f, const std::optional<Eigen::VectorXd>& v) {
  if (!v) return "off";
  switch (f.type) {
    case FieldType::kFlag:
      return (*v)(0) != 0 ? "true" : "false";
    case FieldType::kChoice: {
      const int i = static_cast<int>((*v)(0));
      return i >= 0 && i < static_cast<int>(f.choices.size()) ? f.choices[i] : "?";
    }
    default:
      break;
  }
  if (v->size() == 1) return Number((*v)(0));
  // a vector whose entries are all equal reads as one number, as a config may write it
  if ((v->array() == (*v)(0)).all()) return Number((*v)(0));
  std::string s = "[";
  for (Eigen::Index i = 0; i < v->size(); ++i) s += (i ? " " : "") + Number((*v)(i));
  return s + "]";
}

}  // namespace poise::control
