#include "recording.h"

#include "host/common/json_text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "host/input/button_set_json.h"

namespace ballmouse::input {

namespace {

const char* kind_name(InputEvent::Kind kind) {
  switch (kind) {
    case InputEvent::Kind::motion:
      return "motion";
    case InputEvent::Kind::buttons:
      return "buttons";
    case InputEvent::Kind::connected:
      return "connected";
    case InputEvent::Kind::disconnected:
      return "disconnected";
    case InputEvent::Kind::error:
      return "error";
  }
  return "error";
}

InputEvent::Kind kind_from_name(const std::string& name) {
  for (const auto kind :
       {InputEvent::Kind::motion, InputEvent::Kind::buttons, InputEvent::Kind::connected,
        InputEvent::Kind::disconnected, InputEvent::Kind::error}) {
    if (name == kind_name(kind)) return kind;
  }
  throw RecordingError("unknown type \"" + name +
                       "\" (motion, buttons, connected, disconnected or error)");
}

std::string optional_text(const nlohmann::json& line, const char* key) {
  if (!line.contains(key)) return {};
  if (!line[key].is_string()) throw RecordingError(std::string("\"") + key + "\" must be text");
  return line[key].get<std::string>();
}

std::array<std::int16_t, kAxisCount> axes_from(const nlohmann::json& line) {
  const auto& axes = line.contains("axes") ? line["axes"] : nlohmann::json();
  if (!axes.is_array() || axes.size() != kAxisCount) {
    throw RecordingError("\"axes\" must be a list of 6 integers");
  }
  std::array<std::int16_t, kAxisCount> values{};
  for (int i = 0; i < kAxisCount; ++i) {
    if (!axes[i].is_number_integer() || axes[i].get<std::int64_t>() < -32768 ||
        axes[i].get<std::int64_t>() > 32767) {
      throw RecordingError("\"axes\" must be a list of 6 integers from -32768 to 32767");
    }
    values[i] = static_cast<std::int16_t>(axes[i].get<std::int64_t>());
  }
  return values;
}

ButtonSet buttons_from(const nlohmann::json& line) {
  ButtonSet buttons;
  std::string error;
  if (!get_buttons(line, buttons, error)) throw RecordingError(error);
  return buttons;
}

RecordedEvent recorded_from(const nlohmann::json& line) {
  if (!line.is_object()) throw RecordingError("not a JSON object");
  if (!line.contains("t") || !line["t"].is_number() || !(line["t"].get<double>() >= 0) ||
      !std::isfinite(line["t"].get<double>())) {
    throw RecordingError("\"t\" must be the seconds since the start, 0 or more");
  }
  if (!line.contains("type") || !line["type"].is_string()) {
    throw RecordingError("\"type\" is missing");
  }
  RecordedEvent recorded;
  recorded.offset = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(line["t"].get<double>()));
  InputEvent& event = recorded.event;
  event.kind = kind_from_name(line["type"].get<std::string>());
  event.device = optional_text(line, "device");
  switch (event.kind) {
    case InputEvent::Kind::motion:
      event.axes = axes_from(line);
      break;
    case InputEvent::Kind::buttons:
      event.buttons = buttons_from(line);
      break;
    case InputEvent::Kind::connected:
    case InputEvent::Kind::disconnected:
      event.message = optional_text(line, "message");
      break;
    case InputEvent::Kind::error:
      event.message = optional_text(line, "what");
      break;
  }
  return recorded;
}

}  // namespace

nlohmann::ordered_json input_event_to_json(const InputEvent& event) {
  nlohmann::ordered_json json;
  json["type"] = kind_name(event.kind);
  switch (event.kind) {
    case InputEvent::Kind::motion:
      json["axes"] = std::vector<int>(event.axes.begin(), event.axes.end());
      break;
    case InputEvent::Kind::buttons:
      put_buttons(json, event.buttons);
      break;
    case InputEvent::Kind::connected:
    case InputEvent::Kind::disconnected:
      json["device"] = event.device;
      json["message"] = event.message;
      break;
    case InputEvent::Kind::error:
      json["what"] = event.message;
      if (!event.device.empty()) json["device"] = event.device;
      break;
  }
  return json;
}

std::string recorded_event_line(const InputEvent& event, Clock::time_point start) {
  const auto micros =
      std::chrono::duration_cast<std::chrono::microseconds>(event.time - start).count();
  nlohmann::ordered_json line;
  line["t"] = static_cast<double>(std::max<std::int64_t>(micros, 0)) / 1e6;
  const nlohmann::ordered_json fields = input_event_to_json(event);
  for (const auto& [key, value] : fields.items())
    line[key] = value;
  return to_json_line(line) + '\n';
}

std::vector<RecordedEvent> read_recording(std::istream& in) {
  std::vector<RecordedEvent> events;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json line;
    try {
      line = parse_json(text);
    } catch (const nlohmann::json::parse_error& error) {
      throw RecordingError(describe_json_syntax_error(error, text, number));
    }
    try {
      events.push_back(recorded_from(line));
    } catch (const RecordingError& error) {
      throw RecordingError(std::to_string(number) + ": " + error.what());
    }
  }
  std::stable_sort(
      events.begin(), events.end(),
      [](const RecordedEvent& a, const RecordedEvent& b) { return a.offset < b.offset; });
  return events;
}

}  // namespace ballmouse::input
