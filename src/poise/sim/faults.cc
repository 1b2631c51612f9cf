#include "poise/sim/faults.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "poise/sim/push.h"

namespace poise::sim {

bool Faults::Any() const { return ChangesModel() || ChangesEstimate() || control_delay > 0; }

bool Faults::ChangesModel() const {
  return mass_scale != 1.0 || payload_mass > 0 || floor_friction > 0 || floor_tilt_deg != 0 ||
         torque_scale != 1.0;
}

bool Faults::ChangesEstimate() const {
  return joint_position_noise > 0 || joint_velocity_noise > 0 || base_orientation_noise > 0 ||
         mass_scale != 1.0 || payload_mass > 0;
}

namespace {

void Require(bool ok, const std::string& field, const std::string& range, double value) {
  if (!ok || !std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("fault {} = {}: must be {}", field, value, range));
  }
}

}  // namespace

void ValidateFaults(const Faults& f) {
  Require(f.joint_position_noise >= 0 && f.joint_position_noise <= 1, "joint-noise",
          "in [0, 1] rad", f.joint_position_noise);
  Require(f.joint_velocity_noise >= 0 && f.joint_velocity_noise <= 100, "joint-vel-noise",
          "in [0, 100] rad/s", f.joint_velocity_noise);
  Require(f.base_orientation_noise >= 0 && f.base_orientation_noise <= 1, "base-noise",
          "in [0, 1] rad", f.base_orientation_noise);
  Require(f.control_delay >= 0 && f.control_delay <= kMaxControlDelay, "delay", "in [0, 1000] ticks",
          f.control_delay);
  Require(f.mass_scale >= 0.01 && f.mass_scale <= 10, "mass-scale", "in [0.01, 10]", f.mass_scale);
  Require(f.payload_mass >= 0 && f.payload_mass <= 1000, "payload", "in [0, 1000] kg",
          f.payload_mass);
  Require(f.payload_offset.allFinite() && f.payload_offset.norm() <= 10, "payload-offset",
          "finite and within 10 m", f.payload_offset.norm());
  Require(f.floor_friction >= 0 && f.floor_friction <= 10, "friction",
          "in [0, 10] (0: the model's)", f.floor_friction);
  Require(std::abs(f.floor_tilt_deg) < 45, "floor-tilt", "within (-45, 45) deg",
          f.floor_tilt_deg);
  Require(f.torque_scale >= 0.01 && f.torque_scale <= 10, "torque-scale", "in [0.01, 10]",
          f.torque_scale);
}

const char* FaultHelp() {
  return "joint-noise=RAD, joint-vel-noise=RAD/S, base-noise=RAD (Gaussian std dev per "
         "tick), delay=TICKS, mass-scale=S (every body's mass and inertia), payload=KG on the "
         "base at payload-offset=X:Y:Z (m, base frame, from the base's COM), friction=MU (floor "
         "and soles), floor-tilt=DEG (floor sloping down towards +x), torque-scale=S (actuator "
         "ranges), seed=N (of the noise); the controller is not told";
}

