// Report descriptors for the HID tests: a small item writer (HID 1.11, 6.2.2) and the
// descriptors of real devices, written from the facts of docs/hid-devices.md §2.1 to §2.5 (no dump
// of a real device is copied), plus the bridge's own from protocol/hid_descriptor.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "protocol/hid_descriptor.h"

namespace ballmouse::input::test {

using Bytes = std::vector<std::uint8_t>;

// Usage pages and usages of docs/hid-devices.md §1.
constexpr std::uint32_t kGenericDesktop = 0x01;
constexpr std::uint32_t kGenericDeviceControls = 0x06;
constexpr std::uint32_t kLeds = 0x08;
constexpr std::uint32_t kButtons = 0x09;
constexpr std::uint32_t kVendor3Dconnexion = 0xFF00;
constexpr std::uint32_t kMultiAxis = 0x08;
constexpr std::uint32_t kX = 0x30;
constexpr std::uint32_t kRx = 0x33;

// Collection kinds and main item flags.
constexpr std::uint32_t kPhysical = 0x00;
constexpr std::uint32_t kApplication = 0x01;
constexpr std::uint32_t kLogical = 0x02;
constexpr std::uint32_t kDataArray = 0x00;
constexpr std::uint32_t kDataVariable = 0x02;
constexpr std::uint32_t kDataVariableRelative = 0x06;
constexpr std::uint32_t kPaddingFlags = 0x03;

// Writes each item with the fewest data bytes that hold its value: unsigned for usages, sizes,
// counts and IDs, signed for minima and maxima.
class DescriptorWriter {
 public:
  DescriptorWriter& usage_page(std::uint32_t page) { return item(0x04, page, false); }
  DescriptorWriter& usage(std::uint32_t usage) { return item(0x08, usage, false); }
  // The 4-byte form that carries its own page.
  DescriptorWriter& extended_usage(std::uint32_t page, std::uint32_t id) {
    return raw({0x0B, static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(id >> 8),
                static_cast<std::uint8_t>(page), static_cast<std::uint8_t>(page >> 8)});
  }
  DescriptorWriter& usage_minimum(std::uint32_t usage) { return item(0x18, usage, false); }
  DescriptorWriter& usage_maximum(std::uint32_t usage) { return item(0x28, usage, false); }
  DescriptorWriter& logical_minimum(std::int32_t value) { return signed_item(0x14, value); }
  DescriptorWriter& logical_maximum(std::int32_t value) { return signed_item(0x24, value); }
  DescriptorWriter& physical_minimum(std::int32_t value) { return signed_item(0x34, value); }
  DescriptorWriter& physical_maximum(std::int32_t value) { return signed_item(0x44, value); }
  // The 4-bit nibble real devices write (-4 is 0x0C).
  DescriptorWriter& unit_exponent(std::int32_t exponent) {
    return raw({0x55, static_cast<std::uint8_t>(exponent & 0x0F)});
  }
  DescriptorWriter& unit(std::uint32_t unit) { return item(0x64, unit, false); }
  DescriptorWriter& report_size(std::uint32_t bits) { return item(0x74, bits, false); }
  DescriptorWriter& report_id(std::uint32_t id) { return item(0x84, id, false); }
  DescriptorWriter& report_count(std::uint32_t count) { return item(0x94, count, false); }
  DescriptorWriter& push() { return raw({0xA4}); }
  DescriptorWriter& pop() { return raw({0xB4}); }
  DescriptorWriter& collection(std::uint32_t kind) { return item(0xA0, kind, false); }
  DescriptorWriter& end_collection() { return raw({0xC0}); }
  DescriptorWriter& input(std::uint32_t flags) { return item(0x80, flags, false); }
  DescriptorWriter& output(std::uint32_t flags) { return item(0x90, flags, false); }
  DescriptorWriter& feature(std::uint32_t flags) { return item(0xB0, flags, false); }
  DescriptorWriter& raw(std::initializer_list<std::uint8_t> bytes) {
    bytes_.insert(bytes_.end(), bytes);
    return *this;
  }

  const Bytes& bytes() const { return bytes_; }
  std::size_t size() const { return bytes_.size(); }

 private:
  DescriptorWriter& signed_item(std::uint8_t prefix, std::int32_t value) {
    return item(prefix, static_cast<std::uint32_t>(value), true);
  }

  DescriptorWriter& item(std::uint8_t prefix, std::uint32_t value, bool is_signed) {
    const auto signed_value = static_cast<std::int32_t>(value);
    std::uint8_t size = 4;
    if (is_signed ? signed_value >= -128 && signed_value <= 127 : value <= 0xFF) {
      size = 1;
    } else if (is_signed ? signed_value >= -32768 && signed_value <= 32767 : value <= 0xFFFF) {
      size = 2;
    }
    bytes_.push_back(static_cast<std::uint8_t>(prefix | (size == 4 ? 3 : size)));
    for (std::uint8_t i = 0; i < size; ++i) {
      bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
    }
    return *this;
  }

