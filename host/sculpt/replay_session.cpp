#include "host/sculpt/replay_session.h"

#include "host/sculpt/session_event.h"

namespace ballmouse::sculpt {

ReplayResult replay_session(std::istream& log, const std::string& name, Session& session,
                            std::ostream& messages, const AppliedEventObserver& observer) {
  ReplayResult result;
  std::string line;
  size_t number = 0;
  while (std::getline(log, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    SessionEvent event;
    if (std::string error = parse_session_event(line, event); !error.empty()) {
      result.ok = false;
      result.error = where + error;
      return result;
    }
    const auto start = std::chrono::steady_clock::now();
    const ApplyResult applied = session.apply(event);
    const auto took = std::chrono::steady_clock::now() - start;
    for (const std::string& notice : applied.notices)
      messages << where << notice << '\n';
    if (applied.kind == ApplyResult::Kind::failed) {
      result.ok = false;
      result.error = where + applied.message;
      return result;
    }
    if (applied.kind == ApplyResult::Kind::refused)
      messages << where << "refused: " << applied.message << '\n';
    if (observer) observer(number, event, applied, took);
    ++result.events;
  }
  return result;
}

}  // namespace ballmouse::sculpt
