// The mouse and the key presses as GLFW reports them, queued by the window's callbacks for the
// main loop, which decides where each mouse event goes (the interface or the 3D view) and hands
// the key presses, with the modifiers GLFW gave each, to the interface's shortcuts.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "host/app/ui/sculptor_ui.h"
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
  /// Sets the window's mouse and key callbacks. Call before ImGui installs its own, which chain
  /// to these.
  void install(GLFWwindow* window);

  /// Moves the queued mouse input to the end of mouse and the key presses to the end of keys.
  ///
  /// @return whether anything arrived since the last call (a key release too)
  bool take(std::vector<WindowInput>& mouse, std::vector<KeyPress>& keys);

 private:
  static void on_cursor(GLFWwindow* window, double x, double y);
  static void on_button(GLFWwindow* window, int button, int action, int mods);
  static void on_scroll(GLFWwindow* window, double x, double y);
  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
  void push(const WindowInput& input);

  std::vector<WindowInput> queued_;
  std::vector<KeyPress> key_presses_;
  bool arrived_ = false;
};

}  // namespace ballmouse::app
