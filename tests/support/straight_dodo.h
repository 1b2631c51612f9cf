#pragma once
// Dodo standing with straight legs: its keyframe with every leg joint at 0 (the knees at their
// stops, the torso 0.54 m up so the soles touch the floor), as many published models stand:
// a singular stance, which poise bends before it balances (poise/mujoco/leg_bend.h).

#include <string>

#include "support/paths.h"

namespace poise::testing {

// The path of a robot config for that Dodo (written once per test process).
inline std::string StraightLeggedDodoConfig() {
  static const std::string path = [] {
    std::string xml = ReadTextFile(SourcePath("models/dodo/dodo.xml"));
    auto replace = [&xml](const std::string& from, const std::string& to) {
      for (size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) {
        xml.replace(at, from.size(), to);
      }
    };
    replace("qpos=\"0 0 0.5221346 1 0 0 0", "qpos=\"0 0 0.54 1 0 0 0");
    replace("0 0 -0.3 0.6 -0.3 0", "0 0 0 0 0 0");
    const std::string model = WriteTempFile("straight_dodo.xml", xml);
    std::string yaml = ReadTextFile(DodoConfig());
    const std::string from = "model: dodo.xml";
    yaml.replace(yaml.find(from), from.size(), "model: " + model);
    return WriteTempFile("straight_dodo.yaml", yaml);
  }();
  return path;
}

}  // namespace poise::testing
