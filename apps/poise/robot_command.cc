// `poise robot check` and `poise robot init`.

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/mujoco/robot_check.h"
#include "poise/config/robot_config.h"
#include "poise/sim/contact_creep.h"

namespace poise::app {

namespace {

struct InitArgs {
  std::string model;
  std::string out;
  bool force = false;
};

int Check(const std::string& path) {
  const config::RobotConfig config = config::LoadRobotConfig(path);
  mujoco::RobotReport report = mujoco::CheckRobot(config);
  // the creep is measured by balancing the robot: only when nothing keeps it from that
  if (report.problems.empty()) sim::ReportCreep(mujoco::Robot(config), &report);
  for (const mujoco::ReportLine& l : report.derived) fmt::print("{}: {}\n", l.label, l.value);
  for (const mujoco::Finding& n : report.notes) fmt::print("note: {}\n", n.message);
  for (const mujoco::Finding& p : report.problems) fmt::print("problem: {}\n", p.message);
  if (!report.problems.empty()) {
    fmt::print("refused: poise cannot balance this robot ({} problem{})\n", report.problems.size(),
               report.problems.size() == 1 ? "" : "s");
    return kExitFailure;
  }
  fmt::print("ok: poise can balance this robot\n");
  return kExitOk;
}

int Init(const InitArgs& a) {
  namespace fs = std::filesystem;
  // the model as the config will name it: relative to the config's folder
  std::string ref = fs::absolute(a.model).lexically_normal().string();
  if (!a.out.empty()) {
    const fs::path dir = fs::absolute(a.out).parent_path();
    ref = fs::absolute(a.model).lexically_normal().lexically_relative(dir).string();
  }
  if (!a.out.empty()) {
    RequireFileName("--output", a.out);
    RefuseClashingFiles({{"--output", a.out}}, {{"the model", a.model}});
  }
  const std::string yaml = mujoco::InitialConfig(a.model, ref);
  // the config as every command will load it: one that does not load is said so (exit 1)
  std::string load_error;
  try {
    const std::string as = a.out.empty() ? (fs::current_path() / "robot.yaml").string() : a.out;
    const mujoco::Robot robot(config::ParseRobotConfig(yaml, as));
  } catch (const std::exception& e) {
    load_error = e.what();
  }
  if (a.out.empty()) {
    std::fputs(yaml.c_str(), stdout);
  } else {
    if (fs::exists(a.out) && !a.force) {
      throw std::runtime_error("'" + a.out + "' exists (use --force to overwrite)");
    }
    io::WriteTextFile(a.out, yaml);
    if (load_error.empty()) {
      fmt::print("wrote {}; check it with: poise robot check {}\n", a.out, a.out);
    } else {
      fmt::print("wrote {}, which does not load as written: edit it, then check it with: poise "
                 "robot check {}\n", a.out, a.out);
    }
  }
  if (load_error.empty()) return kExitOk;
  std::fprintf(stderr, "poise: the config does not load as written, edit it: %s\n",
               load_error.c_str());
  return kExitFailure;
}

}  // namespace

void AddRobotCommand(CLI::App& app, std::function<int()>* action) {
  CLI::App* robot = app.add_subcommand(
      "robot", "Robot configs: check what poise derives from a model and config, or write a "
               "first config for a new model.");
  robot->require_subcommand(1);

  auto config = std::make_shared<std::string>();
  CLI::App* check = robot->add_subcommand(
      "check",
      "Load the model and config and report what poise derived (mass, COM height, contacts "
      "and soles, support polygon, actuated/passive/coupled joints, torque limits, the static "
      "torques that hold the keyframe, the qp gains and which were derived) and every "
      "problem that keeps poise from balancing it; then, if there is none, balances it under "
      "a steady push of 5% of its weight and reports how fast its feet creep (MuJoCo's soft "
      "friction). Exit code 1 when there is a problem, 2 when the config or model does not "
      "load.");
  check->add_option("config", *config, "robot config (YAML)")->required();
  check->callback([config, action]() { *action = [config]() { return Check(*config); }; });

  auto args = std::make_shared<InitArgs>();
  CLI::App* init = robot->add_subcommand(
      "init",
      "Write a first robot config for a MuJoCo model: the free joint's body as base, the "
      "first keyframe, the torque motors, and as feet the lowest collision geoms of two "
      "separate leaf chains (left = the base's +y side). Review it, then run `poise robot "
      "check` on it.");
  init->add_option("model", args->model, "MuJoCo model (MJCF)")->required();
  init->add_option("--output,-o", args->out, "write the config to this file (default: stdout)");
  init->add_flag("--force,-f", args->force, "overwrite the output file");
  init->callback([args, action]() { *action = [args]() { return Init(*args); }; });
}

}  // namespace poise::app
