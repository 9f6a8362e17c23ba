#include "usb_descriptors.h"

#include "usb_requests.h"

namespace ballmouse::sim {

namespace {

std::uint16_t le16(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return static_cast<std::uint16_t>(bytes[offset] | bytes[offset + 1] << 8);
}

std::string at(std::size_t offset) {
  return " (at byte " + std::to_string(offset) + ")";
}

// bLength and bDescriptorType of a descriptor that must be exactly `length` bytes.
bool check_header(std::span<const std::uint8_t> bytes, std::size_t offset, std::uint8_t type,
                  std::size_t length, const char* name, std::vector<std::string>& problems) {
  if (bytes.size() < offset + 2) {
    problems.push_back(std::string(name) + " descriptor missing" + at(offset));
    return false;
  }
  if (bytes[offset] != length || bytes[offset + 1] != type) {
    problems.push_back(std::string(name) + " descriptor has bLength " +
                       std::to_string(bytes[offset]) + " and type " +
                       std::to_string(bytes[offset + 1]) + ", expected " + std::to_string(length) +
                       " and " + std::to_string(type) + at(offset));
    return false;
  }
  if (bytes.size() < offset + length) {
    problems.push_back(std::string(name) + " descriptor cut short" + at(offset));
    return false;
  }
  return true;
}

void append_utf8(std::string& text, std::uint32_t code) {
  if (code < 0x80) {
    text += static_cast<char>(code);
  } else if (code < 0x800) {
    text += static_cast<char>(0xC0 | code >> 6);
    text += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    text += static_cast<char>(0xE0 | code >> 12);
    text += static_cast<char>(0x80 | (code >> 6 & 0x3F));
    text += static_cast<char>(0x80 | (code & 0x3F));
  }
}

}  // namespace

std::optional<DeviceDescriptor> parse_device_descriptor(std::span<const std::uint8_t> bytes,
                                                        std::vector<std::string>& problems) {
  if (!check_header(bytes, 0, kDeviceDescriptor, 18, "device", problems)) return std::nullopt;
  return DeviceDescriptor{le16(bytes, 2), bytes[4],       bytes[5],        bytes[6],
                          bytes[7],       le16(bytes, 8), le16(bytes, 10), le16(bytes, 12),
                          bytes[14],      bytes[15],      bytes[16],       bytes[17]};
}

std::optional<ConfigurationDescriptor> parse_configuration_descriptor(
    std::span<const std::uint8_t> bytes, std::vector<std::string>& problems) {
  if (!check_header(bytes, 0, kConfigurationDescriptor, 9, "configuration", problems)) {
    return std::nullopt;
  }
  ConfigurationDescriptor config{le16(bytes, 2), bytes[4], bytes[5], bytes[6],
                                 bytes[7],       bytes[8], {}};
  if (config.total_length != bytes.size()) {
    problems.push_back("wTotalLength is " + std::to_string(config.total_length) + " but " +
                       std::to_string(bytes.size()) + " bytes came");
    return std::nullopt;
  }
  std::size_t offset = 9;
  while (offset < bytes.size()) {
    const std::uint8_t length = bytes[offset];
    if (length < 2 || offset + length > bytes.size()) {
      problems.push_back("descriptor with bLength " + std::to_string(length) +
                         " runs past wTotalLength" + at(offset));
      return std::nullopt;
    }
    const std::uint8_t type = bytes[offset + 1];
    if (type == kInterfaceDescriptor) {
      if (!check_header(bytes, offset, kInterfaceDescriptor, 9, "interface", problems)) {
        return std::nullopt;
      }
      config.interfaces.push_back({bytes[offset + 2],
                                   bytes[offset + 3],
                                   bytes[offset + 4],
                                   bytes[offset + 5],
                                   bytes[offset + 6],
                                   bytes[offset + 7],
                                   bytes[offset + 8],
                                   std::nullopt,
                                   {}});
    } else if (config.interfaces.empty()) {
      problems.push_back("descriptor of type " + std::to_string(type) + " before any interface" +
                         at(offset));
      return std::nullopt;
    } else if (type == kHidDescriptor) {
      // HID 1.11 6.2.1: 6 bytes, then 3 per class descriptor.
      if (length < 9 || bytes[offset + 5] == 0 || length != 6 + 3 * bytes[offset + 5]) {
        problems.push_back("HID descriptor has bLength " + std::to_string(length) + " for " +
                           std::to_string(bytes[offset + 5]) + " class descriptors" + at(offset));
        return std::nullopt;
      }
      config.interfaces.back().hid =
          HidClassDescriptor{le16(bytes, offset + 2),
                             bytes[offset + 4],
                             bytes[offset + 5],
                             bytes[offset + 6],
                             le16(bytes, offset + 7),
                             {bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                              bytes.begin() + static_cast<std::ptrdiff_t>(offset + length)}};
    } else if (type == kEndpointDescriptor) {
      if (!check_header(bytes, offset, kEndpointDescriptor, 7, "endpoint", problems)) {
        return std::nullopt;
      }
      config.interfaces.back().endpoints.push_back(
          {bytes[offset + 2], bytes[offset + 3], le16(bytes, offset + 4), bytes[offset + 6]});
    }
    offset += length;
  }
  if (config.interfaces.size() != config.interface_count) {
    problems.push_back("bNumInterfaces is " + std::to_string(config.interface_count) + " but " +
                       std::to_string(config.interfaces.size()) + " interfaces follow");
  }
  for (const InterfaceDescriptor& interface : config.interfaces) {
    if (interface.endpoints.size() != interface.endpoint_count) {
      problems.push_back("interface " + std::to_string(interface.number) + " declares " +
                         std::to_string(interface.endpoint_count) + " endpoints but has " +
                         std::to_string(interface.endpoints.size()));
    }
  }
  return config;
}

std::optional<std::vector<std::uint16_t>> parse_language_ids(std::span<const std::uint8_t> bytes,
                                                             std::vector<std::string>& problems) {
  if (bytes.size() < 4 || bytes[0] != bytes.size() || bytes[1] != kStringDescriptor ||
      bytes.size() % 2 != 0) {
    problems.push_back("string descriptor 0 is not a list of language IDs");
    return std::nullopt;
  }
  std::vector<std::uint16_t> languages;
  for (std::size_t offset = 2; offset < bytes.size(); offset += 2) {
    languages.push_back(le16(bytes, offset));
  }
  return languages;
}

std::optional<std::string> parse_string_descriptor(std::span<const std::uint8_t> bytes,
                                                   std::vector<std::string>& problems) {
  if (bytes.size() < 2 || bytes[0] != bytes.size() || bytes[1] != kStringDescriptor ||
      bytes.size() % 2 != 0) {
    problems.push_back("malformed string descriptor (" + std::to_string(bytes.size()) +
                       " bytes, bLength " + std::to_string(bytes.empty() ? 0 : bytes[0]) + ")");
    return std::nullopt;
  }
  std::string text;
  for (std::size_t offset = 2; offset < bytes.size(); offset += 2) {
    append_utf8(text, le16(bytes, offset));
  }
  return text;
}

}  // namespace ballmouse::sim
