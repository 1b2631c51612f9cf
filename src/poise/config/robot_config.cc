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

// The length of the UTF-8 sequence at s[i], or 0 when the bytes there are none (overlong
// forms, surrogates and code points past U+10FFFF included: JSON writers refuse them).
size_t Utf8SequenceAt(const std::string& s, size_t i) {
  const auto byte = [&s](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
  const unsigned c = byte(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the second byte's range
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  for (size_t k = 1; k < n; ++k) {
    const unsigned b = byte(i + k);
    if (b < (k == 1 ? lo : 0x80u) || b > (k == 1 ? hi : 0xBFu)) return 0;
  }
  return n;
}

bool IsControl(unsigned char c) { return c < 0x20 || c == 0x7f; }

std::string Hex(unsigned char c) {
  static const char* kDigits = "0123456789ABCDEF";
  return std::string("\\x") + kDigits[c >> 4] + kDigits[c & 15];
}

// A string of the file as a message shows it, in quotes: control characters and bytes that
// are not UTF-8 as \xNN (a NUL would end the message, an escape sequence drive the terminal).
std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (size_t i = 0; i < s.size();) {
    const size_t n = Utf8SequenceAt(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    if (n == 0 || (n == 1 && IsControl(c))) {
      out += Hex(c);
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out + "'";
}

// Why s is no text a config may hold: its first control character or byte that is not
// UTF-8; empty when it is text.
std::string TextProblem(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const size_t n = Utf8SequenceAt(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    if (n == 0) return "the byte 0x" + Hex(c).substr(2) + ", which is not UTF-8";
    if (n == 1 && IsControl(c)) return "control character " + std::to_string(c);
    i += n;
  }
  return "";
}

// Why s may not be a label (a name in logs and tables: CSV columns, JSON, terminals); empty
// when it may.
std::string LabelProblem(const std::string& s) {
  const std::string text = TextProblem(s);
  if (!text.empty()) return text;
  if (s.find(',') != std::string::npos) return "a comma";
  if (s.find('"') != std::string::npos) return "a quote";
  return "";
}

constexpr const char* kLabelRule =
    "a name goes into logs and tables, and may not hold commas, quotes, control characters "
    "or bytes that are not UTF-8";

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
      // a key of the file, as a message shows it
      const std::string shown = TextProblem(key).empty() ? key : Quoted(key);
      if (!seen.insert(key).second) {
        Fail(where.empty() ? shown : where + "." + shown, "duplicate key");
      }
      if (!allowed.count(key)) {
        std::ostringstream known;
        for (const std::string& a : allowed) known << (known.tellp() > 0 ? ", " : "") << a;
        Fail(where.empty() ? shown : where + "." + shown,
             "unknown key (allowed: " + known.str() + ")");
      }
    }
  }

  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar()) Fail(key, "expected a string");
    // every string of a config names something (a file, a body, a preset)
    const std::string s = node.as<std::string>();
    if (s.empty()) Fail(key, "an empty name names nothing");
    // text: a NUL would cut the name short for MuJoCo, other bytes break JSON outputs
    const std::string problem = TextProblem(s);
    if (!problem.empty()) {
      Fail(key, Quoted(s) + " holds " + problem +
                    ": names and paths in a robot config are UTF-8 text without control "
                    "characters");
    }
    return s;
  }

  // A name that goes into logs and tables (CSV column names, JSON, terminals): no comma,
  // quote, control character or byte that is not UTF-8.
  std::string Label(const YAML::Node& node, const std::string& key) const {
    if (node && node.IsScalar() && !node.as<std::string>().empty()) {
      const std::string s = node.as<std::string>();
      const std::string problem = LabelProblem(s);
      if (!problem.empty()) Fail(key, Quoted(s) + " holds " + problem + ": " + kLabelRule);
    }
    return String(node, key);
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar()) Fail(key, "expected a number");
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected a number, got " + Quoted(node.as<std::string>()));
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
    Fail(key, "expected true or false, got " + Quoted(v));
  }

  double NonNegative(const YAML::Node& node, const std::string& key) const {
    const double v = Number(node, key);
    if (v < 0) Fail(key, "must be >= 0, got " + control::ExactNumber(v));
    return v;
  }

  double Positive(const YAML::Node& node, const std::string& key) const {
    const double v = Number(node, key);
    if (v <= 0) Fail(key, "must be > 0, got " + control::ExactNumber(v));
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
      if (end == std::string::npos) r.Fail(key, "unterminated ${ in " + Quoted(s));
      std::string var = s.substr(i + 2, end - i - 2);
      const size_t dash = var.find(":-");
      const bool has_default = dash != std::string::npos;
      const std::string fallback = has_default ? var.substr(dash + 2) : "";
      if (has_default) var = var.substr(0, dash);
      if (var.empty()) r.Fail(key, "empty variable name in " + Quoted(s));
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
        r.Fail(key, "expected " + control::DescribeRange(f) + ", got " + Quoted(name));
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
    r.Fail(entry, "must be " + control::DescribeRange(f) + ", got " + control::ExactNumber(v(i)) +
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
    // one document: a '---' line after content starts a second, and anything but comments
    // after a '...' line ends the first; Load would drop both (yaml-cpp's LoadAll is not
    // used: on some inputs it never ends). Directives (%YAML, %TAG) before the first '---'
    // belong to the first document.
    std::istringstream lines(text);
    bool content = false, started = false;
    int ended = 0;  // the line of the '...' that ended the document, if any
    int number = 0;
    const auto marker = [](const std::string& line, const char* three) {
      return line.rfind(three, 0) == 0 &&
             (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    };
    for (std::string line; std::getline(lines, line);) {
      ++number;
      const bool start = marker(line, "---");
      const bool end = marker(line, "...");
      // a marker's line may go on with content ("--- {name: x}"), or a comment
      const size_t first = line.find_first_not_of(" \t\r", start || end ? 3 : 0);
      const bool comment = first == std::string::npos || line[first] == '#';
      if (start && (content || ended || started)) {
        throw ConfigError(path + ": line " + std::to_string(number) +
                          ": a second YAML document ('---' after content or another '---'): a robot "
                          "config is one");
      }
      if ((ended || end) && !comment) {
        throw ConfigError(path + ": line " + std::to_string(number) +
                          ": content after the end of the YAML document ('...' on line " +
                          std::to_string(ended ? ended : number) + "): a robot config is one document");
      }
      if (end) {
        ended = number;
      } else if (start) {
        started = true;
        content = content || !comment;
      } else if (!comment && !(line[0] == '%' && !started && !content)) {
        content = true;
      }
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
               "presets", "default_preset", "import_notes"});

  RobotConfig c;
  c.config_path = path;
  if (root["name"]) {
    c.name = r.Label(root["name"], "name");
  } else {
    // the file's stem, which must make a label too
    c.name = fs::path(path).stem().string();
    const std::string problem = LabelProblem(c.name);
    if (!problem.empty() || c.name.empty()) {
      r.Fail("name", "not given, and the file name's stem " + Quoted(c.name) + " holds " +
                         (problem.empty() ? "nothing" : problem) + ": " + kLabelRule +
                         "; give name:");
    }
  }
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
    // an empty list is no way to say all of them
    if (acts.size() == 0) {
      r.Fail("actuators", "an empty list; leave the key out for all of the model's actuators");
    }
    for (size_t i = 0; i < acts.size(); ++i) {
      c.actuators.push_back(r.String(acts[i], "actuators[" + std::to_string(i) + "]"));
    }
  }

  if (const YAML::Node notes = root["import_notes"]) {
    if (!notes.IsSequence()) r.Fail("import_notes", "expected a list of sentences");
    for (size_t i = 0; i < notes.size(); ++i) {
      c.import_notes.push_back(r.String(notes[i], "import_notes[" + std::to_string(i) + "]"));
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
