#include "host/app/window_input.h"

#include <GLFW/glfw3.h>

#include <utility>

namespace ballmouse::app {
namespace {

WindowInputQueue& queue_of(GLFWwindow* window) {
  return *static_cast<WindowInputQueue*>(glfwGetWindowUserPointer(window));
}

uint8_t session_modifiers(int glfw_mods) {
  return static_cast<uint8_t>(((glfw_mods & GLFW_MOD_CONTROL) != 0 ? sculpt::kCtrl : 0) |
                              ((glfw_mods & GLFW_MOD_SHIFT) != 0 ? sculpt::kShift : 0) |
                              ((glfw_mods & GLFW_MOD_ALT) != 0 ? sculpt::kAlt : 0));
}

}  // namespace

void WindowInputQueue::install(GLFWwindow* window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetKeyCallback(window, on_key);
}

bool WindowInputQueue::take(std::vector<WindowInput>& mouse, std::vector<KeyPress>& keys) {
  mouse.insert(mouse.end(), queued_.begin(), queued_.end());
  keys.insert(keys.end(), key_presses_.begin(), key_presses_.end());
  queued_.clear();
  key_presses_.clear();
  return std::exchange(arrived_, false);
}

void WindowInputQueue::on_cursor(GLFWwindow* window, double x, double y) {
  WindowInput input;
  input.kind = WindowInput::Kind::cursor;
  input.cursor = {x, y};
  queue_of(window).push(input);
}

void WindowInputQueue::on_button(GLFWwindow* window, int button, int action, int) {
  WindowInput input;
  input.kind = action == GLFW_PRESS ? WindowInput::Kind::press : WindowInput::Kind::release;
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    input.button = sculpt::MouseButton::left;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT)
    input.button = sculpt::MouseButton::right;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
    input.button = sculpt::MouseButton::middle;
  else
    return;
  queue_of(window).push(input);
}

void WindowInputQueue::on_scroll(GLFWwindow* window, double, double y) {
  WindowInput input;
  input.kind = WindowInput::Kind::scroll;
  input.scroll = y;
  queue_of(window).push(input);
}

void WindowInputQueue::on_key(GLFWwindow* window, int key, int, int action, int mods) {
  WindowInputQueue& queue = queue_of(window);
  queue.arrived_ = true;
  if (action == GLFW_PRESS) queue.key_presses_.push_back({key, session_modifiers(mods)});
}

void WindowInputQueue::push(const WindowInput& input) {
  queued_.push_back(input);
  arrived_ = true;
}

}  // namespace ballmouse::app
