#include "hid_bridge_settings_text.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "protocol/personality_profile.h"

namespace ballmouse::input {
namespace {

constexpr std::array<std::string_view, kAxisCount> kAxisNames = {"x", "y", "z", "rx", "ry", "rz"};
constexpr std::array<std::string_view, 8> kKeys = {"personality",   "pro-usb-id", "axes",
                                                   "sensitivity",   "dead-zone",  "dominant-axis",
                                                   "report-period", "keep-alive"};

std::string on_off(bool value) {
  return value ? "on" : "off";
}

std::string axes_text(const AxisMap& map) {
  std::string text;
  for (int axis = 0; axis < kAxisCount; ++axis) {
    if (axis != 0) text += ",";
    if (map.sign[axis] < 0) text += "-";
    text += map.source[axis] < kAxisCount ? kAxisNames[map.source[axis]] : "?";
  }
  return text;
}

std::string sensitivity_text(std::uint16_t fixed_point) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, fixed_point / 256.0);
  return std::string(text, result.ptr);
}

bool parse_on_off(std::string_view value, bool& out) {
  if (value == "on") {
    out = true;
  } else if (value == "off") {
    out = false;
  } else {
    return false;
  }
  return true;
}

bool parse_personality(std::string_view value, Personality& out) {
  for (std::uint8_t i = 0; i < kPersonalityTable.count; ++i) {
    const PersonalityProfile profile = personality_row(kPersonalityTable, i);
    if (value == profile.name) {
      out = profile.personality;
      return true;
    }
  }
  return false;
}

// "spacemouse-pro or generic": the rows' names in table order.
std::string personality_names() {
  std::string names;
  for (std::uint8_t i = 0; i < kPersonalityTable.count; ++i) {
    if (i != 0) names += i + 1 == kPersonalityTable.count ? " or " : ", ";
    names += personality_row(kPersonalityTable, i).name;
  }
  return names;
}

bool parse_integer(std::string_view value, long minimum, long maximum, long& out) {
  const auto result = std::from_chars(value.data(), value.data() + value.size(), out);
  return result.ec == std::errc() && result.ptr == value.data() + value.size() && out >= minimum &&
         out <= maximum;
}

bool parse_axes(std::string_view value, AxisMap& map) {
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const std::size_t comma = value.find(',');
    if ((comma == std::string_view::npos) != (axis == kAxisCount - 1)) return false;
    std::string_view item = value.substr(0, comma);
    value.remove_prefix(comma == std::string_view::npos ? value.size() : comma + 1);
    map.sign[axis] = 1;
    if (item.starts_with('-')) {
      map.sign[axis] = -1;
      item.remove_prefix(1);
    }
    bool found = false;
    for (int source = 0; source < kAxisCount; ++source) {
      if (item == kAxisNames[source]) {
        map.source[axis] = static_cast<std::uint8_t>(source);
        found = true;
      }
    }
    if (!found) return false;
  }
  return true;
}

// 1/256 steps; the nearest one to what was written.
bool parse_sensitivity(std::string_view value, std::uint16_t& out) {
  double number = 0;
  const auto result = std::from_chars(value.data(), value.data() + value.size(), number);
  if (result.ec != std::errc() || result.ptr != value.data() + value.size()) return false;
  const double fixed_point = std::round(number * 256.0);
  if (!(fixed_point >= kSensitivityMin && fixed_point <= kSensitivityMax)) return false;
  out = static_cast<std::uint16_t>(fixed_point);
  return true;
}

bool apply(BridgeSettings& settings, std::string_view key, std::string_view value) {
  long number = 0;
  if (key == "personality") {
    return parse_personality(value, settings.personality);
  } else if (key == "pro-usb-id") {
    if (value == "256f:c631") {
      settings.pro_usb_id = ProUsbId::pro_wireless_256f_c631;
    } else if (value == "046d:c62b") {
      settings.pro_usb_id = ProUsbId::pro_wired_046d_c62b;
    } else {
      return false;
    }
  } else if (key == "axes") {
    return parse_axes(value, settings.axis_map);
  } else if (key == "sensitivity") {
    return parse_sensitivity(value, settings.sensitivity);
  } else if (key == "dead-zone") {
    if (!parse_integer(value, 0, kDeadZoneMax, number)) return false;
    settings.dead_zone = static_cast<std::uint8_t>(number);
  } else if (key == "dominant-axis") {
    return parse_on_off(value, settings.dominant_axis);
  } else if (key == "report-period") {
    if (!parse_integer(value, kReportPeriodMinMs, kReportPeriodMaxMs, number)) return false;
    settings.report_period_ms = static_cast<std::uint8_t>(number);
  } else if (key == "keep-alive") {
    return parse_on_off(value, settings.keep_alive);
  }
  return true;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> format_bridge_settings(
    const BridgeSettings& settings) {
  // Shown under generic too, since switching back restores it.
  BridgeSettings as_pro = settings;
  as_pro.personality = Personality::spacemouse_pro;
  const UsbId pro_id = bridge_usb_id(as_pro);
  char usb_id[16];
  std::snprintf(usb_id, sizeof usb_id, "%04x:%04x", pro_id.vendor, pro_id.product);
  return {
      {"personality", personality_profile(settings.personality).name},
      {"pro-usb-id", usb_id},
      {"axes", axes_text(settings.axis_map)},
      {"sensitivity", sensitivity_text(settings.sensitivity)},
      {"dead-zone", std::to_string(settings.dead_zone)},
      {"dominant-axis", on_off(settings.dominant_axis)},
      {"report-period", std::to_string(settings.report_period_ms)},
      {"keep-alive", on_off(settings.keep_alive)},
  };
}

std::vector<std::string_view> bridge_setting_keys() {
  return std::vector<std::string_view>(kKeys.begin(), kKeys.end());
}

std::string bridge_setting_values(std::string_view key) {
  if (key == "personality") return personality_names();
  if (key == "pro-usb-id") return "256f:c631 or 046d:c62b";
  if (key == "axes") return "six of x, y, z, rx, ry, rz, comma-separated, each may start with -";
  if (key == "sensitivity") return "a number from 0.0625 to 16";
  if (key == "dead-zone") return "an integer from 0 to 100";
  if (key == "report-period") return "an integer from 4 to 64 (ms)";
  return "on or off";
}

bool set_bridge_setting(BridgeSettings& settings, std::string_view key, std::string_view value,
                        std::string& error) {
  if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
    error = "unknown setting \"" + std::string(key) + "\"";
    return false;
  }
  BridgeSettings changed = settings;
  if (!apply(changed, key, value)) {
    error = std::string(key) + " takes " + bridge_setting_values(key) + ", not \"" +
            std::string(value) + "\"";
    return false;
  }
  settings = changed;
  return true;
}

}  // namespace ballmouse::input
