// The whole rig of docs/testing.md §5: the bridge's chip running the real ELF, an emulated serial
// device on its USART1 wired by the bridge's pin map, and a USB host. Tests, the latency
// benchmark and the test-only hidapi drive the bridge through this one object.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "board.h"
#include "enumeration.h"
#include "protocol/bridge_settings.h"
#include "serial_peer.h"
#include "usb_host.h"

namespace ballmouse::sim {

// docs/bridge.md §10: the handshake lines, through the inverting MAX3232.
constexpr ControlLines kBridgeControlLines = {Pin{'C', 6}, Pin{'D', 4}, Pin{'D', 7}, true};

// USB 2.0 9.6 and docs/bridge.md §3.1: the bridge's one HID interface.
constexpr std::uint16_t kBridgeInterface = 0;

class SimulatedBridge {
 public:
  explicit SimulatedBridge(const std::string& elf_path = bridge_elf_path());

  Board& board() { return board_; }
  SerialPeer& serial() { return serial_; }
  UsbHost& usb() { return usb_; }

  // Puts an emulated device (host/emulator short name) on the cable and switches it on.
  void connect_device(std::string_view model);

  // Waits up to `attach_within` for the bridge to attach, then enumerates it like Linux; the
  // host polls its reports from then on.
  EnumeratedDevice enumerate(Cycles attach_within = milliseconds(2000));
  // Waits up to `within` for the bridge to detach and attach again (docs/bridge.md §6: after
  // a change of USB identity), then enumerates it. Nothing when it never re-attached.
  std::optional<EnumeratedDevice> wait_for_reenumeration(Cycles within);

  // HID class requests on the interface; reports carry their ID in byte 0 (HID 1.11 7.2).
  ControlResult get_report(ReportType type, std::uint8_t id, std::size_t length_with_id);
  ControlResult set_report(ReportType type, const std::vector<std::uint8_t>& report);
  // Feature report 0x42 decoded; nothing when the request or the record failed.
  std::optional<BridgeSettings> read_settings();
  ControlResult write_settings(const BridgeSettings& settings);
  ControlResult set_led(bool on);

  // Waits until the bridge reports the device's button 1 (pressed for the detection, released
  // again), so the device counts as detected and initialised; then lets it rest for `rest` and
  // drops every report polled so far. Returns false if it did not happen by `deadline`.
  bool wait_until_device_ready(Cycles deadline, Cycles rest = milliseconds(1000));

  void run_for(Cycles cycles) { board_.run_for(cycles); }
  std::vector<InputReport> take_reports() { return usb_.take_reports(); }

 private:
  Board board_;
  SerialPeer serial_;
  UsbHost usb_;
};

}  // namespace ballmouse::sim
