#include "poise/sim/push.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace poise::sim {

const char* ToString(PushKind k) { return k == PushKind::kForce ? "force" : "torque"; }

PushKind ParsePushKind(const std::string& text) {
  if (text == ToString(PushKind::kForce)) return PushKind::kForce;
  if (text == ToString(PushKind::kTorque)) return PushKind::kTorque;
  throw std::invalid_argument("push kind '" + text + "': expected force or torque");
}

double ParseNumber(const std::string& text, const std::string& what) {
  // decimal only, as YAML configs are: no spaces, no hexadecimal ("0x10")
  const bool plain = !text.empty() && text.find_first_of(" \t\n\r\f\vxX") == std::string::npos;
  errno = 0;
  char* end = nullptr;
  const double v = plain ? std::strtod(text.c_str(), &end) : 0.0;
  if (!plain || end == text.c_str() || *end != '\0') {
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  }
  // an overflow is out of every range (as inf is); an underflow is the tiny number it is
  if (errno == ERANGE && std::abs(v) > 1) return v > 0 ? HUGE_VAL : -HUGE_VAL;
  return v;
}

std::pair<std::string, std::string> SplitKeyValue(const std::string& field, const std::string& what) {
  const size_t eq = field.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument(what + ": field '" + field + "' is not key=value");
  }
  return {field.substr(0, eq), field.substr(eq + 1)};
}

void RefuseRepeatedKeys(const std::vector<std::string>& fields, size_t first,
                        const std::string& what) {
  std::set<std::string> seen;
  for (size_t i = first; i < fields.size(); ++i) {
    const std::string key = SplitKeyValue(fields[i], what).first;
    if (!seen.insert(key).second) {
      throw std::invalid_argument(what + ": field '" + key + "' given twice");
    }
  }
}

std::vector<std::string> SplitFields(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  // getline drops a trailing empty field: "a,b," has three, the last one empty
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

Eigen::Vector3d ParseDirection(const std::string& text) {
  const std::string what = "direction '" + text + "'";
  if (text == "x" || text == "+x") return Eigen::Vector3d::UnitX();
  if (text == "-x") return -Eigen::Vector3d::UnitX();
  if (text == "y" || text == "+y") return Eigen::Vector3d::UnitY();
  if (text == "-y") return -Eigen::Vector3d::UnitY();
  if (text == "z" || text == "+z") return Eigen::Vector3d::UnitZ();
  if (text == "-z") return -Eigen::Vector3d::UnitZ();
  if (text.size() > 3 && text.substr(text.size() - 3) == "deg") {
    // angle in the horizontal plane, from +x towards +y
    const double a = ParseNumber(text.substr(0, text.size() - 3), what) * M_PI / 180.0;
    if (!std::isfinite(a)) throw std::invalid_argument(what + ": angle must be finite");
    return Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  }
  const std::vector<std::string> parts = SplitFields(text, ':');
  if (parts.size() == 3) {
    Eigen::Vector3d v(ParseNumber(parts[0], what), ParseNumber(parts[1], what),
                      ParseNumber(parts[2], what));
    if (!v.allFinite() || v.isZero(0)) {
      throw std::invalid_argument(what + ": vector must be finite and non-zero");
    }
    // scaled first: the norm of 1e-300:1e-300:0 underflows, its direction does not
    v /= v.cwiseAbs().maxCoeff();
    return v.normalized();
  }
  throw std::invalid_argument(what + ": expected x, -x, y, -y, z, -z, <angle>deg or ax:ay:az");
}

void ValidatePush(const Push& p, const std::string& what) {
  if (!p.direction.allFinite() || std::abs(p.direction.norm() - 1.0) > 1e-9) {
    throw std::invalid_argument(what + ": direction must be a finite unit vector");
  }
  if (!std::isfinite(p.magnitude) || p.magnitude < 0) {
    throw std::invalid_argument(what + ": magnitude must be finite and >= 0");
  }
  if (!std::isfinite(p.start) || p.start < 0) {
    throw std::invalid_argument(what + ": start must be finite and >= 0");
  }
  if (!std::isfinite(p.duration) || p.duration <= 0) {
    throw std::invalid_argument(what + ": duration must be finite and > 0");
  }
}

void RequireWholeSteps(double duration, double timestep, const std::string& what) {
  const double steps = duration / timestep;
  if (!std::isfinite(steps)) return;
  if (steps < 1 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    throw std::invalid_argument(fmt::format(
        "{} lasts {:g} s: not a whole number of physics steps ({:g} s)", what, duration, timestep));
  }
}

Push ParsePush(const std::string& spec) {
  const std::string what = "push '" + spec + "'";
  const std::vector<std::string> fields = SplitFields(spec, ',');
  if (fields.empty()) throw std::invalid_argument(what + ": empty");
  Push p;
  try {
    p.kind = ParsePushKind(fields[0]);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(what + ": must start with 'force' or 'torque'");
  }
  RefuseRepeatedKeys(fields, 1, what);
  bool has_mag = false, has_start = false, has_dur = false, has_dir = false;
  for (size_t i = 1; i < fields.size(); ++i) {
    const auto [key, value] = SplitKeyValue(fields[i], what);
    const std::string field = what + ": " + key;
    if (key == "dir") {
      try {
        p.direction = ParseDirection(value);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(what + ": " + e.what());
      }
      has_dir = true;
    } else if (key == "mag") {
      p.magnitude = ParseNumber(value, field);
      has_mag = true;
    } else if (key == "start") {
      p.start = ParseNumber(value, field);
      has_start = true;
    } else if (key == "dur") {
      p.duration = ParseNumber(value, field);
      has_dur = true;
    } else if (key == "body") {
      if (value.empty()) throw std::invalid_argument(field + ": empty body name");
      p.body = value;
    } else {
      throw std::invalid_argument(what + ": unknown field '" + key +
                                  "' (known: dir, mag, start, dur, body)");
    }
  }
  if (!has_dir || !has_mag || !has_start || !has_dur) {
    throw std::invalid_argument(what + ": needs dir=, mag=, start= and dur=");
  }
  ValidatePush(p, what);
  return p;
}

}  // namespace poise::sim
