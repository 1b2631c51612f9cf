#include "poise/viewer/window.h"

#include <GLFW/glfw3.h>

#include "poise/viewer/render_error.h"

namespace poise::viewer {

namespace {

// GLFW reports why a call failed through this callback only
std::string g_last_glfw_error;

void RememberGlfwError(int /*code*/, const char* description) {
  g_last_glfw_error = description ? description : "unknown GLFW error";
}

constexpr const char* kNoDisplayHint =
    " (poise view needs a display: set DISPLAY, or run it under xvfb-run; "
    "poise record renders without one)";

}  // namespace

Window::Window(int width, int height, const std::string& title) {
  glfwSetErrorCallback(RememberGlfwError);
  g_last_glfw_error.clear();
  if (!glfwInit()) throw RenderError("cannot open a window: " + g_last_glfw_error + kNoDisplayHint);
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = g_last_glfw_error;
    glfwTerminate();
    throw RenderError("cannot open a window: " + reason + kNoDisplayHint);
  }
  glfwMakeContextCurrent(window_);
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace poise::viewer
