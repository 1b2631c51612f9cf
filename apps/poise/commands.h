#pragma once
// The subcommands of the `poise` command line.

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "poise/control/preset.h"
#include "poise/mujoco/robot.h"

#include "poise/sim/push.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"

namespace poise::app {

// Exit codes: 0 done, 1 the run itself reports a failure, 2 bad input, 4 the machine
// cannot render (no display, no OpenGL, no ffmpeg).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoRendering = 4;

// The robot config used when --robot is not given.
std::string DefaultRobotConfig();

// Registers `run` and `presets` on the app; *action is set to the chosen command's body.
void AddRunCommand(CLI::App& app, std::function<int()>* action);
void AddPresetsCommand(CLI::App& app, std::function<int()>* action);
void AddPushLimitCommand(CLI::App& app, std::function<int()>* action);
void AddPushSweepCommand(CLI::App& app, std::function<int()>* action);
void AddPlotCommand(CLI::App& app, std::function<int()>* action);
void AddFaultMatrixCommand(CLI::App& app, std::function<int()>* action);
void AddViewCommand(CLI::App& app, std::function<int()>* action);
void AddRecordCommand(CLI::App& app, std::function<int()>* action);

// The scenario options shared by run, view and record: --robot, --preset, --duration,
// --push (repeatable), --fault (repeatable).
struct ScenarioArgs {
  std::string robot;
  std::string preset;
  double duration = 5.0;
  std::vector<std::string> pushes;
  std::vector<std::string> faults;
  std::string one_foot;  // --one-foot spec, or empty
};
void AddScenarioOptions(CLI::App* cmd, ScenarioArgs* args);
// A loaded scenario: the robot (on the heap, so runners may keep a reference), the preset
// and the run options.
struct Scenario {
  std::unique_ptr<mujoco::Robot> robot;
  control::Preset preset;
  sim::RunOptions options;
};
// Loads the robot config (the default one when --robot is empty), the preset and parses
// the pushes and faults; throws naming the bad input.
Scenario LoadScenario(const ScenarioArgs& args);
// `poise robot check` and `poise robot init`.
void AddRobotCommand(CLI::App& app, std::function<int()>* action);
// A progress bar on stderr: [####....] done/total.
void PrintProgress(int done, int total);

// Shared by push-limit and push-sweep.
struct LimitArgs {
  std::string robot;
  sim::PushLimitOptions options;
  std::vector<std::string> faults;
  std::string one_foot;  // --one-foot spec, or empty
};
// The trial fields shared by push-limit, push-sweep and report-table (faults, one foot);
// throws std::invalid_argument naming a bad spec.
void FillTrialScenario(const LimitArgs& args, sim::PushTrial* trial);
// Registers --fault (repeatable) on a command.
void AddFaultOption(CLI::App* cmd, std::vector<std::string>* specs);
// Parses --fault specs; throws std::invalid_argument naming the bad one.
sim::Faults ParseFaults(const std::vector<std::string>& specs);
void AddLimitOptions(CLI::App* cmd, LimitArgs* args);
void ValidateLimitOptions(const sim::PushLimitOptions& options);
// "0.1" -> 0.1 s, "sustained" -> infinity; throws std::invalid_argument.
double ParseDuration(const std::string& text);
// Writes text to the file; throws std::runtime_error naming it if it cannot be written.
void WriteTextFile(const std::string& path, const std::string& text);
extern const char* kRecoveryHelp;

}  // namespace poise::app
