// Writes a session log while the user works (--record, or the interface's record button). A
// recording started in the middle of a session begins with the events that made the document
// so far, without times, so that the log replays to the same document on its own.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "host/sculpt/session_event.h"

namespace ballmouse::app {

class SessionRecorder {
 public:
  using Clock = std::chrono::steady_clock;

  /// Creates the log and writes the document's history into it.
  ///
  /// @param[in] path     the session log
  /// @param[in] history  the events the document was made of, in order
  /// @param[out] error   why the log could not be written
  /// @return whether the recording runs
  bool start(const std::filesystem::path& path, const std::vector<sculpt::SessionEvent>& history,
             std::string& error);

  /// Appends the event, stamped with the seconds since start(). Flushed at once, so that a
  /// crash loses at most the line being written.
  ///
  /// @return why the write failed, or empty (the recording then stops)
  std::string write(const sculpt::SessionEvent& event);

  void stop();
  bool recording() const { return file_.is_open(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::ofstream file_;
  std::filesystem::path path_;
  Clock::time_point start_;
};

}  // namespace ballmouse::app
