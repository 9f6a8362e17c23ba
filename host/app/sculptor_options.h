// The command line of ballmouse-sculpt: the headless path's options and the window's.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#include "host/input/open_source.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::app {

struct WindowSize {
  int width = 1280;
  int height = 720;
};

struct SculptorOptions {
  bool headless = false;
  bool ascii = false;                            // --headless: text PLY/STL/OFF
  std::optional<std::filesystem::path> replay;   // session log to play
  std::optional<std::filesystem::path> save;     // mesh written after the replay
  std::optional<std::filesystem::path> timings;  // --headless: one JSON line per event
  std::optional<std::filesystem::path> screenshot;
  std::optional<std::filesystem::path> screenshot_window;  // the whole window, interface too
  // The view options (--stereo, --shading, ...) as the session commands they stand for, applied
  // first so a recorded log carries them.
  std::vector<sculpt::CommandEvent> view_commands;
  bool overlays = false;  // captures keep the tool overlays (pivot cross, selection, apex)
  bool exit_after_replay = false;
  WindowSize size;
  std::optional<std::filesystem::path> record;  // session log written while running
  std::optional<std::filesystem::path> open;    // mesh to start with
  bool demo = false;
  std::optional<std::filesystem::path> turntable;  // folder for a turntable capture
  int turntable_frames = 36;
  input::SourceChoice device;
  bool no_device = false;
  std::optional<std::filesystem::path> recovery_dir;  // instead of the user's state folder
  bool restore = false;                               // accept the restore offer without asking
  bool list_session_commands = false;                 // print the command table and exit
  std::string listing_format = "json";                // of the command table: json or markdown

  // Scripted runs never touch the user's recovery file nor show first-run help.
  bool scripted() const { return replay || demo || exit_after_replay; }
};

/// Declares every option of ballmouse-sculpt on the command; parsing it fails with a usage
/// error when mode_problem finds one.
void add_sculptor_options(CLI::App& command, SculptorOptions& options);

/// An option that would do nothing in the mode the command line chose (e.g. --screenshot with
/// --headless), or a mode that lacks what it needs: the usage error, or empty.
///
/// @param command  the parsed command, as add_sculptor_options declared it
std::string mode_problem(const CLI::App& command, const SculptorOptions& options);

/// Reads "WxH" (e.g. "1280x720").
///
/// @return the size, or nothing if the text is not two positive integers joined by 'x'
std::optional<WindowSize> parse_window_size(const std::string& text);

}  // namespace ballmouse::app
