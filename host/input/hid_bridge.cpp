#include "hid_bridge.h"

#include <array>

#include "protocol/hid_reports.h"

namespace ballmouse::input {

std::vector<HidDeviceEntry> find_bridges(std::span<const HidDeviceEntry> devices) {
  std::vector<HidDeviceEntry> bridges;
  for (const HidDeviceEntry& entry : devices) {
    if (is_ballmouse_bridge(entry)) bridges.push_back(entry);
  }
  return bridges;
}

bool read_bridge_settings(HidDevice& device, BridgeSettings& settings, std::string& error) {
  std::array<std::uint8_t, 1 + kBridgeSettingsLength> report{};
  report[0] = kSettingsReportId;
  const int length = device.get_feature_report(report);
  if (length < 0) {
    error = "the bridge did not answer GET_REPORT for feature report 0x42";
    return false;
  }
  // hidapi counts the report ID in the length it returns.
  const std::size_t record_length = length > 0 ? static_cast<std::size_t>(length) - 1 : 0;
  const SettingsError status = decode_bridge_settings(report.data() + 1, record_length, &settings);
  if (status != SettingsError::none) {
    error =
        std::string("the bridge's settings record is not valid: ") + settings_error_name(status);
    return false;
  }
  return true;
}

bool write_bridge_settings(HidDevice& device, const BridgeSettings& settings, std::string& error) {
  std::array<std::uint8_t, 1 + kBridgeSettingsLength> report{};
  report[0] = kSettingsReportId;
  const SettingsError status = encode_bridge_settings(settings, report.data() + 1);
  if (status != SettingsError::none) {
    error = settings_error_name(status);
    return false;
  }
  if (device.send_feature_report(report) < 0) {
    error = "the bridge did not take SET_REPORT for feature report 0x42";
    return false;
  }
  return true;
}

bool request_bridge_bootloader(HidDevice& device, std::string& error) {
  std::array<std::uint8_t, 1 + kBootloaderRequestLength> report{};
  report[0] = kBootloaderReportId;
  for (std::size_t i = 0; i < kBootloaderRequestLength; ++i)
    report[1 + i] = static_cast<std::uint8_t>(kBootloaderRequestMagic >> (8 * i));
  if (device.send_feature_report(report) < 0) {
    error =
        "the bridge did not take SET_REPORT for feature report 0x43 (its firmware may be "
        "older than the bootloader request)";
    return false;
  }
  return true;
}

}  // namespace ballmouse::input
