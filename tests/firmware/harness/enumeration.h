// Enumeration in the order the Linux USB core and usbhid talk to a new full-speed HID device
// (docs/testing.md §5.4.3), with every answer parsed and checked against USB 2.0 chapter 9 and
// HID 1.11. What the bridge in particular must answer is in bridge_identity.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "board.h"
#include "usb_descriptors.h"
#include "usb_host.h"

namespace ballmouse::sim {

struct EnumeratedDevice {
  std::optional<DeviceDescriptor> device;
  std::vector<std::uint8_t> device_bytes;
  std::optional<ConfigurationDescriptor> configuration;
  std::vector<std::uint8_t> configuration_bytes;
  std::vector<std::uint16_t> languages;
  std::string manufacturer;
  std::string product;
  std::string serial_number;
  std::uint16_t device_status = 0;       // GET_STATUS(device)
  std::uint8_t configuration_value = 0;  // GET_CONFIGURATION after SET_CONFIGURATION(1)
  std::vector<std::uint8_t> report_descriptor;
  std::uint8_t in_endpoint = 0;  // the interrupt IN endpoint the host now polls
  // Everything that did not go as a host expects, in the order it happened. Empty: enumerated.
  std::vector<std::string> problems;

  bool ok() const { return problems.empty(); }
};

// The host's address for the device (any of 1..127 would do; the note uses 7).
constexpr std::uint8_t kDeviceAddress = 7;
// USB 2.0 7.1.7.3: the host waits 100 ms after a connect before the first reset.
constexpr Cycles kConnectDebounce = milliseconds(100);
// USB 2.0 7.1.7.5 and 9.2.6.3: reset recovery, and the time allowed to take an address.
constexpr Cycles kResetRecovery = milliseconds(10);
constexpr Cycles kSetAddressRecovery = milliseconds(2);

// Waits up to `attach_within` for the device to attach, then enumerates it; on success the host
// polls its interrupt IN endpoint once per frame from then on.
EnumeratedDevice enumerate_like_linux(Board& board, UsbHost& host,
                                      Cycles attach_within = milliseconds(2000));

}  // namespace ballmouse::sim
