// libFuzzer target for what poise reads from users: robot configs (YAML), push specs,
// fault specs, directions, and the requests `poise serve` reads off its socket. The first
// byte picks the parser, the rest is its input. A
// parser may refuse its input only with its documented exception; anything else (another
// exception, a crash, a sanitizer report) is a bug.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "poise/config/robot_config.h"
#include "poise/sim/faults.h"
#include "poise/serve/protocol.h"
#include "poise/sim/push.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 5) {
    case 0:
      try {
        poise::config::ParseRobotConfig(text, "fuzz.yaml");
      } catch (const poise::config::ConfigError&) {
      }
      break;
    case 1:
      try {
        poise::sim::ParsePush(text);
      } catch (const std::invalid_argument&) {
      }
      break;
    case 2:
      try {
        poise::sim::Faults faults;
        poise::sim::ParseFault(text, &faults);
      } catch (const std::invalid_argument&) {
      }
      break;
    case 3:
      try {
        poise::sim::ParseDirection(text);
      } catch (const std::invalid_argument&) {
      }
      break;
    default: {
      // never throws: a malformed request is a false and a reason
      poise::serve::Request request;
      std::string error;
      bool version_ok = true;
      poise::serve::DecodeRequest(data + 1, size - 1, &request, &error, &version_ok);
      break;
    }
  }
  return 0;
}