  Bytes bytes_;
};

// Six (or three) axes of docs/hid-devices.md §2.1: 16 bits, logical -350..350, physical -1400..1400
// with unit exponent -4 and unit centimetre.
inline void write_axes(DescriptorWriter& writer, std::uint32_t report_id, std::uint32_t first_usage,
                       std::uint32_t count, std::uint32_t flags) {
  writer.collection(kPhysical)
      .report_id(report_id)
      .logical_minimum(-350)
      .logical_maximum(350)
      .physical_minimum(-1400)
      .physical_maximum(1400)
      .unit_exponent(-4)
      .unit(0x11);
  for (std::uint32_t i = 0; i < count; ++i)
    writer.usage(first_usage + i);
  writer.report_size(16).report_count(count).input(flags).end_collection();
}

// A run of buttons in report 3: `count` usages from `first`, one bit each.
inline void write_buttons(DescriptorWriter& writer, std::uint32_t first, std::uint32_t count) {
  writer.usage_minimum(first)
      .usage_maximum(first + count - 1)
      .report_count(count)
      .input(kDataVariable);
}

inline void write_padding(DescriptorWriter& writer, std::uint32_t bits) {
  writer.report_count(bits).input(kPaddingFlags);
}

// Report 4: `leds` LED bits (Generic Indicator, then System Suspend) and padding to a byte.
inline void write_led_report(DescriptorWriter& writer, std::uint32_t leds) {
  writer.collection(kLogical).usage_page(kLeds).report_id(4).usage(0x4B);
  if (leds > 1) writer.usage(0x4C);
  writer.logical_minimum(0)
      .logical_maximum(1)
      .report_size(1)
      .report_count(leds)
      .output(kDataVariable)
      .report_count(8 - leds)
      .output(kPaddingFlags)
      .end_collection();
}

// The vendor block of docs/hid-devices.md §2.5: one Logical collection per feature, 8-bit fields.
inline void write_vendor_features(
    DescriptorWriter& writer,
    std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> features) {
  writer.usage_page(kVendor3Dconnexion)
      .usage(0x01)
      .collection(kLogical)
      .logical_minimum(-128)
      .logical_maximum(127)
      .report_size(8);
  for (const auto& [id, bytes] : features) {
    writer.collection(kLogical).report_id(id).usage(0x3A).report_count(bytes).feature(
        kDataVariable);
    writer.end_collection();
  }
  writer.end_collection();
}

inline void open_multi_axis_controller(DescriptorWriter& writer) {
  writer.usage_page(kGenericDesktop).usage(kMultiAxis).collection(kApplication);
}

// SpaceNavigator (046D:C626, docs/hid-devices.md §2.4): split, Relative axes, report 3 with 2
// buttons and 14 padding bits, LED report 4, vendor block.
inline Bytes space_navigator_descriptor() {
  DescriptorWriter writer;
  open_multi_axis_controller(writer);
  write_axes(writer, 1, kX, 3, kDataVariableRelative);
  write_axes(writer, 2, kRx, 3, kDataVariableRelative);
  writer.collection(kLogical)
      .report_id(3)
      .usage_page(kButtons)
      .logical_minimum(0)
      .logical_maximum(1)
      .report_size(1);
  write_buttons(writer, 1, 2);
  write_padding(writer, 14);
  writer.end_collection();
  write_led_report(writer, 1);
  write_vendor_features(writer,
                        {{5, 1}, {6, 1}, {7, 1}, {8, 7}, {9, 7}, {0x0A, 7}, {0x0B, 1}, {0x13, 1}});
  writer.end_collection();
  return writer.bytes();
}

// SpaceMouse Pro (046D:C62B, docs/hid-devices.md §2.4): split, Relative axes, report 3 of 48 bits
// declaring only the populated keys, vendor features 0x14 and 0x15, and vendor input report 0x16
// with 31 one-bit fields on page 0xFF00 plus a padding bit.
inline Bytes space_mouse_pro_descriptor() {
  DescriptorWriter writer;
  open_multi_axis_controller(writer);
  write_axes(writer, 1, kX, 3, kDataVariableRelative);
  write_axes(writer, 2, kRx, 3, kDataVariableRelative);
  writer.collection(kLogical)
      .report_id(3)
      .usage_page(kButtons)
      .logical_minimum(0)
      .logical_maximum(1)
      .report_size(1);
  write_buttons(writer, 1, 3);   // bits 0-2
  write_padding(writer, 1);      // bit 3
  write_buttons(writer, 5, 2);   // bits 4-5
  write_padding(writer, 2);      // bits 6-7
  write_buttons(writer, 9, 1);   // bit 8
  write_padding(writer, 3);      // bits 9-11
  write_buttons(writer, 13, 4);  // bits 12-15
  write_padding(writer, 6);      // bits 16-21
  write_buttons(writer, 23, 5);  // bits 22-26
  write_padding(writer, 21);     // bits 27-47
  writer.end_collection();
  write_led_report(writer, 1);
  write_vendor_features(writer, {{5, 1},
                                 {6, 1},
                                 {7, 1},
                                 {8, 7},
                                 {9, 7},
                                 {0x0A, 7},
                                 {0x0B, 1},
                                 {0x13, 1},
                                 {0x14, 4},
                                 {0x15, 1}});
  writer.usage_page(kVendor3Dconnexion)
      .collection(kLogical)
      .report_id(0x16)
      .logical_minimum(0)
      .logical_maximum(1)
      .report_size(1)
      .usage_minimum(1)
      .usage_maximum(31)
      .report_count(31)
      .input(kDataVariable)
      .report_count(1)
      .input(kPaddingFlags)
      .end_collection();
  writer.end_collection();
  return writer.bytes();
}

// SpaceMouse Wireless, cabled (256F:C62E, docs/hid-devices.md §2.4): combined Absolute axes in
// report 1, report 3 with 2 buttons, LED report 4, report 0x17 with the battery strength (8 bits,
// 0..100) and one vendor bit (usage 0x27), vendor features.
inline Bytes space_mouse_wireless_descriptor() {
  DescriptorWriter writer;
  open_multi_axis_controller(writer);
  write_axes(writer, 1, kX, 6, kDataVariable);
  writer.collection(kLogical)
      .report_id(3)
      .usage_page(kButtons)
      .logical_minimum(0)
      .logical_maximum(1)
      .report_size(1);
  write_buttons(writer, 1, 2);
  write_padding(writer, 14);
  writer.end_collection();
  write_led_report(writer, 1);
  writer.collection(kLogical)
      .report_id(0x17)
      .usage_page(kGenericDeviceControls)
      .usage(0x20)
      .logical_minimum(0)
      .logical_maximum(100)
      .report_size(8)
      .report_count(1)
      .input(kDataVariable)
      .usage_page(kVendor3Dconnexion)
      .usage(0x27)
      .logical_maximum(1)
      .report_size(1)
      .input(kDataVariable)
      .report_count(7)
      .input(kPaddingFlags)
      .end_collection();
  write_vendor_features(writer, {{5, 1},
                                 {6, 1},
                                 {7, 1},
                                 {8, 7},
                                 {9, 7},
                                 {0x0A, 7},
                                 {0x0B, 1},
                                 {0x13, 1},
                                 {0x19, 4},
                                 {0x1A, 7}});
  writer.end_collection();
  return writer.bytes();
}

// SpaceMouse Enterprise (256F:C633, docs/hid-devices.md §2.4): combined Absolute axes, report 3
// with usages 1..31 and a padding bit, report 0x1C an Array of six 16-bit key numbers on the Button
// page (usages 0..255, logical 0..255), report 0x1D the same on the vendor page, two LED bits.
inline Bytes space_mouse_enterprise_descriptor() {
  DescriptorWriter writer;
  open_multi_axis_controller(writer);
  write_axes(writer, 1, kX, 6, kDataVariable);
  writer.collection(kLogical)
      .report_id(3)
      .usage_page(kButtons)
      .logical_minimum(0)
      .logical_maximum(1)
      .report_size(1);
  write_buttons(writer, 1, 31);
  write_padding(writer, 1);
  writer.end_collection();
  writer.collection(kLogical)
      .report_id(0x1C)
      .usage_page(kButtons)
      .usage_minimum(0)
      .usage_maximum(255)
      .logical_minimum(0)
      .logical_maximum(255)
      .report_size(16)
      .report_count(6)
      .input(kDataArray)
      .end_collection();
  writer.collection(kLogical)
      .report_id(0x1D)
      .usage_page(kVendor3Dconnexion)
      .usage_minimum(0)
      .usage_maximum(255)
      .logical_minimum(0)
      .logical_maximum(255)
      .report_size(16)
      .report_count(6)
      .input(kDataArray)
      .end_collection();
  write_led_report(writer, 2);
  write_vendor_features(writer, {{5, 1},
                                 {6, 1},
                                 {7, 1},
                                 {8, 7},
                                 {9, 7},
                                 {0x0A, 7},
                                 {0x0B, 1},
                                 {0x0F, 1},
                                 {0x11, 1},
                                 {0x13, 1},
                                 {0x14, 4},
                                 {0x15, 1},
                                 {0x19, 4},
                                 {0x1A, 7}});
  writer.end_collection();
  return writer.bytes();
}

inline Bytes bridge_descriptor(Personality personality) {
  std::size_t length = 0;
  const std::uint8_t* bytes = hid_report_descriptor(personality, &length);
  return Bytes(bytes, bytes + length);
}

// Hex text of bytes, for the command-line tests.
inline std::string to_hex(const Bytes& bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t byte : bytes) {
    if (!text.empty()) text += ' ';
    text += kDigits[byte >> 4];
    text += kDigits[byte & 0x0F];
  }
  return text;
}

}  // namespace ballmouse::input::test
