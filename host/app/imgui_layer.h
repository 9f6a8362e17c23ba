// The Dear ImGui context of the window with its GLFW and OpenGL 3 backends.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

struct GLFWwindow;

namespace ballmouse::app {

class ImGuiLayer {
 public:
  /// Installs the GLFW callbacks, chaining those the window already has.
  ///
  /// @param settings_file  where ImGui keeps window positions; none: nothing is written
  ImGuiLayer(GLFWwindow* window, const std::optional<std::filesystem::path>& settings_file);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void begin_frame();
  // Ends the frame's widgets; draw() then renders them over the bound framebuffer.
  void end_frame();
  void draw();

 private:
  std::string settings_file_;  // ImGui keeps a pointer to it
};

}  // namespace ballmouse::app
