// The sculptor's window: GLFW with an OpenGL 3.3 core, forward-compatible context made current
// on this thread, swapping with vsync.
#pragma once

#include <string>

#include "host/app/sculptor_options.h"

struct GLFWwindow;

namespace ballmouse::app {

class GuiWindow {
 public:
  GuiWindow() = default;
  ~GuiWindow();
  GuiWindow(const GuiWindow&) = delete;
  GuiWindow& operator=(const GuiWindow&) = delete;

  /// @param[in] size    window pixels
  /// @param[out] error  why there is no window (no display, no OpenGL 3.3)
  bool open(const WindowSize& size, std::string& error);

  GLFWwindow* handle() const { return window_; }
  WindowSize window_size() const;       // window pixels: what mouse events and the session use
  WindowSize framebuffer_size() const;  // pixels of the drawing (larger on HiDPI screens)
  bool close_requested() const;

 private:
  bool initialised_ = false;
  GLFWwindow* window_ = nullptr;
};

}  // namespace ballmouse::app
