// The options and helpers the `poise` subcommands share (cli.h).

#include "cli.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace poise::app {

std::string DefaultRobotConfig() {
  // from the repository root, or wherever the sources were built from
  const std::string local = "models/dodo/dodo.yaml";
  if (std::filesystem::exists(local)) return local;
  return std::string(POISE_SOURCE_DIR) + "/" + local;
}

void PrintProgress(int done, int total) {
  const int width = 30;
  const int filled = total > 0 ? width * done / total : width;
  std::fprintf(stderr, "\r  [%s%s] %d/%d", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

void AddScenarioOptions(CLI::App* cmd, ScenarioArgs* args) {
  cmd->add_option("--robot,-r", args->robot, "robot config (YAML)")
      ->default_str(DefaultRobotConfig());
  cmd->add_option("--preset,-p", args->preset,
                  "controller preset: qp (default), qp-hip, qp-step, report-pinv, report-qp; see `poise presets`");
  cmd->add_option("--duration,-t", args->duration, "simulated time, s (> 0)")
      ->default_val(args->duration);
  cmd->add_option(
      "--push", args->pushes,
      "a push, repeatable: KIND,dir=D,mag=M,start=S,dur=T[,body=B]. KIND force (N) or "
      "torque (N m); D one of x, -x, y, -y, z, -z, an angle in the horizontal plane "
      "(30deg) or a vector ax:ay:az; S start time, s; T duration, s; B a body name "
      "(default: the whole-body COM for a force, the base for a torque). "
      "Example: --push force,dir=y,mag=40,start=1,dur=0.1");
  AddFaultOption(cmd, &args->faults);
  cmd->add_option("--one-foot", args->one_foot,
                  "stand on one foot and back: FOOT[,start=S][,shift=S][,ramp=S][,lift=M]"
                  "[,lift-time=S][,hold=S][,return=yes|no]. FOOT a contact name (left, right "
                  "for Dodo). The COM target moves over FOOT's sole (shift, 1.5 s), the other "
                  "foot's load ramps to zero (ramp, 0.5 s), it rises by lift (0.03 m) in "
                  "lift-time (0.5 s), the robot stands on FOOT for hold (5 s), then the same "
                  "backwards unless return=no. start defaults to 0.5 s after the settle phase. "
                  "Example: --one-foot left,hold=30 -t 36");
}

double ImpossiblePush(const mujoco::Robot& robot, sim::PushKind kind) {
  const control::ModelScale& scale = robot.scale();
  const double weight = scale.mass * scale.gravity;
  return kMaxPushWeights * weight * (kind == sim::PushKind::kForce ? 1.0 : scale.com_height);
}

void RefuseImpossiblePushes(const mujoco::Robot& robot, const std::vector<sim::Push>& pushes) {
  for (size_t k = 0; k < pushes.size(); ++k) {
    const sim::Push& p = pushes[k];
    const bool force = p.kind == sim::PushKind::kForce;
    const double limit = ImpossiblePush(robot, p.kind);
    if (p.magnitude > limit) {
      throw std::invalid_argument(fmt::format(
          "push {}: {} {:g} {} is more than {:g} times the robot's weight{} ({:.4g} {}): no "
          "balance question, refused as impossible",
          k + 1, force ? "force" : "torque", p.magnitude, force ? "N" : "N m", kMaxPushWeights,
          force ? "" : " times its COM height", limit, force ? "N" : "N m"));
    }
  }
}

Scenario LoadScenario(const ScenarioArgs& a) {
  const config::RobotConfig config =
      config::LoadRobotConfig(a.robot.empty() ? DefaultRobotConfig() : a.robot);
  Scenario s;
  s.robot = std::make_unique<mujoco::Robot>(config);
  // the robot's presets: the config's, with the gains derived from the model
  s.preset = sim::FindPreset(*s.robot, a.preset);
  s.options.duration = a.duration;
  for (const std::string& spec : a.pushes) s.options.pushes.push_back(sim::ParsePush(spec));
  RefuseImpossiblePushes(*s.robot, s.options.pushes);
  s.options.faults = ParseFaults(a.faults);
  if (!a.one_foot.empty()) s.options.one_foot = sim::ParseOneFootStance(a.one_foot);
  sim::RequireStepLongPhases(s.options.one_foot, s.robot->info().timestep);
  return s;
}

std::vector<std::string> SplitListOption(const std::string& option,
                                         const std::vector<std::string>& values) {
  // split here, not by CLI11's delimiter, which drops an empty item without a word
  std::vector<std::string> items;
  for (const std::string& value : values) {
    const std::vector<std::string> split = sim::SplitFields(value, ',');
    for (const std::string& item : split) {
      if (item.empty()) {
        throw std::invalid_argument(option + " '" + value + "': an empty item in the list");
      }
      items.push_back(item);
    }
    if (split.empty()) throw std::invalid_argument(option + " '': an empty item in the list");
  }
  return items;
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
  // the trial holds the stance until its end, without a return: those fields are its own
  for (const std::string& field : sim::SplitFields(a.one_foot, ',')) {
    const std::string key = field.substr(0, field.find('='));
    if (key == "hold" || key == "return") {
      throw std::invalid_argument("--one-foot '" + a.one_foot + "': " + key +
                                  "= is the push trial's own (it holds the stance to its end)");
    }
  }
  if (!a.one_foot.empty()) trial->one_foot = sim::ParseOneFootStance(a.one_foot);
}

void AddFaultOption(CLI::App* cmd, std::vector<std::string>* specs) {
  cmd->add_option("--fault", *specs,
                  std::string("a fault of the simulated world, repeatable: NAME=VALUE with ") +
                      sim::FaultHelp());
}

void AddJobsOption(CLI::App* cmd, int* jobs) {
  cmd->add_option("--jobs,-j", *jobs,
                  fmt::format("worker threads (0 = all cores, at most {})", sim::kMaxSweepWorkers))
      ->default_val(0)
      ->check(CLI::Range(0, sim::kMaxSweepWorkers));
}

sim::Faults ParseFaults(const std::vector<std::string>& specs) {
  sim::Faults f;
  std::set<std::string> seen;
  for (const std::string& s : specs) {
    const std::string name = s.substr(0, s.find('='));
    if (!seen.insert(name).second) {
      throw std::invalid_argument("--fault " + name + " given twice ('" + s + "')");
    }
    sim::ParseFault(s, &f);
  }
  if (seen.count("payload-offset") && !(f.payload_mass > 0)) {
    throw std::invalid_argument("--fault payload-offset: places a payload; give payload=KG too");
  }
  return f;
}

void RefuseClashingFiles(const std::vector<NamedFile>& outputs,
                         const std::vector<NamedFile>& inputs) {
  namespace fs = std::filesystem;
  const auto resolved = [](const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
    return ec ? fs::absolute(path).lexically_normal() : p;
  };
  const auto is_device = [](const std::string& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    return !ec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& out = outputs[i];
    if (out.path.empty() || out.path == "-" || is_device(out.path)) continue;
    const fs::path p = resolved(out.path);
    for (const NamedFile& in : inputs) {
      if (!in.path.empty() && resolved(in.path) == p) {
        throw std::invalid_argument(out.role + " '" + out.path + "' is " + in.role +
                                    ": writing it would destroy the input");
      }
    }
    for (size_t j = i + 1; j < outputs.size(); ++j) {
      if (!outputs[j].path.empty() && outputs[j].path != "-" && resolved(outputs[j].path) == p) {
        throw std::invalid_argument(out.role + " and " + outputs[j].role + " name the same file '" +
                                    out.path + "'");
      }
    }
  }
}

std::vector<NamedFile> RobotInputs(const config::RobotConfig& config) {
  return {{"the robot config", config.config_path}, {"the robot's model", config.model_path}};
}

void RequireFileName(const std::string& option, const std::string& path) {
  if (path.empty() || path == "-" || path.back() == '/') {
    throw std::invalid_argument(option + " '" + path + "': expected the name of a file");
  }
}

void ValidateLimitOptions(const sim::PushLimitOptions& o) {
  if (!(o.step_fraction > 0) || !(o.resolution_fraction > 0) ||
      o.resolution_fraction > o.step_fraction || !(o.max_factor > o.step_fraction) ||
      !std::isfinite(o.step_fraction + o.resolution_fraction + o.max_factor)) {
    throw std::invalid_argument(
        "--step, --resolution, --max-factor: need 0 < resolution <= step < max-factor");
  }
  if (o.resolution_fraction < kMinSearchResolution) {
    throw std::invalid_argument(fmt::format(
        "--resolution {:g}: at least {:g} of the bound (a finer bracket is below what a push "
        "trial can tell apart)",
        o.resolution_fraction, kMinSearchResolution));
  }
  if (o.max_factor > kMaxSearchFactor || o.max_factor / o.step_fraction > kMaxScanSteps) {
    throw std::invalid_argument(fmt::format(
        "--max-factor {:g} with --step {:g}: the scan may go to at most {:g} times the bound, "
        "in at most {} steps",
        o.max_factor, o.step_fraction, kMaxSearchFactor, kMaxScanSteps));
  }
}

const char* kRecoveryHelp =
    "Recovered means: no fall (base below 60% of its standing height or tilted past 45 "
    "deg), no foot slid or lifted more than 1 cm, and within 3 s of the push's end the COM "
    "back within 2 cm of its target and the base within 5 deg of upright (a sustained push "
    "is held 4 s and the COM may lean into it). A preset that steps (qp-step) recovers by "
    "the stepping criterion instead: no fall, no planted foot slid more than 1 cm from where "
    "it touched down, no contact between the legs, at most 2 steps, and 3 s after the push "
    "the COM slower than 2 cm/s with the capture point inside the polygon of the soles on "
    "the ground; it also reports the one-step bound (docs/push_bounds.md). Each trial "
    "settles, balances 0.5 s, then pushes.";

}  // namespace poise::app
