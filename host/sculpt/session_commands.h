// The "cmd" events of the session log: one handler per command name, each checking its
// arguments before it touches the document. Every action of the GUI has a command here.
#pragma once

#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::sculpt {

class SessionCommands {
 public:
  // Throws Refusal or Failure (session_outcome.h); Session::apply turns them into its result.
  static void run(Session& session, const CommandEvent& command);
};

}  // namespace ballmouse::sculpt
