// libFuzzer target: the emulator's JSON-lines script, for the family the first byte picks. A
// refused script names a non-blank line of it ("LINE: " or "LINE:COL: "); in an accepted one
// every line, read alone, gives the step its own JSON says (time within a microsecond, the raw
// values as written), and the whole script's steps come out sorted by time.
#include <stddef.h>
#include <stdint.h>

#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/emulator/script.h"

namespace {

using namespace ballmouse;
using emulator::ScriptError;
using emulator::ScriptStep;

constexpr Family kFamilies[] = {Family::spaceball, Family::magellan, Family::spaceorb};

void check(bool condition) {
  if (!condition) __builtin_trap();
}

bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

void check_names_a_line(const std::string& message, const std::vector<std::string>& lines) {
  check(!message.empty() && std::isdigit(static_cast<unsigned char>(message[0])));
  size_t end = 0;
  const size_t number = std::stoul(message, &end);
  check(end < message.size() && message[end] == ':');
  check(number >= 1 && number <= lines.size() && !blank(lines[number - 1]));
}

// One accepted line against what its JSON says.
void check_step(const std::string& line, Family family) {
  std::istringstream alone(line);
  const std::vector<ScriptStep> steps = emulator::parse_script(alone, family);
  check(steps.size() == 1);
  const ScriptStep& step = steps[0];
  const nlohmann::json json = nlohmann::json::parse(line);
  const double micros = json["t"].get<double>() * 1e6;
  check(step.at >= 0 && std::fabs(static_cast<double>(step.at) - micros) <= 1.0);
  if (json.contains("raw")) {
    check(step.raw.has_value());
    for (int i = 0; i < kAxisCount; ++i)
      check(static_cast<double>((*step.raw)[i]) == json["raw"][i].get<double>());
  }
  if (json.contains("buttons"))
    check(static_cast<double>(*step.buttons) == json["buttons"].get<double>());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const Family family = kFamilies[data[0] % 3];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<std::string> lines;
  std::istringstream split(text);
  for (std::string line; std::getline(split, line);)
    lines.push_back(line);

  std::istringstream input(text);
  std::vector<ScriptStep> steps;
  try {
    steps = emulator::parse_script(input, family);
  } catch (const ScriptError& error) {
    check_names_a_line(error.what(), lines);
    return 0;
  }
  for (size_t i = 1; i < steps.size(); ++i)
    check(steps[i - 1].at <= steps[i].at);
  for (const std::string& line : lines)
    if (!blank(line)) check_step(line, family);
  return 0;
}
