// The mouse as GLFW reports it, queued by the window's callbacks for the main loop, which
// decides where each event goes (the interface or the 3D view).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "host/sculpt/session_event.h"

struct GLFWwindow;

namespace ballmouse::app {

struct WindowInput {
  enum class Kind { cursor, press, release, scroll };
  Kind kind = Kind::cursor;
  glm::dvec2 cursor{0.0};  // window pixels, origin at the top-left (cursor)
  sculpt::MouseButton button = sculpt::MouseButton::left;  // press, release
  double scroll = 0.0;  // wheel notches, positive away from the user
};

class WindowInputQueue {
 public:
  /// Sets the window's mouse callbacks. Call before ImGui installs its own, which chain to these.
  void install(GLFWwindow* window);

  /// Moves the queued input to the end of inputs.
  void take(std::vector<WindowInput>& inputs);

 private:
  static void on_cursor(GLFWwindow* window, double x, double y);
  static void on_button(GLFWwindow* window, int button, int action, int mods);
  static void on_scroll(GLFWwindow* window, double x, double y);

  std::vector<WindowInput> queued_;
};

}  // namespace ballmouse::app
