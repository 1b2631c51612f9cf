#pragma once
// `poise view`: the interactive viewer. A GLFW window runs the runner in real time (or in
// slow motion) and draws it with the overlays; the mouse orbits, pans, zooms and pulls
// bodies (MuJoCo's perturbation: mjv_select, mjv_initPerturb, mjv_movePerturb,
// mjv_applyPerturbForce), keys push, pause, step, reset, switch presets and overlays.
// A script (script.h) can stand in for the person, frame by frame and deterministically.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "poise/control/preset.h"
#include "poise/sim/runner.h"
#include "poise/viewer/camera.h"
#include "poise/viewer/hud.h"
#include "poise/viewer/overlays.h"
#include "poise/viewer/script.h"

struct GLFWwindow;

namespace poise::viewer {

// The slow motion's range (wall seconds per simulated second), the keys' and the option's.
inline constexpr double kMinSlowMotion = 1.0 / 8;
inline constexpr double kMaxSlowMotion = 64;

struct ViewOptions {
  int width = 1280;             // window size, pixels
  int height = 720;
  double slow_motion = 1;       // wall seconds per sim second, kMin/kMaxSlowMotion; 1 is real time
  bool paused = false;          // start paused
  double push_magnitude = 15;   // N, of the arrow keys' 0.1 s pushes at the COM
  std::string camera = "track";
  std::vector<control::Preset> presets;  // what the number keys switch between
  // scripted session: the events run in order, each frame advancing the simulation by
  // 1/60 s / slow_motion regardless of wall time, and the viewer closes after the last
  std::vector<ScriptEvent> script;
  bool scripted = false;
  int frames = 0;               // > 0: close after this many frames (with or without script)
  std::string screenshot;       // PNG of the last frame, when given
};

// What a session did, printed by `poise view` when it closes.
struct ViewSummary {
  int frames = 0;
  double sim_time = 0;            // s
  double max_perturbation = 0;    // N, the largest mouse (or scripted drag) force applied
  std::string pulled_body;        // the last body grabbed, or empty
  double max_com_error = 0;       // m, the largest COM error seen while balancing
  int pushes = 0;                 // arrow-key pushes
  std::vector<std::string> presets_used;
  bool fell = false;
};

// Throws std::invalid_argument for bad options, RenderError when no window can be opened.
ViewSummary RunViewer(sim::Runner& runner, const ViewOptions& options);

}  // namespace poise::viewer
