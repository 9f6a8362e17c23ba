#include "bridge_identity.h"

#include <algorithm>
#include <cstdio>

#include "protocol/hid_descriptor.h"
#include "protocol/hid_reports.h"

namespace ballmouse::sim {

namespace {

std::string hex4(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04X", value);
  return text;
}

void expect(bool condition, const std::string& problem, std::vector<std::string>& problems) {
  if (!condition) problems.push_back(problem);
}

}  // namespace

BridgeIdentity expected_identity(const BridgeSettings& settings) {
  const UsbId id = bridge_usb_id(settings);
  if (settings.personality == Personality::generic) {
    return {id, "ballmouse", "ballmouse bridge (test ID)"};
  }
  // docs/bridge.md §1: macOS 3DxWare checks the manufacturer string.
  if (settings.pro_usb_id == ProUsbId::pro_wired_046d_c62b) {
    return {id, "3Dconnexion", "SpaceMouse Pro"};
  }
  return {id, "3Dconnexion", "SpaceMouse Pro Wireless"};
}

bool is_bridge_serial_number(const std::string& serial_number) {
  constexpr std::string_view kPrefix = "ballmouse-";
  constexpr std::size_t kDigits = 20;
  if (serial_number.size() != kPrefix.size() + kDigits || !serial_number.starts_with(kPrefix)) {
    return false;
  }
  return std::all_of(serial_number.begin() + kPrefix.size(), serial_number.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'F'); });
}

std::vector<std::string> identity_problems(const EnumeratedDevice& device,
                                           const BridgeSettings& settings) {
  std::vector<std::string> problems;
  if (!device.device || !device.configuration) {
    problems.push_back("no device or configuration descriptor to check");
    return problems;
  }
  const BridgeIdentity identity = expected_identity(settings);
  const DeviceDescriptor& dev = *device.device;
  expect(dev.vendor_id == identity.usb_id.vendor && dev.product_id == identity.usb_id.product,
         "VID:PID " + hex4(dev.vendor_id) + ":" + hex4(dev.product_id) + ", expected " +
             hex4(identity.usb_id.vendor) + ":" + hex4(identity.usb_id.product),
         problems);
  // docs/bridge.md §3: USB 2.00, class defined per interface, one configuration.
  expect(dev.usb_version == 0x0200, "bcdUSB " + hex4(dev.usb_version) + ", expected 0200",
         problems);
  expect(dev.device_class == 0 && dev.device_subclass == 0 && dev.device_protocol == 0,
         "device class/subclass/protocol not 0/0/0", problems);
  expect(dev.configuration_count == 1, "more than one configuration", problems);
  expect(dev.max_packet_size0 == 64,
         "bMaxPacketSize0 " + std::to_string(dev.max_packet_size0) +
             ", docs/bridge.md §3.1 documents 64",
         problems);

  expect(device.manufacturer == identity.manufacturer,
         "manufacturer \"" + device.manufacturer + "\", expected \"" + identity.manufacturer + "\"",
         problems);
  expect(device.product == identity.product,
         "product \"" + device.product + "\", expected \"" + identity.product + "\"", problems);
  expect(is_bridge_serial_number(device.serial_number),
         "serial number \"" + device.serial_number + "\" is not ballmouse- and 20 hex digits",
         problems);
  expect(
      std::find(device.languages.begin(), device.languages.end(), 0x0409) != device.languages.end(),
      "string 0 does not list English (0x0409)", problems);

  const ConfigurationDescriptor& config = *device.configuration;
  expect(config.interfaces.size() == 1, "not exactly one interface", problems);
  // docs/bridge.md §3: bus-powered.
  expect(!(config.attributes & 0x40), "the configuration claims to be self-powered", problems);
  expect(device.configuration_value == config.value, "not configured", problems);
  if (config.interfaces.empty()) return problems;
  const InterfaceDescriptor& interface = config.interfaces[0];
  // docs/bridge.md §3: HID, no boot protocol.
  expect(interface.interface_class == 3 && interface.interface_subclass == 0 &&
             interface.interface_protocol == 0,
         "interface class/subclass/protocol not 3/0/0", problems);

  std::size_t length = 0;
  const std::uint8_t* descriptor = hid_report_descriptor(settings.personality, &length);
  expect(interface.hid && interface.hid->report_descriptor_length == length,
         "the HID descriptor does not declare the " + std::to_string(length) +
             "-byte report descriptor",
         problems);
  expect(std::equal(device.report_descriptor.begin(), device.report_descriptor.end(), descriptor,
                    descriptor + length) &&
             device.report_descriptor.size() == length,
         "the report descriptor differs from protocol/hid_descriptor.h", problems);

  // docs/bridge.md §3: one interrupt IN endpoint at 1 ms, large enough for every input report; an
  // OUT endpoint, if any, numbered at most 4 (checked at enumeration).
  int interrupt_in = 0;
  for (const EndpointDescriptor& endpoint : interface.endpoints) {
    if (!(endpoint.address & 0x80) || (endpoint.attributes & 0x03) != 0x03) continue;
    ++interrupt_in;
    expect(endpoint.interval == 1, "bInterval " + std::to_string(endpoint.interval) + ", not 1",
           problems);
    expect(endpoint.max_packet_size >= kMaxInputReportLength,
           "wMaxPacketSize " + std::to_string(endpoint.max_packet_size) +
               " is below the largest input report",
           problems);
  }
  expect(interrupt_in == 1, "not exactly one interrupt IN endpoint", problems);
  return problems;
}

}  // namespace ballmouse::sim
