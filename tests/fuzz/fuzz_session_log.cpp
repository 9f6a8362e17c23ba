// libFuzzer target: a session log, line by line through the parser and then replayed on a fresh
// document, commands and all. Every line the parser accepts formats back to a line that parses
// to the same event; a replay that stops, and every message it writes, names a line of the log
// that is there and not blank. Lines that load or save a file are blanked before the replay:
// their paths come from the input and would touch the disk anywhere.
#include <stddef.h>
#include <stdint.h>

#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "host/sculpt/replay_session.h"
#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"

namespace {

using namespace ballmouse::sculpt;

constexpr std::string_view kName = "log";
// Long enough for a primitive, a selection and a few edits; short enough to stay fast.
constexpr size_t kMaxLines = 48;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

bool blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

// Primitives past these sizes are valid but take seconds each under the sanitizers: a log that
// asks for one is left out.
bool too_big(const SessionEvent& event) {
  constexpr std::pair<const char*, double> kLargest[] = {
      {"rings", 32}, {"segments", 64}, {"level", 4}, {"frequency", 16}};
  const auto* command = std::get_if<CommandEvent>(&event.input);
  if (command == nullptr || command->name != "primitive") return false;
  for (const auto& [name, largest] : kLargest) {
    const auto value = command->arguments.find(name);
    if (value != command->arguments.end() && value->is_number() && value->get<double>() > largest)
      return true;
  }
  return false;
}

bool touches_files(const SessionEvent& event) {
  const auto* command = std::get_if<CommandEvent>(&event.input);
  return command != nullptr && (command->name == "load" || command->name == "save");
}

// "log:N: ..." with N the number of a non-blank line.
void check_names_a_line(const std::string& message, const std::vector<std::string>& lines) {
  check(message.compare(0, kName.size() + 1, std::string(kName) + ":") == 0);
  size_t end = 0;
  const size_t number = std::stoul(message.substr(kName.size() + 1), &end);
  check(message.compare(kName.size() + 1 + end, 2, ": ") == 0);
  check(number >= 1 && number <= lines.size() && !blank(lines[number - 1]));
}

// The line the recorder writes for the event parses back to an event written the same way.
void check_round_trip(const SessionEvent& event) {
  const std::string formatted = format_session_event(event);
  check(formatted.find('\n') == std::string::npos);
  SessionEvent again;
  check(parse_session_event(formatted, again).empty());
  check(format_session_event(again) == formatted);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> lines;
  std::istringstream split(text);
  for (std::string line; std::getline(split, line);)
    lines.push_back(line);
  if (lines.size() > kMaxLines) return 0;

  std::string replayed;
  for (std::string& line : lines) {
    SessionEvent event;
    if (!blank(line) && parse_session_event(line, event).empty()) {
      if (too_big(event)) return 0;
      if (touches_files(event)) {
        line.clear();
      } else {
        check_round_trip(event);
      }
    }
    replayed += line + '\n';
  }

  Session session;
  std::istringstream log(replayed);
  std::ostringstream messages;
  const ReplayResult result = replay_session(log, std::string(kName), session, messages);
  if (!result.ok) check_names_a_line(result.error, lines);
  std::istringstream written(messages.str());
  for (std::string message; std::getline(written, message);)
    check_names_a_line(message, lines);
  return 0;
}
