#include "host/app/sculptor_app.h"

#include <epoxy/gl.h>
// epoxy first: GLFW must not include the system's GL header.
#include <GLFW/glfw3.h>

#include <iostream>
#include <sstream>

#include "host/app/capture.h"
#include "host/app/demo_session.h"
#include "host/app/device_events.h"
#include "host/app/first_run.h"
#include "host/app/render/framebuffer_image.h"
#include "host/app/restore_offer.h"
#include "host/common/user_directories.h"
#include "host/sculpt/save_mesh.h"

namespace ballmouse::app {
namespace {

// A replay as fast as frames allow still draws a frame at least this often.
constexpr auto kReplayFrameBudget = std::chrono::milliseconds(12);
// Frames drawn after an input (the window's or one that changed the document), so that ImGui
// settles hover and popup state and shows what a click changed (a panel closed or collapsed)
// without waiting for another event.
constexpr int kSettleFrames = 2;
// While the device's values are held, frames come at least this often (where the swap does not
// wait for the display).
constexpr auto kHeldMotionFrame = std::chrono::microseconds(16'667);

sculpt::SessionEvent command(const std::string& name, nlohmann::json arguments) {
  return {std::nullopt, sculpt::CommandEvent{name, std::move(arguments)}};
}

}  // namespace

SculptorApp::SculptorApp(const SculptorOptions& options, std::unique_ptr<input::Source> device,
                         bool keep_latencies)
    : options_(options), device_source_(std::move(device)), timing_(keep_latencies) {}

SculptorApp::~SculptorApp() = default;

void SculptorApp::request_quit() {
  quit_ = true;
  glfwPostEmptyEvent();
}

int SculptorApp::run() {
  std::string error;
  if (!prepare_replay(error) || !open_document(error) || !start(error)) {
    std::cerr << "ballmouse-sculpt: " << error << '\n';
    return 1;
  }
  int settle = kSettleFrames;
  while (!quit_ && !window_.close_requested()) {
    // A held push keeps frames coming at its own pace (wait_for_input), settled or not.
    if ((settle > 0 && !holding_motion()) || (replaying() && options_.exit_after_replay))
      glfwPollEvents();
    else
      wait_for_input();
    last_frame_ = Clock::now();
    timing_.frame_started(last_frame_);
    const uint64_t revision = document_.revision();
    route_window_input();
    play_replay();
    sync_viewport();
    if (autosave_ && !restore_offered_)
      if (std::string failed = autosave_->update(document_, Clock::now()); !failed.empty())
        report("recovery file: " + failed, true);
    if (std::string stopped = document_.take_recording_error(); !stopped.empty())
      report(stopped, true);
    draw_frame();
    const bool changed = window_input_arrived_ || document_.revision() != revision;
    settle = changed ? kSettleFrames : std::max(settle - 1, 0);
    if (!startup_replay_done_ && !replaying()) finish_startup_replay();
  }
  document_.stop_recording();
  if (autosave_ && !restore_offered_) recovery_.remove();
  return exit_status_;
}

bool SculptorApp::prepare_replay(std::string& error) {
  ReplayLog log;
  if (options_.replay) {
    if (!read_replay_file(*options_.replay, log, error)) return false;
  } else if (options_.demo) {
    std::istringstream text{std::string(demo_session_log())};
    if (!read_replay_log(text, "demo", std::filesystem::current_path(), log, error)) return false;
  } else {
    return true;
  }
  startup_replay_ = std::move(log);
  return true;
}

bool SculptorApp::open_document(std::string& error) {
  // A startup replay plays onto this document, in the log's folder, as the headless path does.
  if (startup_replay_) document_.start_over(startup_replay_->base_directory);
  // The view options first, so a recorded log starts with the look they set.
  for (const sculpt::CommandEvent& command : options_.view_commands) {
    const sculpt::ApplyResult result = document_.apply({std::nullopt, command});
    if (result.kind != sculpt::ApplyResult::Kind::done) {
      error = result.message;
      return false;
    }
  }
  if (!options_.open) return true;
  const sculpt::ApplyResult opened = document_.apply(sculpt::load_file_event(*options_.open));
  for (const std::string& notice : opened.notices)
    report(notice, false);
  if (opened.kind == sculpt::ApplyResult::Kind::done) return true;
  error = "--open: " + sculpt::load_file_failure(opened);
  return false;
}

bool SculptorApp::start(std::string& error) {
  if (!window_.open(options_.size, error)) return false;
  window_input_.install(window_.handle());
  // A scripted run neither reads nor writes what the user's runs remember, so that it gives the
  // same pictures wherever it runs.
  const std::optional<std::filesystem::path> state = user_state_directory();
  if (!options_.scripted() && state) {
    std::error_code ignored;
    std::filesystem::create_directories(*state, ignored);
    if (!help_shown_before(*state)) help_due_ = *state;
  }
  std::optional<std::filesystem::path> imgui_settings;
  if (const std::optional<std::filesystem::path> config = user_config_directory();
      !options_.scripted() && config) {
    std::error_code ignored;
    std::filesystem::create_directories(*config, ignored);
    imgui_settings = *config / "imgui.ini";
  }
  imgui_ = std::make_unique<ImGuiLayer>(window_.handle(), imgui_settings);
  if (!renew_renderer(error)) return false;
  if (device_source_) {
    device_status_.description = device_source_->describe();
    device_status_.message = "waiting for the device";
    device_ = std::make_unique<DeviceThread>(std::move(device_source_), glfwPostEmptyEvent);
  } else {
    device_status_.message = "no 6-DOF device: navigate with the mouse";
  }
  open_recovery();
  if (!start_document(error)) return false;
  if (recovery_open_)
    autosave_ = std::make_unique<RecoveryAutosave>(recovery_, document_.work_revision());
  return true;
}

void SculptorApp::open_recovery() {
  std::optional<std::filesystem::path> folder = options_.recovery_dir;
  if (!folder && !options_.scripted())
    if (const std::optional<std::filesystem::path> state = user_state_directory())
      folder = *state / "recovery";
  if (!folder) return;
  std::string error;
  if (!recovery_.open(*folder, error)) {
    report(error, false);
    return;
  }
  recovery_open_ = true;
  if (!recovery_.has_work()) return;
  if (options_.restore)
    restore(true);
  else if (options_.scripted())
    recovery_.remove();
  else
    restore_offered_ = true;
}

bool SculptorApp::start_document(std::string& error) {
  if (startup_replay_) {
    replay_.start(std::move(*startup_replay_), !options_.exit_after_replay, document_, Clock::now(),
                  true);
    startup_replay_.reset();
  } else if (document_.history().empty()) {
    // Neither --open nor a restore made the document: a new sphere.
    sync_viewport();
    const sculpt::ApplyResult made =
        document_.apply(command("primitive", {{"shape", "icosphere"}, {"level", 4}}));
    if (made.kind == sculpt::ApplyResult::Kind::failed) {
      error = made.message;
      return false;
    }
  }
  if (options_.record && !document_.start_recording(*options_.record, error)) return false;
  return true;
}

void SculptorApp::wait_for_input() {
  Clock::time_point deadline = replaying() ? replay_.next_due() : Clock::time_point::max();
  // A held push moves the object at every frame, not only when the device sends.
  if (holding_motion()) deadline = std::min(deadline, last_frame_ + kHeldMotionFrame);
  if (autosave_ && !restore_offered_) deadline = std::min(deadline, autosave_->next_due());
  if (deadline == Clock::time_point::max()) {
    glfwWaitEvents();
    return;
  }
  const double seconds = std::chrono::duration<double>(deadline - Clock::now()).count();
  if (seconds > 0.0)
    glfwWaitEventsTimeout(seconds);
  else
    glfwPollEvents();
}

void SculptorApp::route_window_input() {
  std::vector<sculpt::SessionEvent> events;
  std::vector<WindowInput> inputs;
  key_presses_.clear();
  window_input_arrived_ = window_input_.take(inputs, key_presses_);
  for (const WindowInput& input : inputs)
    pointer_.route(input, ui_takes_mouse_at, document_.session(), events);
  // While a replay plays, the log alone drives the document, so that it ends as the log does.
  if (replaying()) return;
  for (const sculpt::SessionEvent& event : events)
    apply_and_report(event);
}

void SculptorApp::route_device_input() {
  std::vector<input::InputEvent> arrived;
  if (device_) device_->take(arrived);
  // The held values of another document (a replay's, a restored session's) are not this device's.
  if (motion_clock_generation_ != document_.generation()) {
    motion_clock_.reset();
    motion_clock_generation_ = document_.generation();
  }
  std::vector<sculpt::SessionEvent> events;
  std::vector<Clock::time_point> motion_arrivals;
  for (const input::InputEvent& event : arrived) {
    const size_t before = events.size();
    route_device_event(event, device_status_, motion_clock_, events);
    if (event.kind == input::InputEvent::Kind::motion && events.size() > before)
      motion_arrivals.push_back(event.time);
  }
  // The device's packets time nothing a replayed document holds.
  if (replaying()) {
    motion_clock_.reset();
    return;
  }
  for (const sculpt::SessionEvent& event : events)
    apply_and_report(event);
  for (const Clock::time_point arrival : motion_arrivals)
    timing_.motion_applied(arrival);
  advance_held_motion();
}

void SculptorApp::advance_held_motion() {
  if (!holding_motion()) return;
  if (const double elapsed = motion_clock_.advance(Clock::now()); elapsed > 0.0)
    apply_and_report({std::nullopt, sculpt::AdvanceEvent{elapsed}});
}

bool SculptorApp::holding_motion() const {
  return !replaying() && document_.session().held_motion() != std::array<int16_t, 6>{};
}

void SculptorApp::play_replay() {
  if (!replaying()) return;
  ReplayDriver::Progress progress = replay_.play(document_, Clock::now(), kReplayFrameBudget);
  for (const std::string& message : progress.messages)
    report(message, false);
  if (!progress.error.empty()) {
    report(progress.error, true);
    // A failed startup replay skips --save and the captures: they would show half the work.
    if (!startup_replay_done_ && options_.exit_after_replay) quit_ = true;
    startup_replay_done_ = true;
  } else if (!replaying() && startup_replay_done_) {
    report("replayed " + replay_.name(), false);
  }
}

void SculptorApp::sync_viewport() {
  if (replaying() || restore_offered_) return;
  const WindowSize size = window_.window_size();
  const sculpt::Viewport& viewport = document_.session().chain().viewport;
  if (size.width <= 0 || size.height <= 0) return;  // minimised
  if (viewport.width == size.width && viewport.height == size.height) return;
  apply_and_report({std::nullopt, sculpt::ViewportEvent{size.width, size.height}});
}

bool SculptorApp::renew_renderer(std::string& error) {
  renderer_ = std::make_unique<SceneRenderer>();
  renderer_generation_ = document_.generation();
  return renderer_->initialize(error);
}

void SculptorApp::draw_frame() {
  // The renderer knows the session by its revisions, which a new session starts again at zero.
  if (renderer_generation_ != document_.generation())
    if (std::string error; !renew_renderer(error)) report(error, true);
  // The restore offer comes first: the user's work waits on it. The help waits for its answer.
  if (help_due_ && startup_dialog(restore_offered_, true) == StartupDialog::help) {
    ui_state_.show_help = true;
    mark_help_shown(*help_due_);
    help_due_.reset();
  }
  imgui_->begin_frame();
  UiRequests requests;
  draw_sculptor_ui(
      {document_.session(), device_status_, timing_.stats(), document_.recording(), key_presses_},
      ui_state_, requests);
  RestoreChoice choice = RestoreChoice::undecided;
  if (restore_offered_) choice = draw_restore_offer(recovery_.directory());
  imgui_->end_frame();
  // The device is read after the interface is laid out, as late as possible before the 3D view
  // is drawn, so that this frame shows every packet that arrived while the frame was built.
  route_device_input();

  const WindowSize framebuffer = window_.framebuffer_size();
  if (pending_screenshot_) {
    std::string error;
    if (write_screenshot(*renderer_, document_.session(), render_settings(false), framebuffer,
                         *pending_screenshot_, error))
      report("screenshot saved to " + pending_screenshot_->string(), false);
    else
      report(error, true);
    pending_screenshot_.reset();
  } else {
    renderer_->draw(document_.session(), render_settings(false), 0, 0, framebuffer.width,
                    framebuffer.height);
  }
  glViewport(0, 0, framebuffer.width, framebuffer.height);
  imgui_->draw();
  // The startup replay's last frame, as the user sees it (finish_startup_replay follows).
  if (options_.screenshot_window && !startup_replay_done_ && !replaying()) {
    std::string error;
    if (!write_png(*options_.screenshot_window,
                   read_framebuffer(0, 0, framebuffer.width, framebuffer.height), error))
      report(error, true);
  }
  glfwSwapBuffers(window_.handle());
  timing_.frame_swapped(Clock::now(), renderer_->last_stats());

  if (choice != RestoreChoice::undecided) restore(choice == RestoreChoice::restore);
  handle(requests);
}

void SculptorApp::restore(bool accepted) {
  restore_offered_ = false;
  if (!accepted) {
    recovery_.remove();
    return;
  }
  std::vector<std::string> notices;
  if (std::string error = recovery_.restore(document_, notices); !error.empty())
    report(error, true);
  for (const std::string& notice : notices)
    report(notice, false);
  if (notices.empty()) report("restored the last session's work", false);
}

void SculptorApp::finish_startup_replay() {
  startup_replay_done_ = true;
  const WindowSize framebuffer = window_.framebuffer_size();
  std::string error;
  if (options_.screenshot &&
      !write_screenshot(*renderer_, document_.session(), render_settings(true), framebuffer,
                        *options_.screenshot, error))
    report(error, true);
  if (options_.save) save_mesh(*options_.save, {.binary = !options_.ascii});
  if (options_.turntable &&
      !write_turntable(*renderer_, document_.session(), render_settings(true), framebuffer,
                       *options_.turntable, options_.turntable_frames, error))
    report(error, true);
  if (options_.exit_after_replay) quit_ = true;
}

void SculptorApp::handle(UiRequests& requests) {
  for (const sculpt::SessionEvent& event : requests.events) {
    if (replaying()) {
      report("a replay is playing; the document follows its log", false);
      break;
    }
    apply_and_report(event);
  }
  if (requests.open) apply_and_report(sculpt::load_file_event(*requests.open));
  if (requests.save) save_mesh(*requests.save);
  if (requests.stop_recording) {
    document_.stop_recording();
    report("recording stopped", false);
  }
  if (requests.start_recording) {
    std::string error;
    if (document_.start_recording(*requests.start_recording, error))
      report("recording to " + requests.start_recording->string(), false);
    else
      report(error, true);
  }
  if (requests.replay) {
    ReplayLog log;
    std::string error;
    if (read_replay_file(*requests.replay, log, error))
      replay_.start(std::move(log), true, document_, Clock::now());
    else
      report(error, true);
  }
  if (requests.screenshot) pending_screenshot_ = requests.screenshot;
  if (requests.turntable) {
    std::string error;
    if (write_turntable(*renderer_, document_.session(), render_settings(false),
                        window_.framebuffer_size(), *requests.turntable, options_.turntable_frames,
                        error))
      report("turntable saved to " + requests.turntable->string(), false);
    else
      report(error, true);
  }
  if (requests.quit) quit_ = true;
}

void SculptorApp::save_mesh(const std::filesystem::path& path,
                            const sculpt::SaveOptions& save_options) {
  // Saving commits a running deformation: as an event, so that the history and a recording
  // replay to the same document.
  if (document_.session().deformation()) apply_and_report(command("commit", {}));
  const std::filesystem::path absolute = std::filesystem::absolute(path);
  if (std::string refusal = document_.session().save_refusal(); !refusal.empty()) {
    report("not saving '" + absolute.string() + "': " + refusal, true);
    return;
  }
  std::vector<std::string> notices;
  const std::string error =
      sculpt::save_mesh(document_.session().mesh_arrays(), absolute, save_options, notices);
  for (const std::string& notice : notices)
    report(notice, false);
  if (error.empty())
    report("saved to " + absolute.string(), false);
  else
    report("cannot save '" + absolute.string() + "': " + error, true);
}

RenderSettings SculptorApp::render_settings(bool command_line_capture) const {
  RenderSettings settings;
  static_cast<sculpt::ViewSettings&>(settings) = document_.session().view();
  static_cast<RenderColours&>(settings) = ui_state_.colours;
  // --screenshot and --turntable show the object, the tools' marks only when asked for.
  if (command_line_capture && !options_.overlays) {
    settings.show_selection = false;
    settings.show_deformation = false;
    settings.show_pivot = false;
  }
  return settings;
}

void SculptorApp::apply_and_report(const sculpt::SessionEvent& event) {
  const sculpt::ApplyResult result = document_.apply(event);
  for (const std::string& notice : result.notices)
    report(notice, false);
  if (result.kind != sculpt::ApplyResult::Kind::done) report(result.message, false);
}

void SculptorApp::report(const std::string& message, bool error) {
  ui_state_.status = message;
  // A scripted run has nobody watching the status line.
  if (error || options_.scripted()) std::cerr << "ballmouse-sculpt: " << message << '\n';
  if (error && options_.scripted()) exit_status_ = 1;
}

}  // namespace ballmouse::app
