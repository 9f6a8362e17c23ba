#include "host/serve/virtual_bridge.h"

#include "protocol/bridge_mapping.h"
#include "protocol/hid_descriptor.h"

namespace ballmouse::serve {

VirtualBridge::VirtualBridge(const BridgeSettings& settings, std::uint32_t now_ms)
    : settings_(settings), profile_(personality_profile(settings.personality)) {
  pacer_.restart(now_ms);
}

void VirtualBridge::on_event(const input::InputEvent& event, Family family, Model model) {
  if (event.kind == input::InputEvent::Kind::motion) {
    int16_t hid_axes[kAxisCount];
    map_motion(settings_, family, event.axes.data(), hid_axes);
    pacer_.on_motion(hid_axes);
  } else if (event.kind == input::InputEvent::Kind::buttons) {
    pacer_.on_buttons(
        map_buttons(profile_, model, static_cast<std::uint16_t>(event.buttons.low_mask())));
  }
}

void VirtualBridge::on_device_lost() {
  const int16_t rest[kAxisCount] = {};
  pacer_.on_motion(rest);
  pacer_.on_buttons(0);
}

void VirtualBridge::on_host_opened(std::uint32_t now_ms) {
  pacer_.resend_state(now_ms);
}

std::vector<std::uint8_t> VirtualBridge::take_report(std::uint32_t now_ms) {
  std::uint8_t report[kMaxInputReportLength];
  const std::uint8_t length = pacer_.take_report(settings_, profile_, true, now_ms, report);
  return {report, report + length};
}

std::optional<std::uint32_t> VirtualBridge::next_report_in_ms(std::uint32_t now_ms) const {
  if (pacer_.report_due(settings_, true, now_ms)) return 0;
  std::uint32_t at_ms = 0;
  if (!pacer_.next_repeat(settings_, &at_ms)) return std::nullopt;
  // Modular time, as the pacer counts it: a repeat already due reads as 0.
  const std::uint32_t left = at_ms - now_ms;
  return left > settings_.report_period_ms ? 0 : left;
}

std::optional<std::vector<std::uint8_t>> VirtualBridge::get_report(UhidReportType type,
                                                                   std::uint8_t report_id) const {
  std::vector<std::uint8_t> report;
  switch (type) {
    case UhidReportType::input: {
      std::uint8_t buffer[kMaxInputReportLength];
      const std::uint8_t length = pacer_.current_report(report_id, profile_, buffer);
      if (length == 0) return std::nullopt;
      report.assign(buffer, buffer + length);
      return report;
    }
    case UhidReportType::output: {
      if (report_id != kLedReportId) return std::nullopt;
      std::uint8_t buffer[kLedReportLength];
      encode_led_report(host_led_, buffer);
      report.assign(buffer, buffer + kLedReportLength);
      return report;
    }
    case UhidReportType::feature: {
      const std::size_t length = feature_report_length(profile_, report_id);
      if (length == 0) return std::nullopt;
      // docs/bridge.md §2: the 3Dconnexion vendor features read as zeros.
      report.assign(length + 1, 0);
      report[0] = report_id;
      if (report_id == kSettingsReportId) encode_bridge_settings(settings_, report.data() + 1);
      return report;
    }
  }
  return std::nullopt;
}

VirtualBridge::SetReport VirtualBridge::set_report(UhidReportType type,
                                                   std::span<const std::uint8_t> report,
                                                   BridgeSettings& settings) {
  if (report.empty()) return SetReport::refused;
  const std::uint8_t report_id = report[0];
  if (type == UhidReportType::output) {
    bool led_on = false;
    if (report_id != kLedReportId || report.size() != kLedReportLength ||
        !decode_led_report(report.data(), report.size(), &led_on)) {
      return SetReport::refused;
    }
    host_led_ = led_on;
    return SetReport::accepted;
  }
  if (type != UhidReportType::feature) return SetReport::refused;
  const std::size_t expected = feature_report_length(profile_, report_id);
  if (expected == 0 || report.size() != expected + 1) return SetReport::refused;
  if (report_id != kSettingsReportId) return SetReport::accepted;  // vendor: accepted, ignored
  settings = settings_;
  if (decode_bridge_settings(report.data() + 1, expected, &settings) != SettingsError::none) {
    return SetReport::refused;
  }
  return SetReport::new_settings;
}

void VirtualBridge::apply_settings(const BridgeSettings& settings) {
  settings_ = settings;
  profile_ = personality_profile(settings.personality);
}

}  // namespace ballmouse::serve
