#pragma once
// A GLFW window with an OpenGL context current on the calling thread. Everything else
// about windows (events, swapping) is GLFW's; this only makes creation fail clearly.

#include <string>

struct GLFWwindow;

namespace poise::viewer {

class Window {
 public:
  // Initialises GLFW and opens the window; throws RenderError with GLFW's reason (no
  // display, no GLX) and what to do about it.
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace poise::viewer
