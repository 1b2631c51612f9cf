// `poise record`: the scenario of `poise run` rendered headless into an MP4 and/or PNG
// frames.

#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <memory>
#include <string>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/viewer/recorder.h"
#include "poise/viewer/render_error.h"

namespace poise::app {

namespace {

struct RecordArgs {
  ScenarioArgs scenario;
  viewer::RecordOptions record;
  std::string hide;
  bool quiet = false;
};

int Record(const RecordArgs& a) {
  Scenario scenario = LoadScenario(a.scenario);
  if (!a.record.video.empty()) {
    RequireFileName("--output", a.record.video);
    const std::string ext = std::filesystem::path(a.record.video).extension().string();
    std::error_code ec;
    const auto st = std::filesystem::status(a.record.video, ec);
    const bool file = !std::filesystem::exists(st) || std::filesystem::is_regular_file(st);
    if (file && ext != ".mp4" && ext != ".MP4") {
      throw std::invalid_argument("--output '" + a.record.video +
                                  "': the video is an MP4; name it NAME.mp4 (PNG frames: --frames-dir)");
    }
  }
  if (!a.record.frames_dir.empty()) {
    // the frames (and the clearing of an earlier recording's) must spare the inputs
    for (const NamedFile& in : RobotInputs(scenario.robot->config())) {
      const std::filesystem::path p = std::filesystem::absolute(in.path).lexically_normal();
      const std::filesystem::path dir =
          std::filesystem::absolute(a.record.frames_dir).lexically_normal();
      std::error_code ec;
      if (viewer::IsFrameFileName(p.filename().string()) &&
          std::filesystem::equivalent(p.parent_path(), dir, ec)) {
        throw std::invalid_argument("--frames-dir '" + a.record.frames_dir + "' holds " + in.role +
                                    " '" + in.path + "' under a frame's name: the recording "
                                    "would overwrite or remove it");
      }
    }
  }
  RefuseClashingFiles({{"--output", a.record.video}, {"--frames-dir", a.record.frames_dir}},
                      RobotInputs(scenario.robot->config()));
  // the video shows a fall to the end of the requested duration
  scenario.options.stop_on_fall = false;
  sim::Runner runner(*scenario.robot, scenario.preset, scenario.options);
  viewer::RecordOptions options = a.record;
  if (!a.hide.empty()) viewer::HideOverlays(a.hide, &options.overlays);
  viewer::ValidateRecordOptions(options);
  // a dying ffmpeg must surface as an error from the write, not kill poise
  std::signal(SIGPIPE, SIG_IGN);
  viewer::RecordResult r;
  try {
    r = viewer::Record(runner, options);
  } catch (const viewer::RenderError& e) {
    std::fprintf(stderr, "poise: error: %s\n", e.what());
    return kExitNoRendering;
  }
  if (r.summary.simulation_reset_time >= 0) {
    // as `run`: the text says where, and no video or frames were written
    if (!a.quiet) std::fputs(sim::ToText(r.summary).c_str(), stdout);
    std::fprintf(stderr,
                 "poise: error: the simulation went unstable at %.3f s (MuJoCo reset its data or "
                 "the state stopped being finite); the recording stopped there, nothing written\n",
                 r.summary.simulation_reset_time);
    return kExitMujocoError;
  }
  if (!a.quiet) {
    fmt::print("record: {} frames at {} fps, {}x{}, {:.3f} s of simulation\n", r.frames,
               a.record.fps, a.record.width, a.record.height, r.frames / double(a.record.fps));
    std::fputs(sim::ToText(r.summary).c_str(), stdout);
    if (!a.record.video.empty()) fmt::print("video: {}\n", a.record.video);
    if (!a.record.frames_dir.empty()) fmt::print("frames: {}/frame_*.png\n", a.record.frames_dir);
  }
  return kExitOk;
}

}  // namespace

void AddRecordCommand(CLI::App& app, std::function<int()>* action) {
  auto args = std::make_shared<RecordArgs>();
  args->record.overlays.help_hint = false;  // no keys in a video
  CLI::App* cmd = app.add_subcommand(
      "record",
      "Render a scenario (the options of `poise run`) headless, with no display (EGL, "
      "Mesa), with the viewer's overlays, into an MP4 (through ffmpeg) and/or PNG frames. "
      "Frame k shows the simulation at t = k / fps; round(duration * fps) frames.");
  AddScenarioOptions(cmd, &args->scenario);
  cmd->add_option("--output,-o", args->record.video, "MP4 file to write (needs ffmpeg on PATH)");
  cmd->add_option("--frames-dir", args->record.frames_dir,
                  "folder for PNG frames frame_00000.png, ... (created if missing; they are "
                  "rendered into <folder>.incomplete and replace an earlier recording's frames "
                  "there once the recording is complete)");
  cmd->add_option("--width", args->record.width, "pixels (even for an MP4)")->default_val(1280);
  cmd->add_option("--height", args->record.height, "pixels (even for an MP4)")->default_val(720);
  cmd->add_option("--fps", args->record.fps, "frames per simulated second")->default_val(30);
  cmd->add_option("--camera", args->record.camera,
                  "track (follow the robot), fixed, or the name of a camera in the model")
      ->default_val("track");
  cmd->add_option("--hide", args->hide,
                  "overlays to leave out, comma-separated: com, polygon, forces, cop, capture, "
                  "text, figures");
  cmd->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  cmd->callback([args, action]() { *action = [args]() { return Record(*args); }; });
}

}  // namespace poise::app
