// A headless ImGui context that runs the sculptor's interface frame by frame against a real
// session, with keys and mouse simulated the way the GLFW backend of ImGui 1.86 reports them.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "host/app/ui/sculptor_ui.h"
#include "host/sculpt/session.h"

namespace ballmouse::app::testing {

class UiHarness {
 public:
  // A fresh ImGui context and a session holding an icosphere, after the interface's first frame.
  UiHarness();
  ~UiHarness();
  UiHarness(const UiHarness&) = delete;
  UiHarness& operator=(const UiHarness&) = delete;

  // The window (and the view) at that size, and frames enough for the panels to take their
  // places there.
  void resize(int width, int height);
  // One frame with the input as it stands; what the interface asked for.
  UiRequests frame();
  // One frame, and the text it drew.
  std::string frame_text();
  // The text the last frame drew, read back from ImGui's draw lists (glyph by glyph).
  std::string drawn_text() const;
  // A frame with the key (GLFW code) pressed under the modifiers, as ImGui's key state and as
  // the key press the window reports, then one with it released; the requests of both.
  UiRequests press(int key, uint8_t modifiers = 0);
  // The character typed (as a text field or the '?' shortcut receives it).
  UiRequests type(char character);
  // A frame with the mouse moved to the point, then a press and a release there; all requests.
  UiRequests click(ImVec2 point);

  // Applies every event to the session, as the application does; each must be accepted.
  void apply(const UiRequests& requests);
  void apply(const sculpt::SessionEvent& event);

  // Where the mouse hovers the widget `label` of the window (found by moving the mouse over the
  // window frame by frame); the widget must be enabled and not inside a pushed ID.
  std::optional<ImVec2> locate(const std::string& window_name_prefix, const char* label);
  // locate() and click(); the requests of the click, or a failure if there is no such widget.
  UiRequests click(const std::string& window_name_prefix, const char* label);

  // Where a window's first item starts, in display pixels (the window must have been drawn).
  ImVec2 content_start(const std::string& window_name_prefix) const;
  // How far a drawn window is scrolled down, and how far it could be, in pixels.
  struct Scroll {
    float y = -1.0f;
    float max_y = -1.0f;
  };
  Scroll vertical_scroll(const std::string& window_name_prefix) const;

  sculpt::Session session;
  DeviceStatus device;
  FrameStats stats;
  bool recording = false;
  UiState state;

 private:
  ImGuiContext* context_;
  std::vector<KeyPress> key_presses_;  // for the next frame
};

// The command events among the requests, by name.
std::vector<sculpt::CommandEvent> commands(const UiRequests& requests);
std::vector<sculpt::KeyEvent> keys(const UiRequests& requests);

sculpt::SessionEvent command(std::string name, nlohmann::json arguments = nlohmann::json::object());

}  // namespace ballmouse::app::testing
