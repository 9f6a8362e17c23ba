// Headless replay of a session log: each line through Session::apply, in order, exactly as the
// live session applied it.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <istream>
#include <ostream>
#include <string>

#include "host/sculpt/session.h"

namespace ballmouse::sculpt {

struct ReplayResult {
  bool ok = true;
  std::string error;  // "NAME:LINE: reason" for the line that stopped the replay
  size_t events = 0;  // events applied
};

// Told of each event the replay applied (refused ones too, not the one that failed): its line
// number, the event, what came of it and how long Session::apply took.
using AppliedEventObserver =
    std::function<void(size_t line, const SessionEvent& event, const ApplyResult& applied,
                       std::chrono::steady_clock::duration took)>;

/// Stops at the first line that is not a valid event or whose event fails (bad arguments, an
/// unreadable file). Blank lines are skipped. Refusals and notices do not stop the replay;
/// they are written to messages as "NAME:LINE: ..." lines.
///
/// @param[in] log        the session log, one JSON object per line
/// @param[in] name       how messages name the log (its path)
/// @param[in,out] session the document the events act on
/// @param[out] messages  refusals and notices
/// @param[in] observer   if set, told of each applied event (the timing of --timings)
ReplayResult replay_session(std::istream& log, const std::string& name, Session& session,
                            std::ostream& messages, const AppliedEventObserver& observer = {});

}  // namespace ballmouse::sculpt
