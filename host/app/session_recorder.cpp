#include "host/app/session_recorder.h"

#include <cerrno>
#include <cstring>

namespace ballmouse::app {

bool SessionRecorder::start(const std::filesystem::path& path,
                            const std::vector<sculpt::SessionEvent>& history, std::string& error) {
  stop();
  file_.open(path, std::ios::out | std::ios::trunc);
  if (!file_) {
    error = "cannot record to '" + path.string() + "': " + std::strerror(errno);
    return false;
  }
  path_ = path;
  start_ = Clock::now();
  for (sculpt::SessionEvent event : history) {
    event.time.reset();
    file_ << sculpt::format_session_event(event) << '\n';
  }
  file_.flush();
  if (!file_) {
    error = "cannot write '" + path.string() + "'";
    stop();
    return false;
  }
  return true;
}

std::string SessionRecorder::write(const sculpt::SessionEvent& event) {
  if (!file_.is_open()) return {};
  sculpt::SessionEvent stamped = event;
  stamped.time = std::chrono::duration<double>(Clock::now() - start_).count();
  file_ << sculpt::format_session_event(stamped) << '\n';
  file_.flush();
  if (file_) return {};
  std::string error = "recording stopped: cannot write '" + path_.string() + "'";
  stop();
  return error;
}

void SessionRecorder::stop() {
  if (file_.is_open()) file_.close();
}

}  // namespace ballmouse::app
