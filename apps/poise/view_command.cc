// `poise view`: the interactive viewer on the same scenario options as `poise run`.

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/config/robot_config.h"
#include "poise/viewer/render_error.h"
#include "poise/viewer/viewer.h"

namespace poise::app {

namespace {

struct ViewArgs {
  ScenarioArgs scenario;
  viewer::ViewOptions view;
  std::string script;
};

int View(ViewArgs& a) {
  Scenario scenario = LoadScenario(a.scenario);
  const double impossible = ImpossiblePush(*scenario.robot, sim::PushKind::kForce);
  if (a.view.push_magnitude > impossible) {
    throw std::invalid_argument(fmt::format(
        "--push-mag {:g}: more than {:g} times the robot's weight ({:.4g} N), refused as impossible",
        a.view.push_magnitude, kMaxPushWeights, impossible));
  }
  // the viewer shows falls too: the run goes on to its duration (and then stays put)
  scenario.options.stop_on_fall = false;
  sim::Runner runner(*scenario.robot, scenario.preset, scenario.options);
  a.view.presets = sim::ResolvePresets(*scenario.robot).presets;  // with the derived gains
  if (!a.script.empty()) {
    a.view.script = viewer::LoadScript(a.script);
    a.view.scripted = true;
  }
  // screenshots (several may name one file: each replaces the last) spare the inputs
  std::vector<NamedFile> inputs = RobotInputs(scenario.robot->config());
  if (!a.script.empty()) inputs.push_back({"the script", a.script});
  std::vector<NamedFile> shots;
  if (!a.view.screenshot.empty()) shots.push_back({"--screenshot", a.view.screenshot});
  for (const viewer::ScriptEvent& e : a.view.script) {
    if (e.kind == viewer::ScriptEvent::Kind::kScreenshot) shots.push_back({"a script's screenshot", e.path});
  }
  for (const NamedFile& shot : shots) RefuseClashingFiles({shot}, inputs);
  viewer::ViewSummary s;
  try {
    s = viewer::RunViewer(runner, a.view);
  } catch (const viewer::RenderError& e) {
    std::fprintf(stderr, "poise: error: %s\n", e.what());
    return kExitNoRendering;
  }
  std::string presets;
  for (const std::string& p : s.presets_used) presets += (presets.empty() ? "" : ", ") + p;
  fmt::print("view: {} frames, sim time {:.3f} s, presets {}\n", s.frames, s.sim_time, presets);
  fmt::print("view: largest mouse force {:.2f} N{}, {} key pushes, largest COM error {:.2f} mm, {}\n",
             s.max_perturbation, s.pulled_body.empty() ? "" : " (on " + s.pulled_body + ")",
             s.pushes, 1e3 * s.max_com_error, s.fell ? "fell" : "did not fall");
  if (!a.view.screenshot.empty()) fmt::print("screenshot: {}\n", a.view.screenshot);
  const double reset = runner.Summary().simulation_reset_time;
  if (reset >= 0) {
    std::fprintf(stderr,
                 "poise: error: the simulation went unstable at %.3f s (MuJoCo reset its data or "
                 "the state stopped being finite); it stopped there\n", reset);
    return kExitMujocoError;
  }
  return kExitOk;
}

}  // namespace

void AddViewCommand(CLI::App& app, std::function<int()>* action) {
  auto args = std::make_shared<ViewArgs>();
  args->scenario.duration = 3600;  // an hour: the viewer is usually closed before
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Watch a robot balance in a window (MuJoCo's rendering, GLFW): the same scenario "
      "options as `poise run`, in real time or slow motion, with overlays (COM, support "
      "polygon, planned and measured contact forces, centres of pressure, capture point), "
      "live figures and a status text. Push with the arrow keys or pull a body with Ctrl + "
      "right drag; F1 lists every key (docs/viewer.md).");
  AddScenarioOptions(cmd, &args->scenario);
  cmd->add_option("--slow-motion", args->view.slow_motion,
                  "wall seconds per simulated second, 1/8 to 64 as the - and = keys allow "
                  "(1 = real time, 4 = four times slower)")
      ->default_val(1.0);
  cmd->add_flag("--paused", args->view.paused, "start paused (Space runs, N steps)");
  cmd->add_option("--push-mag", args->view.push_magnitude,
                  "N, of the arrow keys' 0.1 s pushes at the COM")
      ->default_val(15.0);
  cmd->add_option("--camera", args->view.camera, "track (follow the robot), fixed, or a model camera")
      ->default_val("track");
  cmd->add_option("--width", args->view.width, "window width, pixels")->default_val(1280);
  cmd->add_option("--height", args->view.height, "window height, pixels")->default_val(720);
  cmd->add_option("--script", args->script,
                  "scripted input, one event a line: key NAME | drag body=B dx=X dy=Y frames=N "
                  "[horizontal] [twist] | wait N | screenshot FILE | quit; each frame then "
                  "stands for 1/60 s of wall time: it advances 1/60 s of simulation divided "
                  "by the slow motion, whatever the wall clock does");
  cmd->add_option("--frames", args->view.frames,
                  "close after this many frames; each then stands for 1/60 s of wall time: "
                  "it advances 1/60 s of simulation divided by the slow motion")
      ->default_val(0);
  cmd->add_option("--screenshot", args->view.screenshot, "write a PNG of the last frame");
  cmd->callback([args, action]() { *action = [args]() { return View(*args); }; });
}

}  // namespace poise::app
