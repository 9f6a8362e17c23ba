// The sculptor's main loop: it sleeps until the mouse, the 6-DOF device, a replay or the
// recovery timer has something, routes every input to the document as session events, draws
// the 3D view and the interface, and carries out what the interface asks for.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/app/device_events.h"
#include "host/app/device_thread.h"
#include "host/app/document.h"
#include "host/app/frame_timing.h"
#include "host/app/gui_window.h"
#include "host/app/imgui_layer.h"
#include "host/app/recovery_autosave.h"
#include "host/app/recovery_store.h"
#include "host/app/render/scene_renderer.h"
#include "host/app/replay_driver.h"
#include "host/app/sculptor_options.h"
#include "host/app/ui/sculptor_ui.h"
#include "host/app/view_pointer.h"
#include "host/app/window_input.h"
#include "host/input/source.h"

namespace ballmouse::app {

class SculptorApp {
 public:
  using Clock = std::chrono::steady_clock;

  /// @param options         the command line
  /// @param device          the 6-DOF source, or none
  /// @param keep_latencies  keep every input latency (the benchmark reads them)
  SculptorApp(const SculptorOptions& options, std::unique_ptr<input::Source> device,
              bool keep_latencies = false);
  ~SculptorApp();

  /// Opens the window and runs until the user quits or a scripted run is done.
  ///
  /// @return the exit status: 0, or 1 when the window, a replay, a save or a capture failed
  int run();

  /// Ends run() from any thread, cleanly (the recovery file is removed).
  void request_quit();

  const FrameTiming& timing() const { return timing_; }

 private:
  bool prepare_replay(std::string& error);
  bool open_document(std::string& error);
  bool start(std::string& error);
  void open_recovery();
  bool start_document(std::string& error);
  void wait_for_input();
  void route_window_input();
  // The device's packets since the last frame; called just before the 3D view is drawn.
  void route_device_input();
  // The device's held values act for the time since the last packet or frame (an advance event).
  void advance_held_motion();
  bool holding_motion() const;
  void play_replay();
  void sync_viewport();
  bool renew_renderer(std::string& error);
  void draw_frame();
  void handle(UiRequests& requests);
  void finish_startup_replay();
  void restore(bool accepted);
  void save_mesh(const std::filesystem::path& path, const sculpt::SaveOptions& save_options = {});
  // The session's view settings with the program's colours; a capture the command line asked
  // for (--screenshot, --turntable) leaves out the tool overlays unless --overlays.
  RenderSettings render_settings(bool command_line_capture) const;
  void apply_and_report(const sculpt::SessionEvent& event);
  void report(const std::string& message, bool error);
  bool replaying() const { return replay_.active(); }

  SculptorOptions options_;
  std::unique_ptr<input::Source> device_source_;
  std::optional<ReplayLog> startup_replay_;

  GuiWindow window_;
  WindowInputQueue window_input_;
  std::vector<KeyPress> key_presses_;  // this frame's, for the interface's shortcuts
  bool window_input_arrived_ = false;  // this frame had mouse or keyboard input
  std::unique_ptr<ImGuiLayer> imgui_;
  std::unique_ptr<SceneRenderer> renderer_;
  uint64_t renderer_generation_ = 0;  // the document generation the renderer's buffers mirror
  std::unique_ptr<DeviceThread> device_;

  Document document_;
  ReplayDriver replay_;
  ViewPointer pointer_;
  RecoveryStore recovery_;
  bool recovery_open_ = false;
  std::unique_ptr<RecoveryAutosave> autosave_;
  bool restore_offered_ = false;  // the dialog is up; the old recovery file is left alone
  std::optional<std::filesystem::path> help_due_;  // the first-run help waits; its state folder

  UiState ui_state_;
  DeviceStatus device_status_;
  MotionClock motion_clock_;
  uint64_t motion_clock_generation_ = 0;  // the document generation the clock times
  FrameTiming timing_;
  Clock::time_point last_frame_;  // when the latest frame started
  std::optional<std::filesystem::path> pending_screenshot_;
  bool startup_replay_done_ = false;  // --save, --screenshot and --turntable have run

  std::atomic<bool> quit_{false};
  int exit_status_ = 0;
};

}  // namespace ballmouse::app
