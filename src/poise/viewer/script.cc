#include "poise/viewer/script.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "poise/io/files.h"
#include "poise/sim/push.h"

namespace poise::viewer {

int KeyCode(const std::string& name) {
  static const std::map<std::string, int> named = {
      {"space", GLFW_KEY_SPACE},   {"backspace", GLFW_KEY_BACKSPACE}, {"minus", GLFW_KEY_MINUS},
      {"equal", GLFW_KEY_EQUAL},   {"left", GLFW_KEY_LEFT},           {"right", GLFW_KEY_RIGHT},
      {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},           {"f1", GLFW_KEY_F1},
      {"escape", GLFW_KEY_ESCAPE},
  };
  const auto it = named.find(name);
  if (it != named.end()) return it->second;
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) {
    return GLFW_KEY_0 + (name[0] - '0');
  }
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0]))) {
    return GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(name[0])) - 'a');
  }
  return -1;
}

namespace {

int PositiveInt(const std::string& text, const std::string& what) {
  const double v = sim::ParseNumber(text, what);
  if (!(v >= 1) || v != std::floor(v) || v > 1e6) {
    throw std::invalid_argument(what + ": '" + text + "' is not a whole number in 1..1000000");
  }
  return static_cast<int>(v);
}

ScriptEvent ParseLine(const std::string& line) {
  std::istringstream in(line);
  std::string verb;
  in >> verb;
  std::vector<std::string> args;
  for (std::string a; in >> a;) args.push_back(a);
  ScriptEvent e;
  auto expect_args = [&](size_t n) {
    if (args.size() != n) {
      throw std::invalid_argument("'" + verb + "' takes " + std::to_string(n) + " argument" +
                                  (n == 1 ? "" : "s"));
    }
  };
  if (verb == "key") {
    expect_args(1);
    e.kind = ScriptEvent::Kind::kKey;
    e.key = KeyCode(args[0]);
    if (e.key < 0) throw std::invalid_argument("unknown key '" + args[0] + "'");
  } else if (verb == "wait") {
    expect_args(1);
    e.kind = ScriptEvent::Kind::kWait;
    e.frames = PositiveInt(args[0], "wait");
  } else if (verb == "screenshot") {
    expect_args(1);
    e.kind = ScriptEvent::Kind::kScreenshot;
    e.path = args[0];
  } else if (verb == "quit") {
    expect_args(0);
    e.kind = ScriptEvent::Kind::kQuit;
  } else if (verb == "drag") {
    e.kind = ScriptEvent::Kind::kDrag;
    bool dx = false, dy = false, at = false;
    // a line means one drag, not the last of two values: a key or a flag given twice is refused
    std::set<std::string> given;
    for (const std::string& a : args) {
      const std::string name = a.substr(0, a.find('='));
      if (!given.insert(name).second) {
        throw std::invalid_argument("drag: '" + name + "' given twice");
      }
      if (a == "horizontal") {
        e.horizontal = true;
        continue;
      }
      if (a == "twist") {
        e.twist = true;
        continue;
      }
      const size_t eq = a.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("drag: bad argument '" + a + "'");
      const std::string key = a.substr(0, eq), value = a.substr(eq + 1);
      if (key == "body") {
        e.body = value;
      } else if (key == "at") {
        const size_t colon = value.find(':');
        if (colon == std::string::npos) throw std::invalid_argument("drag at=RX:RY, not '" + value + "'");
        e.at_x = sim::ParseNumber(value.substr(0, colon), "drag at");
        e.at_y = sim::ParseNumber(value.substr(colon + 1), "drag at");
        if (!(e.at_x >= 0 && e.at_x <= 1 && e.at_y >= 0 && e.at_y <= 1)) {
          throw std::invalid_argument("drag at=" + value + ": each must be in 0..1");
        }
        at = true;
      } else if (key == "dx") {
        e.dx = sim::ParseNumber(value, "drag dx");
        dx = true;
      } else if (key == "dy") {
        e.dy = sim::ParseNumber(value, "drag dy");
        dy = true;
      } else if (key == "frames") {
        e.frames = PositiveInt(value, "drag frames");
      } else {
        throw std::invalid_argument("drag: unknown field '" + key + "'");
      }
    }
    if (e.body.empty() == !at) throw std::invalid_argument("drag needs body=NAME or at=RX:RY (one of them)");
    if (!dx && !dy) throw std::invalid_argument("drag needs dx= and/or dy=");
    if (!std::isfinite(e.dx) || !std::isfinite(e.dy) || std::abs(e.dx) > 10 || std::abs(e.dy) > 10) {
      throw std::invalid_argument("drag: dx and dy must be finite, within +-10 window heights");
    }
  } else {
    throw std::invalid_argument("unknown event '" + verb +
                                "' (key, drag, wait, screenshot or quit)");
  }
  return e;
}

}  // namespace

std::vector<ScriptEvent> ParseScript(const std::string& text, const std::string& name) {
  std::vector<ScriptEvent> events;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    try {
      ScriptEvent e = ParseLine(line);
      e.line = number;
      events.push_back(e);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(name + ":" + std::to_string(number) + ": " + err.what());
    }
  }
  return events;
}

std::vector<ScriptEvent> LoadScript(const std::string& path) {
  // a path that names nothing is bad input; one that cannot be read, a file error
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::invalid_argument("script '" + path + "' does not exist");
  }
  return ParseScript(io::ReadTextFile(path, "script", io::kMaxInputBytes), path);
}

}  // namespace poise::viewer
