#include "host/app/gui_window.h"

#include <epoxy/gl.h>
// epoxy first: GLFW must not include the system's GL header.
#include <GLFW/glfw3.h>

namespace ballmouse::app {
namespace {

std::string& last_glfw_error() {
  static std::string error;
  return error;
}

void remember_glfw_error(int, const char* description) {
  last_glfw_error() = description;
}

}  // namespace

GuiWindow::~GuiWindow() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  if (initialised_) glfwTerminate();
}

bool GuiWindow::open(const WindowSize& size, std::string& error) {
  glfwSetErrorCallback(remember_glfw_error);
  if (glfwInit() != GLFW_TRUE) {
    error = "cannot open a window (" + last_glfw_error() +
            "); is there a display? Without one, run under xvfb-run or use --headless";
    return false;
  }
  initialised_ = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(size.width, size.height, "ballmouse-sculpt", nullptr, nullptr);
  if (window_ == nullptr) {
    error = "cannot create an OpenGL 3.3 core window (" + last_glfw_error() + ")";
    return false;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  if (epoxy_gl_version() < 33) {
    error = "the OpenGL context is older than 3.3";
    return false;
  }
  return true;
}

WindowSize GuiWindow::window_size() const {
  WindowSize size;
  glfwGetWindowSize(window_, &size.width, &size.height);
  return size;
}

WindowSize GuiWindow::framebuffer_size() const {
  WindowSize size;
  glfwGetFramebufferSize(window_, &size.width, &size.height);
  return size;
}

bool GuiWindow::close_requested() const {
  return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

}  // namespace ballmouse::app
