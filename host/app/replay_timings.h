// --timings FILE of a headless replay: one JSON line per applied event with how long the
// session took to apply it, so that users can see which steps of their own sessions are slow:
//   {"line":12,"ev":"cmd","name":"deform","outcome":"done","ms":3.214}
// "line" is the event's line in the log, "name" only for commands, "outcome" "done" or
// "refused".
//
// Streamed into a file beside FILE that replaces FILE when the replay has succeeded: the lines
// need no memory however long the session, and a reader never finds half a file, nor a
// timing file of a replay that failed.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>

#include "host/common/atomic_file.h"
#include "host/sculpt/replay_session.h"

namespace ballmouse::sculpt {

/// One line of the file, without the line break.
std::string replay_timing_line(size_t line, const SessionEvent& event, const ApplyResult& applied,
                               std::chrono::steady_clock::duration took);

class ReplayTimingFile {
 public:
  /// Creates the partial file at once, so that a path that cannot be written is an error
  /// before the replay runs.
  explicit ReplayTimingFile(const std::filesystem::path& path);

  /// Why the file cannot be or was not written (naming it), or empty.
  const std::string& error() const { return error_; }
  /// Appends the line of one event.
  AppliedEventObserver observer();
  /// Puts the file in place: why not, or empty.
  std::string commit();

 private:
  void flush();

  ReplacementFile file_;
  std::string pending_;  // lines not yet written, a few kilobytes at most
  std::string error_;
};

}  // namespace ballmouse::sculpt
