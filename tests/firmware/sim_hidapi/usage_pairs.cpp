#include "usage_pairs.h"

namespace ballmouse::hidsim {

namespace {

// HID 1.11 6.2.2.2 and 6.2.2.3: item prefixes.
constexpr std::uint8_t kLongItem = 0xFE;
constexpr std::uint8_t kUsagePage = 0x04;
constexpr std::uint8_t kUsage = 0x08;
constexpr std::uint8_t kInput = 0x80;
constexpr std::uint8_t kOutput = 0x90;
constexpr std::uint8_t kCollection = 0xA0;
constexpr std::uint8_t kFeature = 0xB0;
constexpr std::uint8_t kEndCollection = 0xC0;

std::uint32_t item_data(std::span<const std::uint8_t> bytes, std::size_t offset, std::size_t size) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < size; ++i)
    value |= std::uint32_t{bytes[offset + i]} << (8 * i);
  return value;
}

}  // namespace

std::vector<UsagePair> collection_usages(std::span<const std::uint8_t> report_descriptor) {
  std::vector<UsagePair> pairs;
  std::uint16_t usage_page = 0;
  std::uint16_t usage = 0;
  bool usage_in_scope = false;
  for (std::size_t offset = 0; offset < report_descriptor.size();) {
    const std::uint8_t prefix = report_descriptor[offset];
    if (prefix == kLongItem) {
      if (offset + 1 >= report_descriptor.size()) break;
      offset += 3 + report_descriptor[offset + 1];
      continue;
    }
    const std::size_t size = (prefix & 0x03) == 3 ? 4 : prefix & 0x03;
    if (offset + 1 + size > report_descriptor.size()) break;
    const std::uint32_t data = item_data(report_descriptor, offset + 1, size);
    switch (prefix & 0xFC) {
      case kUsagePage:
        usage_page = static_cast<std::uint16_t>(data);
        break;
      case kUsage:
        usage = static_cast<std::uint16_t>(data);
        usage_in_scope = true;
        break;
      case kCollection:
        if (usage_in_scope) pairs.push_back({usage_page, usage});
        usage_in_scope = false;
        break;
      case kInput:
      case kOutput:
      case kFeature:
      case kEndCollection:
        usage_in_scope = false;
        break;
      default:
        break;
    }
    offset += 1 + size;
  }
  if (pairs.empty()) pairs.push_back({0, 0});
  return pairs;
}

}  // namespace ballmouse::hidsim
