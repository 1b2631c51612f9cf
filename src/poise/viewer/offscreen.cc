#include "poise/viewer/offscreen.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>

#include "poise/viewer/render_error.h"

namespace poise::viewer {

namespace {

std::string EglError(const char* step) {
  char code[32];
  std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("cannot render offscreen: ") + step + " failed (EGL error " + code +
         "); poise needs Mesa's EGL (Debian: libegl1, libgl1-mesa-dri)";
}

}  // namespace

// Why EGL surfaceless and not OSMesa: Debian's Mesa ships the surfaceless platform with
// llvmpipe, it needs no X server, and its context exposes the same desktop GL that
// MuJoCo's renderer loads through libOpenGL, so one code path serves CI and
// workstations (with a GPU, the same call picks the GPU's driver).
OffscreenGl::OffscreenGl() {
  // the surfaceless platform display, through the extension entry point (EGL 1.4 headers)
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) throw RenderError(EglError("eglGetPlatformDisplayEXT lookup"));
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) throw RenderError(EglError("the surfaceless display"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) throw RenderError(EglError("eglInitialize"));
  display_ = display;

  // a desktop-GL config with depth and stencil (MuJoCo's shadows and reflections); the
  // surfaceless platform has pbuffer configs only (the default asks for window ones)
  const EGLint attributes[] = {EGL_RED_SIZE,        8,  EGL_GREEN_SIZE,   8,
                               EGL_BLUE_SIZE,       8,  EGL_ALPHA_SIZE,   8,
                               EGL_DEPTH_SIZE,      24, EGL_STENCIL_SIZE, 8,
                               EGL_SURFACE_TYPE,    EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,   EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(display, attributes, &config, 1, &n) || n < 1) {
    eglTerminate(display);
    throw RenderError(EglError("eglChooseConfig"));
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    throw RenderError(EglError("eglBindAPI(OpenGL)"));
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    throw RenderError(EglError("eglCreateContext"));
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    throw RenderError(EglError("eglMakeCurrent"));
  }
  context_ = context;
}

OffscreenGl::~OffscreenGl() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
  eglReleaseThread();
}

}  // namespace poise::viewer
