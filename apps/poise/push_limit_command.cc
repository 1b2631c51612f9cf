// `poise push-limit`: the largest push a robot recovers from, next to its physical bound.

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/push_limit.h"

namespace poise::app {

namespace {

struct PushLimitArgs {
  LimitArgs limit;
  std::string preset;
  std::string kind = "force";
  std::string direction = "x";
  std::string duration = "0.1";
  std::string body;
  std::string json;
};

int RunPushLimit(const PushLimitArgs& a) {
  ValidateLimitOptions(a.limit.options);
  const config::RobotConfig config = config::LoadRobotConfig(a.limit.robot);
  RefuseClashingFiles({{"--json", a.json}}, RobotInputs(config));
  // writable before the search, not after it
  if (!a.json.empty() && a.json != "-") io::RequireWritable(a.json);
  const mujoco::Robot robot(config);
  const control::Preset preset =
      sim::FindPreset(robot, a.preset);
  sim::PushTrial trial;
  trial.kind = sim::ParsePushKind(a.kind);
  trial.direction = sim::ParseDirection(a.direction);
  trial.duration = ParseDuration(a.duration);
  trial.body = a.body;
  FillTrialScenario(a.limit, &trial);
  sim::RequireStepLongPhases(trial.one_foot, robot.info().timestep);
  const sim::PushLimitResult r = sim::MeasurePushLimit(robot, preset, trial, a.limit.options);
  std::fputs(sim::ToText(r).c_str(), stdout);
  if (!a.json.empty()) {
    const std::string text = sim::ToJson(r) + "\n";
    if (a.json == "-") {
      std::fputs(text.c_str(), stdout);
    } else {
      io::WriteTextFile(a.json, text);
    }
  }
  return r.stands ? kExitOk : kExitFailure;
}

}  // namespace

void AddPushLimitCommand(CLI::App& app, std::function<int()>* action) {
  auto a = std::make_shared<PushLimitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "push-limit",
      std::string("Find the largest push the robot recovers from, next to the physical bound "
                  "(ankle strategy for forces, static CoP bound for torques). Recovery is not "
                  "monotone in the magnitude, so plain bisection can overstate capacity: the "
                  "search scans upward in steps of --step x bound, bisects inside the first "
                  "failing step to --resolution x bound, and reports the largest magnitude "
                  "below which every tested magnitude recovered. ") +
          kRecoveryHelp);
  AddLimitOptions(cmd, &a->limit);
  cmd->add_option("--preset,-p", a->preset, "controller preset (default: the robot's default)");
  cmd->add_option("--kind,-k", a->kind, "force or torque")->default_val("force");
  cmd->add_option("--dir,-d", a->direction,
                  "push direction (force) or axis (torque): x, -x, y, -y, z, -z, an angle "
                  "in the horizontal plane (30deg) or a vector ax:ay:az")
      ->default_val("x");
  cmd->add_option("--duration,-T", a->duration, "push duration in s, or 'sustained'")
      ->default_val("0.1");
  cmd->add_option("--body", a->body,
                  "apply the push at this body's COM instead of the whole-body COM");
  cmd->add_option("--json", a->json, "write the result as JSON to this file ('-' = stdout)");
  cmd->callback([a, action]() {
    if (a->limit.robot.empty()) a->limit.robot = DefaultRobotConfig();
    *action = [a]() { return RunPushLimit(*a); };
  });
}

}  // namespace poise::app
