#include "poise/config/presets.h"

#include <set>
#include <stdexcept>

#include "poise/control/preset_fields.h"

namespace poise::config {

const control::Preset& RobotPresets::Find(const std::string& name) const {
  try {
    return control::FindPresetIn(presets, name.empty() ? default_preset : name);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

RobotPresets ResolvePresets(const RobotConfig& config, const control::ModelScale& s) {
  RobotPresets r;
  r.presets = config.unresolved_presets;
  r.default_preset = config.default_preset;
  const auto set_by = [&](const std::string& preset) {
    const auto it = config.overrides.find(preset);
    return it != config.overrides.end() ? it->second : std::set<std::string>{};
  };
  const std::set<std::string> qp_set = set_by(control::kDefaultPreset);
  r.set_fields.assign(qp_set.begin(), qp_set.end());
  for (control::Preset& p : r.presets) {
    // qp, and the presets built on it (whose override sets include qp's)
    const bool default_preset = p.name == control::kDefaultPreset;
    if (!default_preset && p.base != control::kDefaultPreset) continue;
    const std::set<std::string> set_by_config = set_by(p.name);
    std::vector<std::string> derived;
    for (const std::string& f : control::DerivedGainFields()) {
      // a field of a feature that is off has no value to derive
      if (!set_by_config.count(f) && control::FindPresetField(f)->get(p)) derived.push_back(f);
    }
    if (default_preset) r.derived_fields = derived;
    r.derived_by_preset[p.name] = derived;
    try {
      control::CopyGainFields(control::DeriveGains(s, p), derived, &p);
      control::ValidatePreset(p);
      control::ValidatePresetForTimestep(p, s.timestep);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(config.config_path + ": presets." + p.name + ": " + e.what());
    }
  }
  return r;
}

}  // namespace poise::config
