#pragma once
// Renders one frame of a runner's simulation with MuJoCo's visualisation: the model
// (mjv_updateScene), the balance overlays, the status and help text and the live figures.
// Shared by the window and the headless recorder; needs an OpenGL context current on the
// calling thread for its whole life.

#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "poise/sim/balance_picture.h"
#include "poise/sim/runner.h"
#include "poise/viewer/figures.h"
#include "poise/viewer/hud.h"
#include "poise/viewer/overlays.h"

namespace poise::viewer {

// The font scale (mjtFontScale) for frames of this height: 150% from 600 pixels up, 100%
// from 360, 50% below, so the status text keeps to about a third of the frame.
int FontScaleFor(int height);

// Narrower frames than this (pixels) leave out the live figures: their tick labels would
// run into each other.
inline constexpr int kMinFigureFrameWidth = 640;

class SceneRenderer {
 public:
  // offscreen_width/height: the largest frame read back offscreen (the model's own offscreen
  // size is raised to it). font_scale: one of mjtFontScale.
  SceneRenderer(const sim::Runner& runner, int offscreen_width, int offscreen_height,
                int font_scale);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Builds the scene of the runner's current state with the overlays, samples the figures,
  // and draws everything into the viewport of the current buffer. pert may be null.
  void Draw(sim::Runner& runner, const sim::BalancePicture& pic, const OverlayFlags& flags,
            const SessionStatus& session, const mjvPerturb* pert, const mjrRect& viewport);
  // Renders into MuJoCo's offscreen buffer (headless) rather than the window's.
  void UseOffscreen();
  // The viewport's pixels, rows bottom-up (width * height * 3 bytes).
  void ReadPixels(const mjrRect& viewport, unsigned char* rgb);

  mjvCamera* camera() { return &camera_; }
  const mjvOption& option() const { return option_; }
  const mjvScene& scene() const { return scene_; }
  LiveFigures& figures() { return figures_; }

 private:
  mjvCamera camera_;
  mjvOption option_;
  mjvScene scene_;
  mjrContext context_;
  LiveFigures figures_;
  double last_sample_time_ = -1;
};

}  // namespace poise::viewer
