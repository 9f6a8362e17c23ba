// What every layer of the device stack shares: the SETUP packet, the request and descriptor codes
// of USB 2.0 chapter 9 and HID 1.11, and the descriptor layouts, each with its size checked.
// Multi-byte fields are little-endian on the wire, as they are on the AVR.
#pragma once

#include <stdint.h>

namespace ballmouse {

// USB 2.0 9.3.
struct __attribute__((packed)) SetupPacket {
  uint8_t request_type;  // bmRequestType
  uint8_t request;       // bRequest
  uint16_t value;
  uint16_t index;
  uint16_t length;
};
static_assert(sizeof(SetupPacket) == 8, "a SETUP packet is 8 bytes");

// bmRequestType (USB 2.0 table 9-2): direction in bit 7, type in bits 6-5, recipient in 4-0.
constexpr uint8_t kDirectionIn = 0x80;
enum class RequestKind : uint8_t { standard, class_specific, vendor, reserved };
enum class Recipient : uint8_t { device, interface, endpoint, other };

inline bool is_device_to_host(const SetupPacket& setup) {
  return (setup.request_type & kDirectionIn) != 0;
}
inline RequestKind request_kind(const SetupPacket& setup) {
  return static_cast<RequestKind>(setup.request_type >> 5 & 0x03);
}
// Reserved recipient codes (4-31) come back as Recipient::other.
inline Recipient recipient(const SetupPacket& setup) {
  const uint8_t code = setup.request_type & 0x1F;
  return code <= 2 ? static_cast<Recipient>(code) : Recipient::other;
}
inline uint8_t value_low(const SetupPacket& setup) {
  return static_cast<uint8_t>(setup.value & 0xFF);
}
inline uint8_t value_high(const SetupPacket& setup) {
  return static_cast<uint8_t>(setup.value >> 8);
}

// Standard requests (table 9-4).
constexpr uint8_t kGetStatus = 0;
constexpr uint8_t kClearFeature = 1;
constexpr uint8_t kSetFeature = 3;
constexpr uint8_t kSetAddress = 5;
constexpr uint8_t kGetDescriptor = 6;
constexpr uint8_t kGetConfiguration = 8;
constexpr uint8_t kSetConfiguration = 9;
constexpr uint8_t kGetInterface = 10;
constexpr uint8_t kSetInterface = 11;

// Feature selectors (table 9-6).
constexpr uint16_t kEndpointHaltFeature = 0;

// Descriptor types (table 9-5; HID 1.11 7.1).
constexpr uint8_t kDeviceDescriptorType = 1;
constexpr uint8_t kConfigurationDescriptorType = 2;
constexpr uint8_t kStringDescriptorType = 3;
constexpr uint8_t kInterfaceDescriptorType = 4;
constexpr uint8_t kEndpointDescriptorType = 5;
constexpr uint8_t kHidDescriptorType = 0x21;
constexpr uint8_t kReportDescriptorType = 0x22;

// HID class requests (HID 1.11 7.2) and the report types in GET/SET_REPORT's wValue.
constexpr uint8_t kHidGetReport = 0x01;
constexpr uint8_t kHidGetIdle = 0x02;
constexpr uint8_t kHidSetReport = 0x09;
constexpr uint8_t kHidSetIdle = 0x0A;
constexpr uint8_t kHidInputReport = 1;
constexpr uint8_t kHidOutputReport = 2;
constexpr uint8_t kHidFeatureReport = 3;

// Table 9-8.
struct __attribute__((packed)) DeviceDescriptor {
  uint8_t length;
  uint8_t descriptor_type;
  uint16_t usb_version;  // BCD
  uint8_t device_class;
  uint8_t device_subclass;
  uint8_t device_protocol;
  uint8_t max_packet_size0;
  uint16_t vendor_id;
  uint16_t product_id;
  uint16_t device_version;  // BCD
  uint8_t manufacturer_string;
  uint8_t product_string;
  uint8_t serial_number_string;
  uint8_t configuration_count;
};
static_assert(sizeof(DeviceDescriptor) == 18, "USB 2.0 table 9-8");

// Table 9-10.
struct __attribute__((packed)) ConfigurationDescriptor {
  uint8_t length;
  uint8_t descriptor_type;
  uint16_t total_length;
  uint8_t interface_count;
  uint8_t configuration_value;
  uint8_t configuration_string;
  uint8_t attributes;
  uint8_t max_power;  // units of 2 mA
};
static_assert(sizeof(ConfigurationDescriptor) == 9, "USB 2.0 table 9-10");

// Table 9-12.
struct __attribute__((packed)) InterfaceDescriptor {
  uint8_t length;
  uint8_t descriptor_type;
  uint8_t interface_number;
  uint8_t alternate_setting;
  uint8_t endpoint_count;
  uint8_t interface_class;
  uint8_t interface_subclass;
  uint8_t interface_protocol;
  uint8_t interface_string;
};
static_assert(sizeof(InterfaceDescriptor) == 9, "USB 2.0 table 9-12");

// HID 1.11 6.2.1, with its one class descriptor (the report descriptor).
struct __attribute__((packed)) HidDescriptor {
  uint8_t length;
  uint8_t descriptor_type;
  uint16_t hid_version;  // BCD
  uint8_t country_code;
  uint8_t descriptor_count;
  uint8_t report_descriptor_type;
  uint16_t report_descriptor_length;
};
static_assert(sizeof(HidDescriptor) == 9, "HID 1.11 6.2.1");

// Table 9-13.
struct __attribute__((packed)) EndpointDescriptor {
  uint8_t length;
  uint8_t descriptor_type;
  uint8_t endpoint_address;
  uint8_t attributes;
  uint16_t max_packet_size;
  uint8_t interval;
};
static_assert(sizeof(EndpointDescriptor) == 7, "USB 2.0 table 9-13");

}  // namespace ballmouse
