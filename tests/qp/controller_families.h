#pragma once
// The controller's own QP families kept in bench/qp/controller (its README), unpacked and read.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "poise/qp/instance_file.h"

namespace poise::qp::testing {

// Every bench/qp/controller/*.txt.gz, unpacked with gzip into a temporary file (named by the
// process id: tests run in parallel), read and the file removed; in directory order. Throws
// std::runtime_error if one cannot be unpacked or read.
inline std::vector<QpInstanceSet> ReadControllerFamilies() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(POISE_SOURCE_DIR) / "bench" / "qp" / "controller";
  std::vector<QpInstanceSet> sets;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string packed = entry.path().string();
    if (packed.size() < 7 || packed.substr(packed.size() - 7) != ".txt.gz") continue;
    const fs::path path = fs::temp_directory_path() /
                          ("poise_qp_" + std::to_string(getpid()) + "_" +
                           entry.path().stem().string());
    const std::string unpack = "gzip -dc '" + packed + "' > '" + path.string() + "'";
    if (std::system(unpack.c_str()) != 0) throw std::runtime_error("failed: " + unpack);
    sets.push_back(ReadQpInstanceFile(path.string()));
    fs::remove(path);
  }
  return sets;
}

}  // namespace poise::qp::testing
