// `poise robot check` and `poise robot init`.

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/mujoco/robot_check.h"
#include "poise/config/robot_config.h"
#include "poise/sim/contact_creep.h"
#include "poise/urdf/import.h"
#include "poise/io/files.h"

namespace poise::app {

namespace {

struct InitArgs {
  std::string model;
  std::string out;
  bool force = false;
  std::vector<std::string> package_paths;
  bool skip_missing_meshes = false;
  double armature = -1;
  std::vector<std::string> pose;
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

// The config as every command will load it: empty, or why it does not load.
std::string LoadError(const std::string& yaml, const std::string& as) {
  try {
    const mujoco::Robot robot(config::ParseRobotConfig(yaml, as));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// `poise robot init robot.urdf`: the scene (urdf/import.h), then its config beside it.
int InitFromUrdf(const InitArgs& a) {
  namespace fs = std::filesystem;
  urdf::ImportOptions o;
  o.urdf = a.model;
  o.output_dir = a.out;
  o.package_paths = a.package_paths;
  o.skip_missing_meshes = a.skip_missing_meshes;
  o.force = a.force;
  if (std::isnan(a.armature)) throw std::invalid_argument("--armature nan: must be a number in [0, 1e6]");
  o.armature = a.armature;
  for (const std::string& p : a.pose) {
    const size_t eq = p.find('=');
    double value = 0;
    size_t used = 0;
    try {
      value = eq == std::string::npos ? 0 : std::stod(p.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || eq == 0 || used == 0 || eq + 1 + used != p.size()) {
      throw std::invalid_argument("--pose '" + p + "': expected JOINT=VALUE (rad or m)");
    }
    o.pose.emplace_back(p.substr(0, eq), value);
  }
  const urdf::ImportReport r = urdf::ImportUrdf(o);
  std::string head = "# Imported from the URDF " + fs::absolute(a.model).lexically_normal().string() +
                     " by `poise robot init`\n# (" + fs::path(r.scene).filename().string() +
                     " beside this file is the MuJoCo scene it wrote).\n";
  // what the import did, as the config's import_notes (robot check repeats them)
  const auto quoted = [](const std::string& text) {
    std::string q = "\"";
    for (const char ch : text) {
      if (ch == '"' || ch == '\\') q += '\\';
      q += ch;
    }
    return q + "\"";
  };
  std::string notes;
  for (const std::string& n : r.notes) notes += "  - " + quoted(n) + "\n";
  for (const std::string& m : r.missing_meshes) notes += "  - " + quoted("mesh missing, geom left out: " + m) + "\n";
  for (const std::string& l : r.links_without_collision) {
    notes += "  - " + quoted("link '" + l + "' has no collision geometry left") + "\n";
  }
  if (!notes.empty()) notes = "import_notes:\n" + notes;
  std::string yaml = mujoco::InitialConfig(r.scene, fs::path(r.scene).filename().string());
  // the first line of InitialConfig's text says what wrote it: the import's lines go after it
  const size_t first = yaml.find('\n');
  yaml.insert(first == std::string::npos ? 0 : first + 1, head);
  yaml += notes;
  io::WriteTextFile(r.config, yaml);
  for (const std::string& n : r.notes) fmt::print("import: {}\n", n);
  for (const std::string& m : r.missing_meshes) fmt::print("import: mesh missing, geom left out: {}\n", m);
  for (const std::string& l : r.links_without_collision) {
    fmt::print("import: link '{}' has no collision geometry left\n", l);
  }
  fmt::print("feet: '{}' (left) and '{}' (right), with collision geometry\n", r.left_foot, r.right_foot);
  for (const std::string& l : r.leg_ends_without_collision) {
    fmt::print("warning: link '{}' ends a chain of the tree and lost its collision geometry: if it "
               "is a foot, the feet above are wrong; give it a mesh or a shape\n", l);
  }
  const std::string load_error = LoadError(yaml, r.config);
  if (load_error.empty()) {
    // how the keyframe's legs stand (poise bends straight ones: docs/robots.md, keyframe)
    for (const mujoco::ReportLine& l : mujoco::CheckRobot(config::ParseRobotConfig(yaml, r.config)).derived) {
      if (l.label == "legs at the keyframe") fmt::print("{}: {}\n", l.label, l.value);
    }
  }
  fmt::print("wrote {} and {}; check it with: poise robot check {}\n", r.scene, r.config, r.config);
  if (load_error.empty()) return kExitOk;
  std::fprintf(stderr, "poise: the config does not load as written, edit it: %s\n", load_error.c_str());
  return kExitFailure;
}

int Init(const InitArgs& a) {
  namespace fs = std::filesystem;
  io::RequireRegularFile(a.model, "model file");
  if (urdf::IsUrdf(a.model)) return InitFromUrdf(a);
  if (!a.package_paths.empty() || a.skip_missing_meshes || a.armature >= 0 || !a.pose.empty()) {
    throw std::invalid_argument("--package-path, --skip-missing-meshes, --armature and --pose are for a URDF; '" +
                                a.model + "' is not one");
  }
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
  const std::string load_error =
      LoadError(yaml, a.out.empty() ? (fs::current_path() / "robot.yaml").string() : a.out);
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
      "separate leaf chains (left = the base's +y side). Given a URDF, first write a MuJoCo "
      "scene of it (a floating base, every link kept, torque motors from the effort limits, "
      "collision geometry, a floor, a standing keyframe: docs/robots.md, From a URDF) into a "
      "folder, with the config beside it. Review it, then run `poise robot check` on it.");
  init->add_option("model", args->model, "MuJoCo model (MJCF) or URDF")->required();
  init->add_option("--output,-o", args->out,
                   "MJCF: write the config to this file (default: stdout); URDF: the folder for "
                   "the scene, its meshes and the config (default: ./<the URDF's robot name>)");
  init->add_flag("--force,-f", args->force, "overwrite the output file(s)");
  init->add_option("--package-path", args->package_paths,
                   "URDF: a folder where package://PKG/... meshes are looked for (as DIR/PKG/... "
                   "or DIR/... when DIR is named PKG; repeatable), before the URDF's own folders");
  init->add_flag("--skip-missing-meshes", args->skip_missing_meshes,
                 "URDF: go on without the collision geoms whose mesh files are missing (each is "
                 "named); otherwise a missing mesh is an error");
  init->add_option("--armature", args->armature,
                   "URDF: the armature (kg m^2) of the joints the URDF gives none; default: " +
                       fmt::format("{:g}", urdf::kArmatureShare) +
                       " of the legs' mean joint inertia; 0: none")
      ->check(CLI::Range(0.0, 1e6));
  init->add_option("--pose", args->pose,
                   "URDF: JOINT=VALUE (rad or m) for the standing keyframe instead of the zero "
                   "pose (repeatable); the robot is then lowered onto the floor");
  init->callback([args, action]() { *action = [args]() { return Init(*args); }; });
}

}  // namespace poise::app
