#include "poise/viewer/recorder.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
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

namespace fs = std::filesystem;

// larger frames than this are refused rather than left to fail inside the GL driver
constexpr int kMaxSide = 8192;

// Removes the recorded frames (frame_NNNNN.png) in `dir` but those named in `keep`; other
// files stay.
void RemoveFrames(const fs::path& dir, const std::set<std::string>& keep = {}) {
  std::error_code ec;
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (IsFrameFileName(name) && keep.count(name) == 0) frames.push_back(entry.path());
  }
  for (const fs::path& frame : frames) fs::remove(frame, ec);
}

// --frames-dir DIR while the frames are rendered: they go to DIR.incomplete beside it, and
// only a complete recording moves them into DIR (or renames the folder into place when DIR
// does not exist), so that DIR holds the earlier recording, whole, until then. A recording
// that fails removes its folder; one that is interrupted leaves it, named .incomplete.
class FrameFolder {
 public:
  // Throws io::FileError naming the option when DIR cannot take the frames.
  explicit FrameFolder(const std::string& option) : option_(option) {
    fs::path dir(option);
    if (!dir.has_filename()) dir = dir.parent_path();  // "fr/"
    dir_ = dir;
    staging_ = dir.string() + ".incomplete";
    std::error_code ec;
    const fs::file_status st = fs::status(dir_, ec);
    if (fs::exists(st) && !fs::is_directory(st)) Fail("it is not a folder");
    if (dir_.has_parent_path()) {
      fs::create_directories(dir_.parent_path(), ec);
      if (ec) Fail("cannot create it: " + ec.message());
    }
    // the frames will be moved into an existing DIR: it must take new files
    if (fs::exists(st)) io::RequireWritable((dir_ / "frame_00000.png").string());
    // what an interrupted recording left: its frames go; anything else there is not ours
    if (fs::exists(fs::symlink_status(staging_, ec))) {
      if (fs::is_directory(fs::symlink_status(staging_, ec))) RemoveFrames(staging_);
      if (!fs::remove(staging_, ec) || ec) {
        Fail("'" + staging_.string() + "', where the frames are rendered, is in the way (" +
             (ec ? ec.message() : std::string("not empty")) + ")");
      }
    }
    if (!fs::create_directory(staging_, ec) || ec) Fail("cannot create it: " + ec.message());
  }
  ~FrameFolder() {
    if (placed_) return;
    RemoveFrames(staging_);
    std::error_code ec;
    fs::remove(staging_, ec);
  }
  FrameFolder(const FrameFolder&) = delete;
  FrameFolder& operator=(const FrameFolder&) = delete;

  std::string FramePath(int k) const {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", k);
    return (staging_ / name).string();
  }
  // The complete recording into DIR: the folder renamed, or each frame moved over the
  // earlier one of its name and the earlier recording's other frames removed.
  void Place() {
    std::error_code ec;
    if (!fs::exists(dir_, ec)) {
      fs::rename(staging_, dir_, ec);
      if (ec) Fail("cannot move the frames in: " + ec.message());
      placed_ = true;
      return;
    }
    std::set<std::string> moved;
    std::vector<fs::path> frames;
    for (const auto& entry : fs::directory_iterator(staging_, ec)) frames.push_back(entry.path());
    for (const fs::path& frame : frames) {
      fs::rename(frame, dir_ / frame.filename(), ec);
      if (ec) Fail("cannot move the frames in: " + ec.message());
      moved.insert(frame.filename().string());
    }
    RemoveFrames(dir_, moved);
    fs::remove(staging_, ec);
    placed_ = true;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw io::FileError("--frames-dir '" + option_ + "': " + why);
  }
  std::string option_;
  fs::path dir_, staging_;
  bool placed_ = false;
};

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
  std::unique_ptr<FrameFolder> folder;
  if (!o.frames_dir.empty()) folder = std::make_unique<FrameFolder>(o.frames_dir);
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
  // a simulation that went unstable (MuJoCo reset it) ends the runner: no frame shows it
  const auto unstable = [&runner] {
    return runner.Finished() && runner.Summary().simulation_reset_time >= 0;
  };
  for (int k = 0; k < frames; ++k) {
    // physics up to this frame's time, t = k / fps
    const double t = static_cast<double>(k) / o.fps;
    while (runner.data()->time < t - 0.5 * dt && !runner.Finished()) runner.Step();
    if (unstable()) break;
    const sim::BalancePicture pic = sim::DescribeBalance(runner);
    renderer.Draw(runner, pic, o.overlays, session, nullptr, viewport);
    renderer.ReadPixels(viewport, rgb.data());
    if (video) video->Write(rgb.data());
    if (folder) WritePng(folder->FramePath(k), rgb.data(), o.width, o.height);
    result.frames = k + 1;
    result.sim_time = runner.data()->time;
  }
  // the rest of the run (the last frame is 1 / fps before its end)
  while (!runner.Finished()) runner.Step();
  result.summary = runner.Summary();
  // a recording of an unstable simulation is no recording: nothing is put in place
  if (result.summary.simulation_reset_time >= 0) return result;
  if (video) video->Finish();
  if (folder) folder->Place();
  return result;
}

}  // namespace poise::viewer
