#pragma once
// Dodo's config on an edited copy of models/dodo/dodo.xml, for tests of what a model's
// details change: every occurrence of each `from` replaced by its `to`, in order.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/paths.h"

namespace poise::testing {

// The path of the config (NAME.yaml next to NAME.xml in the tests' scratch folder).
inline std::string EditedDodoConfig(const std::string& name,
                                    const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string xml = ReadTextFile(SourcePath("models/dodo/dodo.xml"));
  for (const auto& [from, to] : edits) {
    for (size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) {
      xml.replace(at, from.size(), to);
    }
  }
  const std::string model = WriteTempFile(name + ".xml", xml);
  std::string yaml = ReadTextFile(DodoConfig());
  const std::string key = "model: dodo.xml";
  const size_t at = yaml.find(key);
  if (at == std::string::npos) throw std::runtime_error("test setup: no '" + key + "' in dodo.yaml");
  yaml.replace(at, key.size(), "model: " + model);
  return WriteTempFile(name + ".yaml", yaml);
}

}  // namespace poise::testing
