#pragma once
// A headless OpenGL context for rendering without a display: EGL on Mesa's surfaceless
// platform. MuJoCo renders into its own offscreen framebuffer (mjFB_OFFSCREEN), so the
// context needs no surface at all.

namespace poise::viewer {

class OffscreenGl {
 public:
  // Creates the context and makes it current on this thread. Throws RenderError saying
  // which EGL step failed.
  OffscreenGl();
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace poise::viewer
