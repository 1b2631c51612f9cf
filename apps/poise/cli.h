#pragma once
// What the `poise` subcommands share: the scenario options of run, view and record, the
// push-limit options of push-limit, push-sweep, report-table and fault-matrix, their
// parsers, the default robot config, the progress bar and the recovery criteria's help.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "poise/control/preset.h"
#include "poise/io/files.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/faults.h"
#include "poise/sim/push.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/push_sweep.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"

namespace poise::app {

// The robot config used when --robot is not given.
std::string DefaultRobotConfig();

// The scenario options shared by run, view and record: --robot, --preset, --duration,
// --push (repeatable), --fault (repeatable), --one-foot.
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

// The options shared by push-limit, push-sweep, report-table and fault-matrix.
struct LimitArgs {
  std::string robot;
  sim::PushLimitOptions options;
  std::vector<std::string> faults;
  std::string one_foot;  // --one-foot spec, or empty
};
void AddLimitOptions(CLI::App* cmd, LimitArgs* args);
// kMinSearchResolution <= resolution <= step < max_factor <= kMaxSearchFactor, and at most
// kMaxScanSteps scan steps; throws std::invalid_argument naming the options.
void ValidateLimitOptions(const sim::PushLimitOptions& options);
inline constexpr double kMaxSearchFactor = 20.0;
inline constexpr int kMaxScanSteps = 10000;
inline constexpr double kMinSearchResolution = 1e-4;
// The trial fields of those commands (faults, one foot); throws std::invalid_argument
// naming a bad spec.
void FillTrialScenario(const LimitArgs& args, sim::PushTrial* trial);
// Registers --fault (repeatable) on a command.
// The largest push a scenario takes, in the robot's weights (a force) or its weight times
// its COM height (a torque): a hundred times what could ever be balanced, so only typos
// and impossible pushes are refused (a push search scans at most 20 times the bound).
inline constexpr double kMaxPushWeights = 100;

// The smallest magnitude refused as impossible: kMaxPushWeights times the robot's weight
// (N, a force) or times its weight and COM height (N m, a torque).
double ImpossiblePush(const mujoco::Robot& robot, sim::PushKind kind);

// Throws std::invalid_argument naming the push whose magnitude exceeds ImpossiblePush.
void RefuseImpossiblePushes(const mujoco::Robot& robot, const std::vector<sim::Push>& pushes);

void AddFaultOption(CLI::App* cmd, std::vector<std::string>* specs);

// --jobs/-j: worker threads, 0 (all cores, the default) to sim::kMaxSweepWorkers.
void AddJobsOption(CLI::App* cmd, int* jobs);

// A file a command reads or writes, for RefuseClashingFiles: the option or role that names
// it ("--log", "the robot config") and its path.
struct NamedFile {
  std::string role;
  std::string path;
};
// Throws std::invalid_argument when two outputs name the same file, or an output names one
// of the inputs (it would destroy it): the paths are compared resolved, so 'a/../x.csv' and
// 'x.csv' clash. Devices and other files that are not regular (/dev/null, /dev/full) may be
// named by several outputs. Empty paths are skipped.
void RefuseClashingFiles(const std::vector<NamedFile>& outputs,
                         const std::vector<NamedFile>& inputs);
// The files a robot config brings: the config itself and its model.
std::vector<NamedFile> RobotInputs(const config::RobotConfig& config);
// Throws std::invalid_argument when `path`, given to `option`, cannot name a file: empty,
// "-" (no command writes this output to stdout), or ending in a folder separator.
void RequireFileName(const std::string& option, const std::string& path);
// Parses --fault specs; throws std::invalid_argument naming the bad one.
sim::Faults ParseFaults(const std::vector<std::string>& specs);
using sim::ParseDuration;
// The items of a comma-separated list option, each of its values split at the commas
// ("qp,report-qp" -> qp, report-qp); throws std::invalid_argument naming the option and the
// value when an item is empty ("0.1,", ",qp", "a,,b", "").
std::vector<std::string> SplitListOption(const std::string& option,
                                         const std::vector<std::string>& values);

// A progress bar on stderr: [####....] done/total.
void PrintProgress(int done, int total);

// What "recovered" means, for the --help texts of the push commands.
extern const char* kRecoveryHelp;

}  // namespace poise::app
