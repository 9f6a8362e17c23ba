// Where a 6-DOF device puts its six axes and its buttons: found in a parsed report descriptor,
// or, for a device whose descriptor cannot be had, one of the standard layouts of
// docs/hid-devices.md §2.2 and §2.3 (hid_device_table.h picks which).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hid_descriptor_parser.h"
#include "protocol/event.h"

namespace ballmouse::input {

enum class HidLayoutOrigin : std::uint8_t {
  descriptor,  // parsed from the device's own report descriptor
  table,       // the VID:PID table (docs/hid-devices.md §3)
  guess,       // an unknown device without a descriptor: split or combined decided by what
               // arrives (docs/hid-devices.md §6.2)
};

const char* layout_origin_name(HidLayoutOrigin origin);  // "descriptor", "table", "guess"

// Which of the two layouts of docs/hid-devices.md §2.2 and §2.3.
enum class HidLayoutShape : std::uint8_t { split, combined };

// One axis: a single value of an Input field.
struct HidAxisField {
  std::uint8_t report_id = 0;
  std::uint32_t bit_offset = 0;  // within the payload, after the report ID
  std::uint32_t bit_size = 0;
  std::int64_t logical_minimum = 0;
  std::int64_t logical_maximum = 0;
  // Multi-axis controllers report positions whatever this flag says (docs/hid-devices.md §5); kept
  // to be shown.
  bool relative = false;
};

// Usages of the HID axes X, Y, Z, Rx, Ry, Rz (Generic Desktop 0x30..0x35), in that order.
constexpr std::uint16_t kGenericDesktopPage = 0x01;
constexpr std::uint16_t kButtonPage = 0x09;
constexpr std::uint16_t kMultiAxisControllerUsage = 0x08;
constexpr std::uint16_t kFirstAxisUsage = 0x30;

struct HidLayout {
  HidLayoutOrigin origin = HidLayoutOrigin::descriptor;
  bool uses_report_ids = true;
  // In HID order: X, Y, Z, Rx, Ry, Rz; an axis the device lacks stays empty.
  std::array<std::optional<HidAxisField>, kAxisCount> axes;
  // Input fields with Button-page usages: bitmaps (Variable) and key-number arrays (Array).
  // Fields on other pages, vendor bit fields included, are no buttons (docs/hid-devices.md §6.3).
  std::vector<HidField> button_fields;
  // Every input report, so that short reads can be told from whole ones (docs/hid-devices.md §6.4).
  std::vector<HidReport> input_reports;

  bool has_axes() const;
  // IDs of the reports that carry axes, ascending: two for a split layout, one for combined.
  std::vector<std::uint8_t> axis_reports() const;
  bool is_split() const { return axis_reports().size() > 1; }
};

// The axes and buttons of the descriptor's Multi-axis Controller collections, or of all its
// input fields when it has none. The first field that carries an axis usage wins.
HidLayout find_hid_layout(const HidDescriptor& descriptor);

// The standard layouts, 16-bit axes of logical -350..350 (docs/hid-devices.md §2.1 to §2.3): report
// 1 (X, Y, Z) and 2 (Rx, Ry, Rz), or report 1 with all six; report 3 the bitmap with the usages set
// in `button_usages` (bit n - 1 = Button usage n) at bit n - 1; when `button_array_report` is not
// 0, that report holds six 16-bit key numbers (the Enterprise's report 0x1C,
// docs/hid-devices.md §2.4).
HidLayout standard_hid_layout(HidLayoutShape shape, std::uint32_t button_usages,
                              std::uint8_t button_array_report, HidLayoutOrigin origin);

// Several lines for people: the shape, where it came from, each axis and each button field.
std::string describe_layout(const HidLayout& layout);

}  // namespace ballmouse::input
