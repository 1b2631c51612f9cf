#include "poise/sim/stance_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "poise/sim/limits.h"
#include "poise/sim/push.h"

namespace poise::sim {

namespace {

// a half cosine from 0 to 1 over [t0, t0 + T]: value and rate
struct Blend {
  double value, rate;
};
Blend Rise(double t, double t0, double T) {
  const double s = std::clamp((t - t0) / T, 0.0, 1.0);
  const bool moving = s > 0 && s < 1;
  return {0.5 - 0.5 * std::cos(M_PI * s), moving ? 0.5 * M_PI / T * std::sin(M_PI * s) : 0.0};
}

// a one-foot schedule without a start begins this long after the settle phase, s
constexpr double kDefaultDelay = 0.5;

}  // namespace

void ResolveStart(double settle_duration, OneFootStance* s) {
  if (s->start < 0) s->start = settle_duration + kDefaultDelay;
  if (s->start < settle_duration) {
    throw std::invalid_argument("one-foot stance: start must be >= the settle phase's " +
                                std::to_string(settle_duration) + " s");
  }
}

OneFootStance EndingInTheHold(OneFootStance s, double settle_duration) {
  s.return_to_double = false;
  ResolveStart(settle_duration, &s);
  return s;
}

StanceSetpoint Evaluate(const OneFootStance& s, double t) {
  StanceSetpoint p;
  if (t < s.start || t >= s.End()) return p;
  p.scheduled = true;
  const double unload = s.start + s.shift;
  const double lift = unload + s.ramp;
  const double lower = s.HoldEnd();
  const double load = lower + s.lift_time;
  const double back = load + s.ramp;
  if (t < lower || !s.return_to_double) {
    // shift, unload, lift, hold
    const Blend com = Rise(t, s.start, s.shift);
    p.com_share = com.value;
    p.com_share_rate = com.rate;
    p.load_share = t < lift ? 1.0 - Rise(t, unload, s.ramp).value : 0.0;
    p.lifted = t >= lift;
    const Blend up = Rise(t, lift, s.lift_time);
    p.height = s.lift * up.value;
    p.height_rate = s.lift * up.rate;
    return p;
  }
  // lower, load, return
  const Blend down = Rise(t, lower, s.lift_time);
  p.height = s.lift * (1.0 - down.value);
  p.height_rate = -s.lift * down.rate;
  p.lifted = t < load;
  p.load_share = t < load ? 0.0 : Rise(t, load, s.ramp).value;
  const Blend com = Rise(t, back, s.shift);
  p.com_share = 1.0 - com.value;
  p.com_share_rate = -com.rate;
  return p;
}

void ValidateOneFootStance(const OneFootStance& s) {
  const std::string what = "one-foot stance on '" + s.foot + "'";
  if (s.foot.empty()) throw std::invalid_argument("one-foot stance: no foot named");
  const std::string longest = fmt::format("{:g} s", kMaxRunDuration);
  auto positive = [&](double v, const char* name) {
    if (!(v > 0) || !(v <= kMaxRunDuration)) {
      throw std::invalid_argument(what + ": " + name + " must be > 0 and at most " + longest);
    }
  };
  positive(s.shift, "shift");
  positive(s.ramp, "ramp");
  positive(s.lift_time, "lift-time");
  if (!(s.hold >= 0) || !(s.hold <= kMaxRunDuration)) {
    throw std::invalid_argument(what + ": hold must be >= 0 and at most " + longest);
  }
  if (!std::isfinite(s.lift) || s.lift <= 0 || s.lift > 0.5) {
    throw std::invalid_argument(what + ": lift must be in (0, 0.5] m");
  }
  if (std::isnan(s.start) || std::isinf(s.start)) {
    throw std::invalid_argument(what + ": start must be finite");
  }
}

void RequireStepLongPhases(const OneFootStance& s, double timestep) {
  if (s.foot.empty()) return;
  const auto at_least_a_step = [&](double duration, const char* name) {
    // the tolerance of RequireWholeSteps: 0.001 s is one step of 0.001 s
    if (duration / timestep < 1 - 1e-9) {
      throw std::invalid_argument(fmt::format(
          "one-foot stance on '{}': {} {:g} s is shorter than one physics step ({:g} s)", s.foot,
          name, duration, timestep));
    }
  };
  at_least_a_step(s.shift, "shift");
  at_least_a_step(s.ramp, "ramp");
  at_least_a_step(s.lift_time, "lift-time");
}

OneFootStance ParseOneFootStance(const std::string& spec) {
  const std::string what = "one-foot stance '" + spec + "'";
  const std::vector<std::string> fields = SplitFields(spec, ',');
  if (fields.empty() || fields[0].empty() || fields[0].find('=') != std::string::npos) {
    throw std::invalid_argument(what + ": must start with the stance foot's contact name");
  }
  RefuseRepeatedKeys(fields, 1, what);
  OneFootStance s;
  s.foot = fields[0];
  for (size_t i = 1; i < fields.size(); ++i) {
    const auto [key, value] = SplitKeyValue(fields[i], what);
    const std::string field = what + ": " + key;
    if (key == "start") {
      s.start = ParseNumber(value, field);
      if (s.start < 0) throw std::invalid_argument(field + " must be >= 0");
    } else if (key == "shift") {
      s.shift = ParseNumber(value, field);
    } else if (key == "ramp") {
      s.ramp = ParseNumber(value, field);
    } else if (key == "lift") {
      s.lift = ParseNumber(value, field);
    } else if (key == "lift-time") {
      s.lift_time = ParseNumber(value, field);
    } else if (key == "hold") {
      s.hold = ParseNumber(value, field);
    } else if (key == "return") {
      if (value != "yes" && value != "no") throw std::invalid_argument(field + " must be yes or no");
      s.return_to_double = value == "yes";
    } else {
      throw std::invalid_argument(what + ": unknown field '" + key +
                                  "' (known: start, shift, ramp, lift, lift-time, hold, return)");
    }
  }
  ValidateOneFootStance(s);
  return s;
}

}  // namespace poise::sim
