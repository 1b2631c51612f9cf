#include "poise/viewer/recorder.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "poise/io/files.h"
#include "poise/sim/balance_picture.h"
#include "poise/viewer/offscreen.h"
#include "poise/viewer/png_writer.h"
#include "poise/viewer/render_error.h"
#include "poise/viewer/scene_renderer.h"
#include "poise/viewer/video_writer.h"

namespace poise::viewer {

namespace {

// larger frames than this are refused rather than left to fail inside the GL driver
constexpr int kMaxSide = 8192;

}  // namespace

bool IsFrameFileName(const std::string& name) {
  const std::string prefix = "frame_", suffix = ".png";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return false;
  }
  for (size_t i = prefix.size(); i < name.size() - suffix.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return true;
}

void ValidateRecordOptions(const RecordOptions& o) {
  if (o.video.empty() && o.frames_dir.empty()) {
    throw std::invalid_argument("nothing to write: give -o FILE.mp4 and/or --frames-dir DIR");
  }
  if (o.width < 16 || o.height < 16 || o.width > kMaxSide || o.height > kMaxSide) {
    throw std::invalid_argument("--width/--height " + std::to_string(o.width) + "x" +
                                std::to_string(o.height) + ": each must be in 16..8192");
  }
  if (!o.video.empty() && (o.width % 2 || o.height % 2)) {
    throw std::invalid_argument("--width/--height " + std::to_string(o.width) + "x" +
                                std::to_string(o.height) + ": an MP4 needs even sizes");
  }
  if (!o.video.empty()) {
    const std::filesystem::path dir = std::filesystem::absolute(o.video).parent_path();
    if (!std::filesystem::is_directory(dir)) {
      throw io::FileError("cannot write '" + o.video + "': no folder '" + dir.string() + "'");
    }
  }
  if (o.fps < 1 || o.fps > 240) {
    throw std::invalid_argument("--fps " + std::to_string(o.fps) + ": must be in 1..240");
  }
}

RecordResult Record(sim::Runner& runner, const RecordOptions& o) {
  ValidateRecordOptions(o);
  const int frames = static_cast<int>(std::lround(runner.options().duration * o.fps));
  if (frames < 1) {
    throw std::invalid_argument(fmt::format(
        "a {:g} s run at --fps {} is shorter than one frame: nothing to record",
        runner.options().duration, o.fps));
  }
  const CameraChoice camera = ParseCamera(o.camera, runner.model());
  if (!o.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames_dir, ec);
    if (ec || !std::filesystem::is_directory(o.frames_dir)) {
      throw io::FileError("--frames-dir '" + o.frames_dir + "': cannot create it" +
                          (ec ? ": " + ec.message() : std::string()));
    }
    // the folder holds this recording's frames only: an earlier, longer one's are removed
    for (const auto& entry : std::filesystem::directory_iterator(o.frames_dir, ec)) {
      if (IsFrameFileName(entry.path().filename().string())) {
        std::filesystem::remove(entry.path(), ec);
      }
    }
  }
  // ffmpeg before the GL context: the cheaper failure first
  std::unique_ptr<VideoWriter> video;
  if (!o.video.empty()) video = std::make_unique<VideoWriter>(o.video, o.width, o.height, o.fps);
  OffscreenGl gl;
  SceneRenderer renderer(runner, o.width, o.height, FontScaleFor(o.height));
  renderer.UseOffscreen();
  InitCamera(camera, runner, renderer.camera());

  const mjrRect viewport = {0, 0, o.width, o.height};
  std::vector<unsigned char> rgb(static_cast<size_t>(o.width) * o.height * 3);
  const double dt = runner.model()->opt.timestep;
  SessionStatus session;
  RecordResult result;
  for (int k = 0; k < frames; ++k) {
    // physics up to this frame's time, t = k / fps
    const double t = static_cast<double>(k) / o.fps;
    while (runner.data()->time < t - 0.5 * dt) runner.Step();
    const sim::BalancePicture pic = sim::DescribeBalance(runner);
    renderer.Draw(runner, pic, o.overlays, session, nullptr, viewport);
    renderer.ReadPixels(viewport, rgb.data());
    if (video) video->Write(rgb.data());
    if (!o.frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05d.png", k);
      WritePng((std::filesystem::path(o.frames_dir) / name).string(), rgb.data(), o.width,
               o.height);
    }
    result.frames = k + 1;
    result.sim_time = runner.data()->time;
  }
  if (video) video->Finish();
  // the rest of the run (the last frame is 1 / fps before its end)
  while (!runner.Finished()) runner.Step();
  result.summary = runner.Summary();
  return result;
}

}  // namespace poise::viewer
