// A HID report descriptor parser (HID 1.11 section 6.2.2; docs/hid-devices.md §6.3): short and long
// items, the global state with its Push/Pop stack, the local state cleared after every main item,
// collections, and separate bit offsets per (report type, report ID). It says where every
// Input, Output and Feature field lies; which fields are axes and buttons is hid_layout.h's
// business.
//
// A malformed descriptor is an error that names what is wrong and at which byte, never a crash:
// every size is bounded (see the limits below) and every offset is computed without overflow.
//
// Self-contained (the standard library only), so the fuzz target compiles it directly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ballmouse::input {

enum class HidReportType : std::uint8_t { input, output, feature };

const char* report_type_name(HidReportType type);  // "input", "output", "feature"

// A usage with its page, as the 4-byte form of a Usage item writes it: the page in the high 16
// bits, the usage ID in the low 16.
using HidUsage = std::uint32_t;

constexpr HidUsage hid_usage(std::uint16_t page, std::uint16_t id) {
  return static_cast<HidUsage>(page) << 16 | id;
}
constexpr std::uint16_t usage_page_of(HidUsage usage) {
  return static_cast<std::uint16_t>(usage >> 16);
}
constexpr std::uint16_t usage_id_of(HidUsage usage) {
  return static_cast<std::uint16_t>(usage & 0xFFFF);
}

// Usage, or Usage Minimum..Usage Maximum, inclusive.
struct HidUsageRange {
  HidUsage first;
  HidUsage last;
};

// Flags of an Input, Output or Feature item (HID 1.11, 6.2.2.5); a clear bit is the first word.
constexpr std::uint32_t kHidConstant = 1u << 0;  // Data / Constant
constexpr std::uint32_t kHidVariable = 1u << 1;  // Array / Variable
constexpr std::uint32_t kHidRelative = 1u << 2;  // Absolute / Relative

// The limits past which a descriptor is rejected as malformed (docs/hid-devices.md §6.3).
constexpr std::size_t kHidMaxPushDepth = 8;
constexpr std::size_t kHidMaxCollectionDepth = 16;
constexpr std::size_t kHidMaxLocalUsages = 256;  // Usage items and ranges before one main item
constexpr std::uint32_t kHidMaxReportCount = 4096;
constexpr std::uint32_t kHidMaxDataFieldBits = 32;  // Report Size of a non-constant field
constexpr std::uint32_t kHidMaxReportBytes = 4096;  // payload of one report

// One Input, Output or Feature item: `count` values of `bit_size` bits each, back to back.
struct HidField {
  HidReportType type = HidReportType::input;
  std::uint8_t report_id = 0;    // 0 when the descriptor declares no report IDs
  std::uint32_t bit_offset = 0;  // bit 0 is the least significant bit of the first payload byte
  std::uint32_t bit_size = 0;    // Report Size
  std::uint32_t count = 0;       // Report Count
  std::uint32_t flags = 0;       // kHidConstant, kHidVariable, kHidRelative, ...
  // A negative minimum makes the values signed; a maximum that only reads negative because of
  // its byte size, over a minimum that is not, is taken as unsigned (0..255 in one byte).
  std::int64_t logical_minimum = 0;
  std::int64_t logical_maximum = 0;
  std::int64_t physical_minimum = 0;
  std::int64_t physical_maximum = 0;
  std::int32_t unit_exponent = 0;
  std::uint32_t unit = 0;
  // Variable: value i has usage i of this list, the last one repeating when there are more
  // values than usages. Array: a value v selects usage v - logical_minimum; an index past the
  // list means "nothing".
  std::vector<HidUsageRange> usages;
  HidUsage application = 0;  // usage of the top-level collection around the field; 0 if none

  bool is_constant() const { return (flags & kHidConstant) != 0; }
  bool is_variable() const { return (flags & kHidVariable) != 0; }
  bool is_relative() const { return (flags & kHidRelative) != 0; }
  bool is_signed() const { return logical_minimum < 0; }

  // Usage number `index` of the list (ranges expanded), nothing past its end.
  std::optional<HidUsage> usage_at(std::uint64_t index) const;
  // The usage of value `index` of a Variable field: the last usage repeats.
  std::optional<HidUsage> variable_usage(std::uint32_t index) const;
};

// A report that declares at least one field.
struct HidReport {
  HidReportType type = HidReportType::input;
  std::uint8_t id = 0;
  std::uint32_t bit_length = 0;  // payload, report ID not counted

  std::uint32_t payload_bytes() const { return (bit_length + 7) / 8; }
};

struct HidDescriptor {
  std::vector<HidField> fields;        // in descriptor order, constant padding included
  std::vector<HidReport> reports;      // in order of first appearance
  std::vector<HidUsage> applications;  // usages of the top-level collections, in order
  bool uses_report_ids = false;

  const HidReport* find_report(HidReportType type, std::uint8_t id) const;
};

struct HidParseError {
  std::string what;
  std::size_t offset = 0;  // byte offset of the offending item's prefix, or the length at the end

  std::string to_string() const;  // "<what> at byte <offset>"
};

// Parses a whole report descriptor. Returns true and fills `descriptor`, or false and fills
// `error` (then `descriptor` holds what was parsed before the error).
bool parse_hid_descriptor(std::span<const std::uint8_t> bytes, HidDescriptor& descriptor,
                          HidParseError& error);

}  // namespace ballmouse::input
