#include "event_json.h"

#include <string>
#include <vector>

#include "protocol/names.h"

namespace ballmouse {

namespace {

const char* type_name(EventType type) {
  switch (type) {
    case EventType::motion:
      return "motion";
    case EventType::buttons:
      return "buttons";
    case EventType::device:
      return "device";
    case EventType::error:
      return "error";
    case EventType::reset:
      return "reset";
    case EventType::echo:
      return "echo";
  }
  return "unknown";
}

// Device text is bytes, not UTF-8: bytes from 0x80 up are kept as the Latin-1 code points they
// would be, so the output is always valid JSON and nothing is lost.
std::string text_to_utf8(const std::uint8_t* text, std::size_t length) {
  std::string utf8;
  for (std::size_t i = 0; i < length; ++i) {
    const std::uint8_t byte = text[i];
    if (byte < 0x80) {
      utf8 += static_cast<char>(byte);
    } else {
      utf8 += static_cast<char>(0xC0 | (byte >> 6));
      utf8 += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return utf8;
}

std::string header_text(std::uint8_t header) {
  return text_to_utf8(&header, 1);
}

}  // namespace

nlohmann::ordered_json event_to_json(const Event& event) {
  nlohmann::ordered_json json;
  json["type"] = type_name(event.type);
  switch (event.type) {
    case EventType::motion:
      json["axes"] = std::vector<int>(event.axes, event.axes + kAxisCount);
      json["raw"] = std::vector<int>(event.raw, event.raw + kAxisCount);
      if (event.has_period) json["period"] = event.period;
      break;
    case EventType::buttons:
      json["mask"] = event.mask;
      break;
    case EventType::device:
      json["family"] = family_name(event.device.family);
      json["model"] = model_name(event.device.model);
      if (event.device.firmware[0]) json["firmware"] = event.device.firmware;
      if (event.device.lefty != Lefty::unknown) {
        json["lefty"] = event.device.lefty == Lefty::left_handed;
      }
      break;
    case EventType::error:
      json["what"] = error_name(event.error);
      if (event.header) json["header"] = header_text(event.header);
      if (event.error_bits) json["code"] = event.error_bits;
      if (event.text_length) json["text"] = text_to_utf8(event.text, event.text_length);
      break;
    case EventType::reset:
      json["family"] = family_name(event.device.family);
      break;
    case EventType::echo:
      if (event.header) json["header"] = header_text(event.header);
      if (event.text_length) json["text"] = text_to_utf8(event.text, event.text_length);
      break;
  }
  return json;
}

}  // namespace ballmouse
