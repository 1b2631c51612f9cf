#pragma once
// poise's experiments as library calls: a whole run and a push-capacity search on a Robot,
// answered with the JSON summaries the CLI writes (`poise run --summary`, `poise push-limit
// --json`; README, The command line), so a script reads the same numbers the command line prints.

#include <string>
#include <vector>

#include "poise/api/controller.h"

namespace poise {

// `poise run -p PRESET -t DURATION --push ... --one-foot ... --fault ...`
struct RunRequest {
  std::string preset;               // empty: the config's default
  double duration = 5.0;            // s
  std::vector<std::string> pushes;  // as --push takes them
  std::string one_foot;             // as --one-foot takes it; empty: both feet
  std::vector<std::string> faults;  // as --fault takes them (NAME=VALUE)
};
// Simulates the run; returns its summary as JSON text. Throws std::invalid_argument (or a
// config error, std::runtime_error) naming a bad field.
std::string RunSummaryJson(const Robot& robot, const RunRequest& request);

// `poise push-limit -p PRESET -k KIND -d DIRECTION -T DURATION`
struct PushLimitRequest {
  std::string preset;               // empty: the config's default
  std::string kind = "force";       // force or torque
  std::string direction = "x";      // x, -y, 30deg, ax:ay:az (a torque's axis)
  std::string duration = "0.1";     // s, or "sustained"
  std::vector<std::string> faults;  // NAME=VALUE
};
// Searches the capacity; returns the result as JSON text. Throws as RunSummaryJson.
std::string PushLimitJson(const Robot& robot, const PushLimitRequest& request);

}  // namespace poise
