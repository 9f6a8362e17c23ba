// The SETUP packets the simulated host sends: the standard requests of USB 2.0 chapter 9 and the
// HID class requests of HID 1.11 section 7.2, with the field values those documents give.
#pragma once

#include <cstdint>

namespace ballmouse::sim {

struct SetupPacket {
  std::uint8_t request_type;
  std::uint8_t request;
  std::uint16_t value;
  std::uint16_t index;
  std::uint16_t length;
};

// USB 2.0 table 9-5 and HID 1.11 7.1: descriptor types.
enum DescriptorType : std::uint8_t {
  kDeviceDescriptor = 1,
  kConfigurationDescriptor = 2,
  kStringDescriptor = 3,
  kInterfaceDescriptor = 4,
  kEndpointDescriptor = 5,
  kDeviceQualifierDescriptor = 6,
  kBosDescriptor = 15,
  kHidDescriptor = 0x21,
  kHidReportDescriptor = 0x22,
};

// HID 1.11 7.2.1: the high byte of wValue in GET_REPORT and SET_REPORT.
enum class ReportType : std::uint8_t { input = 1, output = 2, feature = 3 };

constexpr std::uint16_t kEnglishUs = 0x0409;

// bmRequestType: direction, type and recipient (USB 2.0 table 9-2).
constexpr std::uint8_t kDeviceToHost = 0x80;
constexpr std::uint8_t kStandardDevice = 0x00;
constexpr std::uint8_t kStandardInterface = 0x01;
constexpr std::uint8_t kStandardEndpoint = 0x02;
constexpr std::uint8_t kClassInterface = 0x21;
constexpr std::uint8_t kVendorDevice = 0x40;

constexpr SetupPacket get_status() {
  return {kDeviceToHost | kStandardDevice, 0, 0, 0, 2};
}
constexpr SetupPacket clear_endpoint_halt(std::uint8_t endpoint_address) {
  return {kStandardEndpoint, 1, 0, endpoint_address, 0};  // feature selector 0: ENDPOINT_HALT
}
constexpr SetupPacket set_address(std::uint8_t address) {
  return {kStandardDevice, 5, address, 0, 0};
}
constexpr SetupPacket get_descriptor(std::uint8_t type, std::uint8_t index, std::uint16_t length,
                                     std::uint16_t language = 0) {
  return {kDeviceToHost | kStandardDevice, 6, static_cast<std::uint16_t>(type << 8 | index),
          language, length};
}
constexpr SetupPacket get_configuration() {
  return {kDeviceToHost | kStandardDevice, 8, 0, 0, 1};
}
constexpr SetupPacket set_configuration(std::uint8_t value) {
  return {kStandardDevice, 9, value, 0, 0};
}

// HID 1.11 7.1.1: class descriptors are fetched with a standard request to the interface.
constexpr SetupPacket get_report_descriptor(std::uint16_t interface, std::uint16_t length) {
  return {kDeviceToHost | kStandardInterface, 6,
          static_cast<std::uint16_t>(kHidReportDescriptor << 8), interface, length};
}
constexpr SetupPacket get_report(ReportType type, std::uint8_t id, std::uint16_t interface,
                                 std::uint16_t length) {
  return {kDeviceToHost | kClassInterface, 0x01,
          static_cast<std::uint16_t>(static_cast<std::uint8_t>(type) << 8 | id), interface, length};
}
constexpr SetupPacket get_idle(std::uint8_t report_id, std::uint16_t interface) {
  return {kDeviceToHost | kClassInterface, 0x02, report_id, interface, 1};
}
constexpr SetupPacket set_report(ReportType type, std::uint8_t id, std::uint16_t interface,
                                 std::uint16_t length) {
  return {kClassInterface, 0x09,
          static_cast<std::uint16_t>(static_cast<std::uint8_t>(type) << 8 | id), interface, length};
}
// Duration in 4 ms units; 0 is "only on change" (HID 1.11 7.2.4).
constexpr SetupPacket set_idle(std::uint8_t duration, std::uint8_t report_id,
                               std::uint16_t interface) {
  return {kClassInterface, 0x0A, static_cast<std::uint16_t>(duration << 8 | report_id), interface,
          0};
}

}  // namespace ballmouse::sim
