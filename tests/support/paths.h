#pragma once
// Paths the tests use: the repository (POISE_SOURCE_DIR) and the workplace's shared data
// (POISE_SHARED, or the POISE_SHARED_DIR the build was configured with).

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace poise::testing {

inline std::string SourcePath(const std::string& relative) {
  return std::string(POISE_SOURCE_DIR) + "/" + relative;
}

inline std::string DodoConfig() { return SourcePath("models/dodo/dodo.yaml"); }

inline std::string SharedDir() {
  if (const char* env = std::getenv("POISE_SHARED")) return env;
  return POISE_SHARED_DIR;
}

// The whole text of a file ("" if it cannot be read).
inline std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A fresh file under the system temp folder with the given text; returns its path.
inline std::string WriteTempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("poise-tests-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// Writes text to p (binary, replacing it), making its folders.
inline void WriteFile(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace poise::testing
