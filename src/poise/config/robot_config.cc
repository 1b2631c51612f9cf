#include "poise/config/robot_config.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "poise/control/preset_fields.h"
#include "poise/io/files.h"

namespace poise::config {

namespace fs = std::filesystem;

namespace {

// No number in a robot config is meaningfully larger (gains, sizes, times).
constexpr double kLargest = 1e9;
// Largest sole side, m: a typo in the units (mm for m) rather than a foot.
constexpr double kLargestSole = 2.0;
// Smallest sole side, m: below it a foot is a point (and a typo in the units, m for mm).
constexpr double kSmallestSole = 0.005;
// Longest settle phase, s: the joint PD holds the keyframe for a moment, not for hours.
constexpr double kLongestSettle = 60.0;

// Error helper: "<file>: <key>: <what>".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_ + ": " + key + ": " + what);
  }

  void CheckKeys(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail(where.empty() ? "(top level)" : where, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) Fail(where.empty() ? "(top level)" : where, "a key is not a plain name");
      const std::string key = kv.first.as<std::string>();
      // YAML forbids repeated keys, but the parser keeps the first silently
      if (!seen.insert(key).second) {
        Fail(where.empty() ? key : where + "." + key, "duplicate key");
      }
      if (!allowed.count(key)) {
        std::ostringstream known;
        for (const std::string& a : allowed) known << (known.tellp() > 0 ? ", " : "") << a;
        Fail(where.empty() ? key : where + "." + key,
             "unknown key (allowed: " + known.str() + ")");
      }
    }
  }

  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar()) Fail(key, "expected a string");
    // every string of a config names something (a file, a body, a preset)
    const std::string s = node.as<std::string>();
    if (s.empty()) Fail(key, "an empty name names nothing");
    return s;
  }

  // A name that goes into logs and tables (CSV column names, JSON, terminals): no comma,
  // quote or control character.
  std::string Label(const YAML::Node& node, const std::string& key) const {
    const std::string s = String(node, key);
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f || c == ',' || c == '"') {
        const std::string what = c == ',' ? "a comma"
                                 : c == '"' ? "a quote"
                                            : "control character " + std::to_string(u);
        Fail(key, "'" + s + "' holds " + what +
                      ": a name goes into logs and tables, and may not hold commas, quotes or "
                      "control characters");
      }
    }
    return s;
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar()) Fail(key, "expected a number");
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected a number, got '" + node.as<std::string>() + "'");
    }
    if (!std::isfinite(v)) Fail(key, "must be finite");
    if (std::abs(v) > kLargest) Fail(key, "out of range (|value| > 1e9): " + node.as<std::string>());
    return v;
  }

  bool Bool(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar()) Fail(key, "expected true or false");
    const std::string v = node.as<std::string>();
    if (v == "true") return true;
    if (v == "false") return false;
    Fail(key, "expected true or false, got '" + v + "'");
  }

  double NonNegative(const YAML::Node& node, const std::string& key) const {
    const double v = Number(node, key);
    if (v < 0) Fail(key, "must be >= 0, got " + std::to_string(v));
    return v;
  }

  double Positive(const YAML::Node& node, const std::string& key) const {
    const double v = Number(node, key);
    if (v <= 0) Fail(key, "must be > 0, got " + std::to_string(v));
    return v;
  }

 private:
  std::string file_;
};

// Replaces ${VAR} by the environment variable VAR, and ${VAR:-default} by VAR or, when
// VAR is unset or empty, by default; an unset variable without a default is an error.
std::string ExpandEnv(const Reader& r, const std::string& key, const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
      const size_t end = s.find('}', i);
      if (end == std::string::npos) r.Fail(key, "unterminated ${ in '" + s + "'");
      std::string var = s.substr(i + 2, end - i - 2);
      const size_t dash = var.find(":-");
      const bool has_default = dash != std::string::npos;
      const std::string fallback = has_default ? var.substr(dash + 2) : "";
      if (has_default) var = var.substr(0, dash);
      if (var.empty()) r.Fail(key, "empty variable name in '" + s + "'");
      const char* value = std::getenv(var.c_str());
      if (value && *value) {
        out += value;
      } else if (has_default) {
        out += fallback;
      } else {
        r.Fail(key, "environment variable " + var + " is not set");
      }
      i = end;
    } else {
      out += s[i];
    }
  }
  return out;
}

