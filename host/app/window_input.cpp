#include "host/app/window_input.h"

#include <GLFW/glfw3.h>

#include <iterator>

namespace ballmouse::app {
namespace {

WindowInputQueue& queue_of(GLFWwindow* window) {
  return *static_cast<WindowInputQueue*>(glfwGetWindowUserPointer(window));
}

}  // namespace

void WindowInputQueue::install(GLFWwindow* window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetScrollCallback(window, on_scroll);
}

void WindowInputQueue::take(std::vector<WindowInput>& inputs) {
  inputs.insert(inputs.end(), std::make_move_iterator(queued_.begin()),
                std::make_move_iterator(queued_.end()));
  queued_.clear();
}

void WindowInputQueue::on_cursor(GLFWwindow* window, double x, double y) {
  WindowInput input;
  input.kind = WindowInput::Kind::cursor;
  input.cursor = {x, y};
  queue_of(window).queued_.push_back(input);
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
  queue_of(window).queued_.push_back(input);
}

void WindowInputQueue::on_scroll(GLFWwindow* window, double, double y) {
  WindowInput input;
  input.kind = WindowInput::Kind::scroll;
  input.scroll = y;
  queue_of(window).queued_.push_back(input);
}

}  // namespace ballmouse::app
