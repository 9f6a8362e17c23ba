// The sculptor's Dear ImGui interface: tool palette, decay-function picker with its plot, radius,
// sensitivity and filters, device panel, undo history, open and save, view and stereo settings,
// device-button bindings, the help overlay and the frame-time overlay. It only reads the session
// and asks for changes: every change to the document goes out as a session event (so it is
// recorded in a session log and replays identically), everything else as an application request.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "host/app/render/render_settings.h"
#include "host/input/button_set.h"
#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::app {

// The 6-DOF device as the app sees it, for the device panel.
struct DeviceStatus {
  bool connected = false;
  std::string description;        // e.g. "Spaceball 4000FLX on /dev/ttyUSB0"
  std::string message;            // last error or disconnect text, empty when fine
  std::array<int16_t, 6> axes{};  // latest motion, canonical frame, device units
  input::ButtonSet buttons;       // held now
  input::ButtonSet buttons_seen;  // every button pressed so far, so the panels list it
  int button_count = 0;           // buttons the device is known to have (0: unknown)
};

// Figures for the frame-time and latency overlay.
struct FrameStats {
  double frame_ms = 0.0;          // last frame, CPU side, swap included
  double frame_ms_average = 0.0;  // over the last second
  double input_latency_ms = 0.0;  // last 6-DOF event's arrival to the swap that showed it
  size_t triangles = 0;
  size_t uploaded_bytes = 0;
};

// Settings that belong to the program, not to the document.
struct UiState {
  RenderColours colours;  // the view settings are the session's (cmd view)
  bool show_help = false;
  bool show_stats = false;
  bool show_device_panel = true;
  bool show_history = true;
  bool show_bindings = false;     // the device-button bindings panel
  std::string file_path;          // the open/save path field
  std::string status;             // last message for the status line (errors, "saved to ...")
  bool focus_path_field = false;  // the next frame gives the path field the keyboard

  // Kept by the interface itself.
  std::vector<uint32_t> selection_order;  // selected vertices, in the order they were selected
  std::optional<std::filesystem::path> listed_folder;  // the folder the file panel last listed
  std::vector<std::string> listed_files;               // its meshes and session logs, sorted
  std::string status_shown;  // the status the status line shows, since status_since (ImGui time)
  double status_since = 0.0;
};

// What the interface asks of the application this frame.
struct UiRequests {
  std::vector<sculpt::SessionEvent> events;  // applied to the session in order, and recorded
  std::optional<std::filesystem::path> open;
  std::optional<std::filesystem::path> save;
  std::optional<std::filesystem::path> start_recording;  // session log to write
  bool stop_recording = false;
  std::optional<std::filesystem::path> replay;  // session log to play through the GUI path
  std::optional<std::filesystem::path> screenshot;
  std::optional<std::filesystem::path> turntable;  // folder for a turntable capture
  bool quit = false;
};

// A key pressed since the last frame, with the modifiers held as it went down.
struct KeyPress {
  int key = 0;            // GLFW_KEY_*
  uint8_t modifiers = 0;  // sculpt::kCtrl, kShift, kAlt
};

struct UiInputs {
  const sculpt::Session& session;
  const DeviceStatus& device;
  const FrameStats& stats;
  bool recording = false;           // a session log is being written
  std::vector<KeyPress> keys = {};  // in the order they were pressed, for the shortcuts
};

/// Draws the whole interface for this frame (between ImGui::NewFrame and ImGui::Render) and
/// collects what the user asked for, including keyboard shortcuts not consumed by a widget.
void draw_sculptor_ui(const UiInputs& inputs, UiState& state, UiRequests& requests);

/// Whether the interface takes the mouse at a window position (pixels from the top-left), with
/// its windows where the last frame drew them: one is there, a popup is open (a click outside
/// closes it) or a drag that began on it goes on. The 3D view must not get it then.
bool ui_takes_mouse_at(glm::dvec2 position);
/// Whether a widget has the keyboard (a text field), so no shortcut may fire.
bool ui_wants_keyboard();

}  // namespace ballmouse::app
