// The "cmd" events of the session log: one table row per command, {name, handler, arguments},
// each handler checking its arguments (session_arguments.h) before it touches the document
// through Session's public API. Every action of the GUI has a command here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/sculpt/session.h"
#include "host/sculpt/session_arguments.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::sculpt {

// A section of the session-log reference (docs/sculpting.md §8.3): its title and the paragraph
// above its table (none when empty), wrapped as the document wraps it.
struct ReferenceSection {
  std::string_view title;
  std::string_view intro;
};

// How a command reads in the session-log reference: the section whose table lists it, and its
// row's arguments and effect. A command with no effect of its own shares the row of the command
// before it (`undo`, `redo`).
struct CommandReference {
  const ReferenceSection* section;
  std::string_view arguments;
  std::string_view effect;
};

struct SessionCommand {
  std::string_view name;
  void (*run)(Session& session, Arguments& arguments);
  std::vector<ArgumentSpec> arguments;
  CommandReference reference;
};

const std::vector<SessionCommand>& session_commands();

// Throws Refusal or Failure (session_outcome.h); Session::apply turns them into its result.
void run_session_command(Session& session, const CommandEvent& command);

/// Every command with its arguments, as --list-session-commands prints it:
/// [{"name": ..., "arguments": [argument_listing, ...]}, ...].
nlohmann::json session_command_listing();

/// The command tables of docs/sculpting.md §8.3 as Markdown, as --list-session-commands
/// --format markdown prints them: per section, in the table's order, its heading ("#### 8.3.N
/// <title>"), its paragraph and its table, a blank line between each, the sections a blank line
/// apart.
std::string session_command_reference();

}  // namespace ballmouse::sculpt