void ParseFault(const std::string& spec, Faults* f) {
  const size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
    throw std::invalid_argument("fault '" + spec + "': expected name=value (" +
                                std::string(FaultHelp()) + ")");
  }
  const std::string name = spec.substr(0, eq);
  const std::string value = spec.substr(eq + 1);
  const std::string what = "fault '" + spec + "'";
  Faults g = *f;
  if (name == "joint-noise") {
    g.joint_position_noise = ParseNumber(value, what);
  } else if (name == "joint-vel-noise") {
    g.joint_velocity_noise = ParseNumber(value, what);
  } else if (name == "base-noise") {
    g.base_orientation_noise = ParseNumber(value, what);
  } else if (name == "delay" || name == "seed") {
    const double n = ParseNumber(value, what);
    if (!(n >= 0) || n != std::floor(n) || n > 4294967295.0) {
      throw std::invalid_argument(what + ": expected a whole number in [0, 4294967295]");
    }
    if (name == "delay" && n > kMaxControlDelay) {
      throw std::invalid_argument(what + ": delay must be in [0, " +
                                  std::to_string(kMaxControlDelay) + "] ticks");
    }
    if (name == "delay") {
      g.control_delay = static_cast<int>(n);
    } else {
      g.seed = static_cast<unsigned>(n);
    }
  } else if (name == "mass-scale") {
    g.mass_scale = ParseNumber(value, what);
  } else if (name == "payload") {
    g.payload_mass = ParseNumber(value, what);
  } else if (name == "payload-offset") {
    const size_t a = value.find(':');
    const size_t b = a == std::string::npos ? a : value.find(':', a + 1);
    if (b == std::string::npos || value.find(':', b + 1) != std::string::npos) {
      throw std::invalid_argument(what + ": expected x:y:z");
    }
    g.payload_offset = Eigen::Vector3d(ParseNumber(value.substr(0, a), what),
                                       ParseNumber(value.substr(a + 1, b - a - 1), what),
                                       ParseNumber(value.substr(b + 1), what));
  } else if (name == "friction") {
    g.floor_friction = ParseNumber(value, what);
    // 0 stands for "the model's" inside Faults; given, it must be a friction
    if (!(g.floor_friction > 0 && g.floor_friction <= 10)) {
      throw std::invalid_argument(fmt::format("{}: fault friction = {}: must be in (0, 10]", what,
                                              g.floor_friction));
    }
  } else if (name == "floor-tilt") {
    g.floor_tilt_deg = ParseNumber(value, what);
  } else if (name == "torque-scale") {
    g.torque_scale = ParseNumber(value, what);
  } else {
    throw std::invalid_argument(what + ": unknown fault '" + name + "' (known: " +
                                std::string(FaultHelp()) + ")");
  }
  try {
    ValidateFaults(g);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
  *f = g;
}

std::string ToString(const Faults& f) {
  std::string s;
  const auto add = [&s](const std::string& item) { s += (s.empty() ? "" : ", ") + item; };
  if (f.joint_position_noise > 0) add(fmt::format("joint-noise={:g}", f.joint_position_noise));
  if (f.joint_velocity_noise > 0) add(fmt::format("joint-vel-noise={:g}", f.joint_velocity_noise));
  if (f.base_orientation_noise > 0) add(fmt::format("base-noise={:g}", f.base_orientation_noise));
  if (f.control_delay > 0) add(fmt::format("delay={}", f.control_delay));
  if (f.mass_scale != 1.0) add(fmt::format("mass-scale={:g}", f.mass_scale));
  if (f.payload_mass > 0) {
    add(fmt::format("payload={:g}", f.payload_mass));
    add(fmt::format("payload-offset={:g}:{:g}:{:g}", f.payload_offset.x(), f.payload_offset.y(),
                    f.payload_offset.z()));
  }
  if (f.floor_friction > 0) add(fmt::format("friction={:g}", f.floor_friction));
  if (f.floor_tilt_deg != 0) add(fmt::format("floor-tilt={:g}", f.floor_tilt_deg));
  if (f.torque_scale != 1.0) add(fmt::format("torque-scale={:g}", f.torque_scale));
  if (f.Any() && f.seed != 1) add(fmt::format("seed={}", f.seed));
  return s;
}

std::vector<FaultCase> StandardFaultCases() {
  std::vector<FaultCase> cases;
  const auto add = [&cases](const std::string& name, const std::vector<std::string>& specs) {
    Faults f;
    for (const std::string& s : specs) ParseFault(s, &f);
    cases.push_back({name, f});
  };
  add("joint position noise 0.005 rad", {"joint-noise=0.005"});
  add("joint velocity noise 0.1 rad/s", {"joint-vel-noise=0.1"});
  add("base orientation noise 0.005 rad", {"base-noise=0.005"});
  add("all three sensor noises", {"joint-noise=0.005", "joint-vel-noise=0.1", "base-noise=0.005"});
  add("control delay 1 tick", {"delay=1"});
  add("control delay 5 ticks", {"delay=5"});
  add("control delay 10 ticks", {"delay=10"});
  add("robot 20% heavier", {"mass-scale=1.2"});
  add("1 kg payload 5 cm ahead of and above the base COM",
      {"payload=1", "payload-offset=0.05:0:0.05"});
  add("floor friction 0.3", {"friction=0.3"});
  add("floor tilted 5 deg (downhill ahead)", {"floor-tilt=5"});
  add("floor tilted 5 deg (uphill ahead)", {"floor-tilt=-5"});
  add("torque limits 30% lower", {"torque-scale=0.7"});
  return cases;
}

}  // namespace poise::sim
