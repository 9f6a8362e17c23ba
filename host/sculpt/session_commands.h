// The "cmd" events of the session log: one table row per command, {name, handler, arguments},
// each handler checking its arguments (session_arguments.h) before it touches the document
// through Session's public API. Every action of the GUI has a command here.
#pragma once

#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/sculpt/session.h"
#include "host/sculpt/session_arguments.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::sculpt {

struct SessionCommand {
  std::string_view name;
  void (*run)(Session& session, Arguments& arguments);
  std::vector<ArgumentSpec> arguments;
};

const std::vector<SessionCommand>& session_commands();

// Throws Refusal or Failure (session_outcome.h); Session::apply turns them into its result.
void run_session_command(Session& session, const CommandEvent& command);

/// Every command with its arguments, as --list-session-commands prints it:
/// [{"name": ..., "arguments": [argument_listing, ...]}, ...].
nlohmann::json session_command_listing();

}  // namespace ballmouse::sculpt
