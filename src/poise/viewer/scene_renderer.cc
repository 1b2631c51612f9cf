#include "poise/viewer/scene_renderer.h"

#include <algorithm>

#include "poise/viewer/render_error.h"

namespace poise::viewer {

namespace {

std::vector<std::string> FootNames(const sim::Runner& runner) {
  std::vector<std::string> names;
  for (const control::ContactInfo& c : runner.robot().info().contacts) names.push_back(c.name);
  return names;
}

// geoms for the model plus the overlays (a few dozen) and MuJoCo's own decor
constexpr int kMaxGeoms = 2000;

}  // namespace

int FontScaleFor(int height) {
  if (height >= 600) return mjFONTSCALE_150;
  if (height >= 360) return mjFONTSCALE_100;
  return mjFONTSCALE_50;
}

SceneRenderer::SceneRenderer(const sim::Runner& runner, int offscreen_width, int offscreen_height,
                             int font_scale)
    : figures_(FootNames(runner)) {
  const mjModel* m = runner.model();
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, kMaxGeoms);
  // the offscreen buffer's size is read from the model: a copy with the size asked for
  mjModel* sized = mj_copyModel(nullptr, m);
  if (!sized) throw RenderError("cannot copy the model for rendering");
  sized->vis.global.offwidth = std::max(offscreen_width, m->vis.global.offwidth);
  sized->vis.global.offheight = std::max(offscreen_height, m->vis.global.offheight);
  mjr_makeContext(sized, &context_, font_scale);
  mj_deleteModel(sized);
  if (!context_.offFBO && !context_.offFBO_r) {
    mjv_freeScene(&scene_);
    mjr_freeContext(&context_);
    throw RenderError("MuJoCo could not create its OpenGL render context");
  }
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::UseOffscreen() {
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("the OpenGL context has no offscreen framebuffer");
  }
}

void SceneRenderer::Draw(sim::Runner& runner, const sim::BalancePicture& pic,
                         const OverlayFlags& flags, const SessionStatus& session,
                         const mjvPerturb* pert, const mjrRect& viewport) {
  // the model, then the overlays on top of its geoms
  mjv_updateScene(runner.model(), runner.mutable_data(), &option_, pert, &camera_, mjCAT_ALL,
                  &scene_);
  AddBalanceOverlays(pic, flags, &scene_);
  mjr_render(viewport, &scene_, &context_);

  // figures: one sample per new sim time, stacked in the right third
  const double t = runner.data()->time;
  if (t < last_sample_time_) figures_.Clear();
  if (t != last_sample_time_) figures_.Add(t, pic);
  last_sample_time_ = t;
  // the help, when shown, takes the place of the status text and the figures
  if (flags.help) {
    const std::vector<TextBlock> help = HelpText();
    const int corners[2] = {mjGRID_TOPLEFT, mjGRID_BOTTOMLEFT};
    for (size_t i = 0; i < help.size() && i < 2; ++i) {
      mjr_overlay(mjFONT_NORMAL, corners[i], viewport, help[i].titles.c_str(),
                  help[i].values.c_str(), &context_);
    }
    return;
  }
  if (flags.figures && viewport.width >= kMinFigureFrameWidth) {
    const int w = viewport.width / 3, h = std::min(viewport.height * 9 / 10, w * 2);
    const mjrRect rect = {viewport.left + viewport.width - w, viewport.bottom, w, h};
    figures_.Draw(rect, context_);
  }
  if (flags.text) {
    const TextBlock s = StatusText(runner, pic, session);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, s.titles.c_str(), s.values.c_str(),
                &context_);
  }
  if (flags.text && flags.help_hint) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, "F1", "help", &context_);
  }
}

void SceneRenderer::ReadPixels(const mjrRect& viewport, unsigned char* rgb) {
  mjr_readPixels(rgb, nullptr, viewport, &context_);
}

}  // namespace poise::viewer
