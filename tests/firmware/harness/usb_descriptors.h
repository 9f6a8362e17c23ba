// Parsers for the descriptors a USB host reads at enumeration: the device, configuration (with
// its interface, HID and endpoint descriptors) and string descriptors of USB 2.0 9.6 and
// HID 1.11 6.2.1. Each checks the structure a host relies on (lengths, types, the total length)
// and says what is wrong, byte offset included.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ballmouse::sim {

struct DeviceDescriptor {
  std::uint16_t usb_version;  // bcdUSB
  std::uint8_t device_class;
  std::uint8_t device_subclass;
  std::uint8_t device_protocol;
  std::uint8_t max_packet_size0;
  std::uint16_t vendor_id;
  std::uint16_t product_id;
  std::uint16_t device_version;  // bcdDevice
  std::uint8_t manufacturer_index;
  std::uint8_t product_index;
  std::uint8_t serial_index;
  std::uint8_t configuration_count;
};

struct EndpointDescriptor {
  std::uint8_t address;     // bit 7: IN
  std::uint8_t attributes;  // bits 1-0: 3 = interrupt
  std::uint16_t max_packet_size;
  std::uint8_t interval;  // ms at full speed
};

struct HidClassDescriptor {
  std::uint16_t hid_version;  // bcdHID
  std::uint8_t country_code;
  std::uint8_t class_descriptor_count;
  std::uint8_t report_descriptor_type;  // 0x22
  std::uint16_t report_descriptor_length;
  std::vector<std::uint8_t> bytes;  // as in the configuration (GET_DESCRIPTOR(HID) gives these)
};

struct InterfaceDescriptor {
  std::uint8_t number;
  std::uint8_t alternate;
  std::uint8_t endpoint_count;
  std::uint8_t interface_class;
  std::uint8_t interface_subclass;
  std::uint8_t interface_protocol;
  std::uint8_t string_index;
  std::optional<HidClassDescriptor> hid;
  std::vector<EndpointDescriptor> endpoints;
};

struct ConfigurationDescriptor {
  std::uint16_t total_length;
  std::uint8_t interface_count;
  std::uint8_t value;
  std::uint8_t string_index;
  std::uint8_t attributes;  // bit 7 must be set; bit 6 self-powered; bit 5 remote wake-up
  std::uint8_t max_power;   // 2 mA units
  std::vector<InterfaceDescriptor> interfaces;
};

// Each returns nothing and appends a message to `problems` when the bytes are not a well-formed
// descriptor of its kind.
std::optional<DeviceDescriptor> parse_device_descriptor(std::span<const std::uint8_t> bytes,
                                                        std::vector<std::string>& problems);
// The whole configuration (wTotalLength bytes), every descriptor in it walked by bLength.
std::optional<ConfigurationDescriptor> parse_configuration_descriptor(
    std::span<const std::uint8_t> bytes, std::vector<std::string>& problems);
// String descriptor 0: the language IDs.
std::optional<std::vector<std::uint16_t>> parse_language_ids(std::span<const std::uint8_t> bytes,
                                                             std::vector<std::string>& problems);
// Any other string descriptor: UTF-16LE text, converted to UTF-8.
std::optional<std::string> parse_string_descriptor(std::span<const std::uint8_t> bytes,
                                                   std::vector<std::string>& problems);

}  // namespace ballmouse::sim
