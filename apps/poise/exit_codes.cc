#include "exit_codes.h"

#include <cstdio>
#include <new>
#include <stdexcept>

#include "poise/config/robot_config.h"
#include "poise/io/files.h"

namespace poise::app {

int ReportError(const std::exception& e) {
  int code = kExitInternal;
  const char* kind = "internal error";
  if (dynamic_cast<const io::FileError*>(&e) != nullptr) {
    code = kExitFileError;
    kind = "file error";
  } else if (dynamic_cast<const config::ConfigError*>(&e) != nullptr ||
             dynamic_cast<const std::invalid_argument*>(&e) != nullptr ||
             dynamic_cast<const std::runtime_error*>(&e) != nullptr) {
    // a model MuJoCo cannot load, an option out of range, a config that names nothing
    code = kExitBadInput;
    kind = "error";
  } else if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    kind = "out of memory";
  }
  std::fprintf(stderr, "poise: %s: %s\n", kind, e.what());
  return code;
}

}  // namespace poise::app