// One preset field's value from the config, checked against the field's type and range
// (preset_fields.h); none for an optional field set to off.
std::optional<Eigen::VectorXd> ParseField(const Reader& r, const control::PresetField& f,
                                          const YAML::Node& node, const std::string& key) {
  using control::FieldType;
  if (f.optional && node.IsScalar() && node.as<std::string>() == "off") return std::nullopt;
  Eigen::VectorXd v(f.size());
  switch (f.type) {
    case FieldType::kFlag:
      v(0) = r.Bool(node, key) ? 1.0 : 0.0;
      break;
    case FieldType::kChoice: {
      const std::string name = r.String(node, key);
      const auto it = std::find(f.choices.begin(), f.choices.end(), name);
      if (it == f.choices.end()) {
        r.Fail(key, "expected " + control::DescribeRange(f) + ", got '" + name + "'");
      }
      v(0) = static_cast<double>(it - f.choices.begin());
      break;
    }
    case FieldType::kVector3:
    case FieldType::kVector6:
      // a scalar (applied to every axis) or a list of exactly n numbers
      if (node.IsScalar()) {
        v.setConstant(r.Number(node, key));
      } else if (node.IsSequence() && static_cast<Eigen::Index>(node.size()) == v.size()) {
        for (Eigen::Index i = 0; i < v.size(); ++i) {
          v(i) = r.Number(node[i], key + "[" + std::to_string(i) + "]");
        }
      } else {
        r.Fail(key, "expected a number or a list of " + std::to_string(v.size()) + " numbers");
      }
      break;
    case FieldType::kNumber:
    case FieldType::kCount:
      v(0) = r.Number(node, key);
      break;
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (control::ValueInRange(f, v(i))) continue;
    const std::string entry = v.size() > 1 ? key + "[" + std::to_string(i) + "]" : key;
    std::ostringstream got;
    got << v(i);
    r.Fail(entry, "must be " + control::DescribeRange(f) + ", got " + got.str() +
                      (f.optional ? " (off turns it off)" : ""));
  }
  return v;
}

// Applies a config's overrides of one preset, field by field in the table's order.
void ApplyPresetOverrides(const Reader& r, const YAML::Node& node, const std::string& where,
                          control::Preset* p, std::set<std::string>* set_fields) {
  std::set<std::string> allowed;
  for (const control::PresetField& f : control::PresetFields()) allowed.insert(f.name);
  r.CheckKeys(node, where, allowed);
  for (const control::PresetField& f : control::PresetFields()) {
    const YAML::Node value = node[f.name];
    if (!value) continue;
    const std::string key = where + "." + f.name;
    const std::optional<Eigen::VectorXd> v = ParseField(r, f, value, key);
    try {
      f.set(v, p);
    } catch (const std::invalid_argument& e) {
      r.Fail(key, e.what());
    }
    set_fields->insert(f.name);
  }
  try {
    control::ValidatePreset(*p);
  } catch (const std::invalid_argument& e) {
    r.Fail(where, e.what());
  }
}

}  // namespace

RobotConfig LoadRobotConfig(const std::string& path) {
  // a path that names nothing is bad input; a file that cannot be read, a file error
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ConfigError("robot config '" + path + "' does not exist");
  return ParseRobotConfig(io::ReadTextFile(path, "robot config", io::kMaxInputBytes), path);
}

namespace {
RobotConfig ParseRoot(const std::string& text, const std::string& path);
}  // namespace

RobotConfig ParseRobotConfig(const std::string& text, const std::string& path) {
  try {
    return ParseRoot(text, path);
  } catch (const YAML::Exception& e) {
    // a node of an unexpected kind met by a conversion: still the file's fault
    throw ConfigError(path + ": unexpected YAML structure: " + e.what());
  }
}

namespace {

RobotConfig ParseRoot(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    // one document: a '---' line after content starts a second, which Load would drop
    // (yaml-cpp's LoadAll is not used: on some inputs it never ends)
    std::istringstream lines(text);
    bool content = false;
    for (std::string line; std::getline(lines, line);) {
      const bool start = line.rfind("---", 0) == 0 &&
                         (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
      if (start && content) {
        throw ConfigError(path + ": a second YAML document ('---' after content): a robot "
                                 "config is one");
      }
      const size_t first = line.find_first_not_of(" \t\r");
      if (!start && first != std::string::npos && line[first] != '#') content = true;
    }
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard against a stack overflow; its message says only "bad file"
    throw ConfigError(path + ": malformed YAML: nested more than " + std::to_string(e.depth() - 1) +
                      " levels deep (line " + std::to_string(e.mark.line + 1) +
                      "); a robot config needs a few");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": malformed YAML: " + e.what());
  }
  const Reader r(path);
  if (root.IsNull()) r.Fail("(top level)", "the file is empty");
  if (!root.IsMap()) r.Fail("(top level)", "expected a mapping of keys");
  r.CheckKeys(root, "",
              {"name", "model", "keyframe", "base", "actuators", "contacts", "settle",
               "presets", "default_preset"});

