#pragma once
// `poise record`: a runner's scenario rendered headless, frame by frame at a fixed rate,
// into an MP4 and/or PNG frames, with the balance overlays.

#include <string>

#include "poise/sim/runner.h"
#include "poise/viewer/camera.h"
#include "poise/viewer/overlays.h"

namespace poise::viewer {

struct RecordOptions {
  std::string video;       // MP4 path, or empty
  std::string frames_dir;  // folder for frame_00000.png ..., or empty (made if missing)
  int width = 1280;        // pixels (even, for the MP4)
  int height = 720;
  int fps = 30;            // frames per simulated second
  std::string camera = "track";
  OverlayFlags overlays;
};

struct RecordResult {
  int frames = 0;
  double sim_time = 0;     // s, of the last frame
  sim::RunSummary summary;
};

// Throws std::invalid_argument for bad options (naming them), RenderError when there is no
// offscreen GL or no ffmpeg.
void ValidateRecordOptions(const RecordOptions& options);

// Whether a file name is a recorded frame's: frame_00012.png (frame_123456.png past 99999).
bool IsFrameFileName(const std::string& name);

// Renders round(duration * fps) frames, frame k showing the state at t = k / fps (s), and
// runs the runner to its duration. The outputs appear only once complete: the video as
// VideoWriter puts it, the frames rendered into `frames_dir.incomplete` and moved into
// frames_dir at the end (an earlier recording's frames there replaced). A simulation that
// goes unstable (summary.simulation_reset_time >= 0) ends the recording, and nothing is
// written. Throws as ValidateRecordOptions, io::FileError when an output cannot be written.
RecordResult Record(sim::Runner& runner, const RecordOptions& options);

}  // namespace poise::viewer
