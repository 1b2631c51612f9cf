// `poise push-limit`: the largest push a robot recovers from, next to its physical bound.

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/push_limit.h"

namespace poise::app {

double ParseDuration(const std::string& text) {
  if (text == "sustained" || text == "inf") return math::kSustained;
  const std::string what = "duration '" + text + "'";
  const double v = sim::ParseNumber(text, what);
  if (!std::isfinite(v) || v <= 0) {
    throw std::invalid_argument("duration '" + text + "': expected seconds > 0 or 'sustained'");
  }
  return v;
}

void AddLimitOptions(CLI::App* cmd, LimitArgs* a) {
  cmd->add_option("--robot,-r", a->robot, "robot config (YAML)")->default_str(DefaultRobotConfig());
  cmd->add_option("--step", a->options.step_fraction,
                  "scan step as a share of the physical bound")
      ->default_val(0.05);
  cmd->add_option("--resolution", a->options.resolution_fraction,
                  "search resolution as a share of the physical bound")
      ->default_val(0.01);
  cmd->add_option("--max-factor", a->options.max_factor,
                  "scan up to this multiple of the physical bound")
      ->default_val(3.0);
  AddFaultOption(cmd, &a->faults);
  cmd->add_option("--one-foot", a->one_foot,
                  "push while standing on one foot: FOOT[,shift=S][,ramp=S][,lift=M]"
                  "[,lift-time=S] as for `poise run --one-foot`; the push comes 0.5 s into the "
                  "one-foot hold, and the bound is that of the one-foot support polygon");
}

void FillTrialScenario(const LimitArgs& a, sim::PushTrial* trial) {
  trial->faults = ParseFaults(a.faults);
  if (!a.one_foot.empty()) trial->one_foot = sim::ParseOneFootStance(a.one_foot);
}

void AddFaultOption(CLI::App* cmd, std::vector<std::string>* specs) {
  cmd->add_option("--fault", *specs,
                  std::string("a fault of the simulated world, repeatable: NAME=VALUE with ") +
                      sim::FaultHelp());
}

sim::Faults ParseFaults(const std::vector<std::string>& specs) {
  sim::Faults f;
  for (const std::string& s : specs) sim::ParseFault(s, &f);
  return f;
}

void ValidateLimitOptions(const sim::PushLimitOptions& o) {
  if (!(o.step_fraction > 0) || !(o.resolution_fraction > 0) ||
      o.resolution_fraction > o.step_fraction || !(o.max_factor > o.step_fraction) ||
      !std::isfinite(o.step_fraction + o.resolution_fraction + o.max_factor)) {
    throw std::invalid_argument(
        "--step, --resolution, --max-factor: need 0 < resolution <= step < max-factor");
  }
}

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
  const mujoco::Robot robot(config);
  const control::Preset preset =
      sim::FindPreset(robot, a.preset);
  sim::PushTrial trial;
  trial.kind = sim::ParsePushKind(a.kind);
  trial.direction = sim::ParseDirection(a.direction);
  trial.duration = ParseDuration(a.duration);
  trial.body = a.body;
  FillTrialScenario(a.limit, &trial);
  const sim::PushLimitResult r = sim::MeasurePushLimit(robot, preset, trial, a.limit.options);
  std::fputs(sim::ToText(r).c_str(), stdout);
  if (!a.json.empty()) {
    const std::string text = sim::ToJson(r) + "\n";
    if (a.json == "-") {
      std::fputs(text.c_str(), stdout);
    } else {
      WriteTextFile(a.json, text);
    }
  }
  return kExitOk;
}

}  // namespace

const char* kRecoveryHelp =
    "Recovered means: no fall (base below 60% of its standing height or tilted past 45 "
    "deg), no foot slid or lifted more than 1 cm, and within 3 s of the push's end the COM "
    "back within 2 cm of its target and the base within 5 deg of upright (a sustained push "
    "is held 4 s and the COM may lean into it). Each trial settles, balances 0.5 s, then "
    "pushes.";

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