  RobotConfig c;
  c.config_path = path;
  c.name = root["name"] ? r.Label(root["name"], "name") : fs::path(path).stem().string();
  // the model path is relative to the config file unless absolute
  const std::string model = ExpandEnv(r, "model", r.String(root["model"], "model"));
  const fs::path model_path = fs::path(model).is_absolute()
                                  ? fs::path(model)
                                  : fs::path(path).parent_path() / model;
  c.model_path = model_path.lexically_normal().string();
  if (root["keyframe"]) c.keyframe = r.String(root["keyframe"], "keyframe");
  if (root["base"]) c.base_body = r.String(root["base"], "base");

  if (const YAML::Node acts = root["actuators"]) {
    if (!acts.IsSequence()) r.Fail("actuators", "expected a list of actuator names");
    for (size_t i = 0; i < acts.size(); ++i) {
      c.actuators.push_back(r.String(acts[i], "actuators[" + std::to_string(i) + "]"));
    }
  }

  const YAML::Node contacts = root["contacts"];
  if (!contacts || !contacts.IsSequence() || contacts.size() == 0) {
    r.Fail("contacts", "expected a non-empty list of contacts");
  }
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string where = "contacts[" + std::to_string(i) + "]";
    const YAML::Node n = contacts[i];
    r.CheckKeys(n, where, {"name", "site", "body", "sole"});
    ContactConfig cc;
    cc.name = r.Label(n["name"], where + ".name");
    if (n["site"] && n["body"]) r.Fail(where, "give either site or body, not both");
    if (!n["site"] && !n["body"]) r.Fail(where, "expected a site or a body");
    if (n["site"]) cc.site = r.String(n["site"], where + ".site");
    if (n["body"]) cc.body = r.String(n["body"], where + ".body");
    // the sole is optional: without it, it is derived from the foot's collision geoms
    if (const YAML::Node sole = n["sole"]) {
      if (!sole.IsSequence() || sole.size() != 2) {
        r.Fail(where + ".sole", "expected [length, width] in metres");
      }
      cc.sole = Eigen::Vector2d(r.Positive(sole[0], where + ".sole[0] (length)"),
                                r.Positive(sole[1], where + ".sole[1] (width)"));
      if (cc.sole->x() > kLargestSole || cc.sole->y() > kLargestSole) {
        r.Fail(where + ".sole", "a sole side above 2 m (sizes are in metres)");
      }
      if (cc.sole->x() < kSmallestSole || cc.sole->y() < kSmallestSole) {
        r.Fail(where + ".sole", "a sole side below 5 mm (sizes are in metres)");
      }
    }
    for (const ContactConfig& other : c.contacts) {
      if (other.name == cc.name) r.Fail(where + ".name", "duplicate contact '" + cc.name + "'");
    }
    c.contacts.push_back(cc);
  }

  // without a settle section, balancing starts at the keyframe (no joint PD phase)
  if (!root["settle"]) c.settle.duration = 0;
  if (const YAML::Node s = root["settle"]) {
    r.CheckKeys(s, "settle", {"duration", "kp", "kd"});
    if (s["duration"]) c.settle.duration = r.NonNegative(s["duration"], "settle.duration");
    if (c.settle.duration > kLongestSettle) {
      r.Fail("settle.duration", "at most 60 s (the settle phase holds the keyframe a moment)");
    }
    if (s["kp"]) c.settle.kp = r.NonNegative(s["kp"], "settle.kp");
    if (s["kd"]) c.settle.kd = r.NonNegative(s["kd"], "settle.kd");
  }

  c.unresolved_presets = control::BuiltinPresets();
  if (const YAML::Node ps = root["presets"]) {
    if (!ps.IsMap()) r.Fail("presets", "expected a mapping of preset name to overrides");
    // a base preset's overrides first reach the presets built on it, then each preset
    // takes its own, whatever their order in the file
    for (const bool derived : {true, false}) {
      for (const auto& kv : ps) {
        if (!kv.first.IsScalar()) r.Fail("presets", "a preset name is not a plain name");
        const std::string name = kv.first.as<std::string>();
        control::Preset* target = nullptr;
        for (control::Preset& p : c.unresolved_presets) {
          if (p.name == name) target = &p;
          if (derived && p.base == name) {
            ApplyPresetOverrides(r, kv.second, "presets." + name, &p, &c.overrides[p.name]);
          }
        }
        if (!target) r.Fail("presets." + name, "no built-in preset of that name");
        if (!derived) ApplyPresetOverrides(r, kv.second, "presets." + name, target, &c.overrides[name]);
      }
    }
  }
  if (root["default_preset"]) {
    c.default_preset = r.String(root["default_preset"], "default_preset");
    try {
      control::FindPresetIn(c.unresolved_presets, c.default_preset);
    } catch (const std::invalid_argument& e) {
      r.Fail("default_preset", e.what());
    }
  }
  return c;
}

}  // namespace

}  // namespace poise::config
