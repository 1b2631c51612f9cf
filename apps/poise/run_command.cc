// `poise run` and `poise presets`.

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/control/preset_fields.h"
#include "poise/mujoco/robot.h"
#include "poise/config/robot_config.h"
#include "poise/sim/csv_log.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"

namespace poise::app {

namespace {

struct RunArgs {
  ScenarioArgs scenario;
  std::string log;
  int log_every = 1;
  bool log_no_timing = false;
  std::string summary;
  bool quiet = false;
};

int Run(const RunArgs& a) {
  const Scenario scenario = LoadScenario(a.scenario);
  if (!a.log.empty()) RequireFileName("--log", a.log);
  if (a.log.empty() && (a.log_every != 1 || a.log_no_timing)) {
    throw std::invalid_argument("--log-every and --log-no-timing shape the log: give --log FILE");
  }
  if (!a.summary.empty()) RequireFileName("--summary", a.summary);
  RefuseClashingFiles({{"--log", a.log}, {"--summary", a.summary}},
                      RobotInputs(scenario.robot->config()));
  const sim::RunOptions& options = scenario.options;
  sim::Runner runner(*scenario.robot, scenario.preset, options);

  std::unique_ptr<sim::CsvLog> log;
  if (!a.log.empty()) log = std::make_unique<sim::CsvLog>(a.log, runner, a.log_every, !a.log_no_timing);
  const sim::RunSummary summary = runner.Run([&](const sim::Runner& r) {
    if (log) log->Write(r);
  });
  if (log) log->Close();  // a failed flush (a full disk) is an error, not a log
  const std::string json = sim::ToJson(summary);
  if (!a.summary.empty()) io::WriteTextFile(a.summary, json + "\n");
  if (!a.quiet) {
    std::fputs(sim::ToText(summary).c_str(), stdout);
    if (options.faults.Any()) std::printf("faults: %s\n", sim::ToString(options.faults).c_str());
    if (!a.log.empty()) std::printf("log: %s\n", a.log.c_str());
    if (!a.summary.empty()) std::printf("summary: %s\n", a.summary.c_str());
  }
  if (summary.simulation_reset_time >= 0) {
    std::fprintf(stderr,
                 "poise: error: the simulation went unstable at %.3f s (MuJoCo reset its data or "
                 "the state stopped being finite); the run stopped there\n",
                 summary.simulation_reset_time);
    return kExitMujocoError;
  }
  return kExitOk;
}

}  // namespace

void AddRunCommand(CLI::App& app, std::function<int()>* action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Simulate a robot balancing with a controller preset, with optional pushes; print a "
      "summary (fell or not, COM error, recovery time) and optionally write a per-tick CSV "
      "log and a JSON summary. A fall is the base below 60% of its standing height or "
      "tilted past 45 degrees; recovered means the COM back within 2 cm of its target and "
      "the base within 5 degrees, from some time after the last push to the end.");
  AddScenarioOptions(run, &args->scenario);
  run->add_option("--log", args->log, "write a per-tick CSV log to this file");
  run->add_option("--log-every", args->log_every, "log one tick in N (>= 1)")
      ->default_val(1)
      ->check(CLI::Validator(
          [](const std::string& v) {
            char* end = nullptr;
            errno = 0;
            const long long n = std::strtoll(v.c_str(), &end, 10);
            const bool whole = end != v.c_str() && *end == '\0' && errno == 0;
            return whole && n >= 1 ? std::string()
                                   : "must be a whole number >= 1, got '" + v + "'";
          },
          "INT >= 1"));
  run->add_flag("--log-no-timing", args->log_no_timing,
                "leave out the control_us column (wall time), so identical runs give byte-identical logs");
  run->add_option("--summary", args->summary, "write the JSON summary to this file");
  run->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  run->callback([args, action]() {
    *action = [args]() { return Run(*args); };
  });
}

void AddPresetsCommand(CLI::App& app, std::function<int()>* action) {
  auto robot = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "presets",
      "List the controller presets with their gains: the qp preset's defaults derived from "
      "the robot model's size (docs/robots.md), and the robot config's overrides.");
  cmd->add_option("--robot,-r", *robot, "robot config (YAML)")->default_str(DefaultRobotConfig());
  cmd->callback([robot, action]() {
    if (robot->empty()) *robot = DefaultRobotConfig();
    *action = [robot]() {
      // the model's derived default gains need the model
      const mujoco::Robot model(config::LoadRobotConfig(*robot));
      const config::RobotPresets presets = sim::ResolvePresets(model);
      for (const control::Preset& p : presets.presets) {
        fmt::print("{}{}\n  {}\n", p.name, p.name == presets.default_preset ? " (default)" : "",
                   p.description);
        // the preset's fields, a line per component, as the table lists them
        std::vector<std::pair<std::string, std::string>> lines;
        for (const control::PresetField& f : control::PresetFields()) {
          const std::optional<Eigen::VectorXd> v = f.get(p);
          if (!v && !f.optional) continue;  // inside a feature that is off
          if (lines.empty() || lines.back().first != f.component) lines.push_back({f.component, ""});
          std::string& line = lines.back().second;
          line += fmt::format("{}{} {}{}", line.empty() ? " " : ", ", f.name,
                              control::FormatFieldValue(f, v), v && !f.unit.empty() ? " " + f.unit : "");
        }
        for (const auto& [component, fields] : lines) fmt::print("  {}:{}\n", component, fields);
        if (p.name == control::kDefaultPreset) {
          std::string derived, set;
          for (const std::string& f : presets.derived_fields) derived += " " + f;
          for (const std::string& f : presets.set_fields) set += " " + f;
          fmt::print("  derived from the model:{}\n  set by the robot config:{}\n",
                     derived.empty() ? " (none)" : derived, set.empty() ? " (none)" : set);
        } else if (const auto it = presets.derived_by_preset.find(p.name);
                   it != presets.derived_by_preset.end()) {
          // a preset built on the default one: the fields it derives beyond the default's
          // (qp-step's stepping times and height)
          const std::vector<std::string>& base =
              presets.derived_by_preset.at(control::kDefaultPreset);
          std::string more;
          for (const std::string& f : it->second) {
            if (std::find(base.begin(), base.end(), f) == base.end()) more += " " + f;
          }
          if (!more.empty()) fmt::print("  also derived from the model:{}\n", more);
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace poise::app
