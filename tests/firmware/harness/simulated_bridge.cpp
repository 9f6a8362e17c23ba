#include "simulated_bridge.h"

#include <stdexcept>

#include "host/emulator/device.h"
#include "protocol/bridge_mapping.h"
#include "protocol/hid_reports.h"

namespace ballmouse::sim {

namespace {

// How long a button is held, and released, while waiting for the bridge to see it.
constexpr Cycles kButtonProbe = milliseconds(250);

// Report 3 of either personality, decoded by its length (hid_reports.h).
std::optional<std::uint32_t> button_usages(const std::vector<std::uint8_t>& report) {
  if (report.empty() || report[0] != kButtonReportId) return std::nullopt;
  const Personality personality = report.size() == kGenericButtonReportLength
                                      ? Personality::generic
                                      : Personality::spacemouse_pro;
  std::uint32_t usages = 0;
  if (!decode_button_report(personality, report.data(), report.size(), &usages)) {
    return std::nullopt;
  }
  return usages;
}

}  // namespace

SimulatedBridge::SimulatedBridge(const std::string& elf_path)
    : board_(elf_path), serial_(board_, kBridgeControlLines), usb_(board_) {}

void SimulatedBridge::connect_device(std::string_view model) {
  auto device = emulator::make_device(model);
  if (!device) throw std::invalid_argument("no emulated device \"" + std::string(model) + "\"");
  serial_.plug(std::move(device));
  serial_.power_on();
}

EnumeratedDevice SimulatedBridge::enumerate(Cycles attach_within) {
  return enumerate_like_linux(board_, usb_, attach_within);
}

std::optional<EnumeratedDevice> SimulatedBridge::wait_for_reenumeration(Cycles within) {
  const int detaches = usb_.detach_count();
  const Cycles deadline = board_.now() + within;
  if (!board_.run_until([&] { return usb_.detach_count() > detaches; }, deadline)) {
    return std::nullopt;
  }
  if (!board_.run_until([&] { return usb_.attached(); }, deadline)) return std::nullopt;
  return enumerate(deadline - board_.now());
}

ControlResult SimulatedBridge::get_report(ReportType type, std::uint8_t id,
                                          std::size_t length_with_id) {
  return usb_.control_read(
      sim::get_report(type, id, kBridgeInterface, static_cast<std::uint16_t>(length_with_id)));
}

ControlResult SimulatedBridge::set_report(ReportType type,
                                          const std::vector<std::uint8_t>& report) {
  const std::uint8_t id = report.empty() ? 0 : report[0];
  return usb_.control_write(
      sim::set_report(type, id, kBridgeInterface, static_cast<std::uint16_t>(report.size())),
      report);
}

std::optional<BridgeSettings> SimulatedBridge::read_settings() {
  const ControlResult result =
      get_report(ReportType::feature, kSettingsReportId, 1 + kBridgeSettingsLength);
  if (!result.ok() || result.data.size() != 1 + kBridgeSettingsLength ||
      result.data[0] != kSettingsReportId) {
    return std::nullopt;
  }
  BridgeSettings settings{};
  if (decode_bridge_settings(result.data.data() + 1, kBridgeSettingsLength, &settings) !=
      SettingsError::none) {
    return std::nullopt;
  }
  return settings;
}

ControlResult SimulatedBridge::write_settings(const BridgeSettings& settings) {
  std::vector<std::uint8_t> report(1 + kBridgeSettingsLength);
  report[0] = kSettingsReportId;
  if (encode_bridge_settings(settings, report.data() + 1) != SettingsError::none) {
    throw std::invalid_argument("write_settings: invalid settings");
  }
  return set_report(ReportType::feature, report);
}

ControlResult SimulatedBridge::set_led(bool on) {
  std::vector<std::uint8_t> report(kLedReportLength);
  encode_led_report(on, report.data());
  return set_report(ReportType::output, report);
}

bool SimulatedBridge::wait_until_device_ready(Cycles deadline, Cycles rest) {
  emulator::PhysicalState state;
  const std::uint32_t button_one = map_buttons(Personality::spacemouse_pro, Model::unknown, 1) |
                                   map_buttons(Personality::generic, Model::unknown, 1);
  bool seen = false;
  while (!seen && board_.now() < deadline) {
    state.buttons ^= 1;
    serial_.set_state(state);
    const Cycles until = std::min(deadline, board_.now() + kButtonProbe);
    seen = board_.run_until(
        [&] {
          for (const InputReport& report : usb_.reports()) {
            const auto usages = button_usages(report.bytes);
            if (usages && (*usages & button_one)) return true;
          }
          return false;
        },
        until);
  }
  state.buttons = 0;
  serial_.set_state(state);
  board_.run_for(rest);
  usb_.take_reports();
  return seen;
}

}  // namespace ballmouse::sim
