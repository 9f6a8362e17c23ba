// Input reports of a HID 6-DOF device, as hidapi reads them, into motion in the canonical frame
// and a set of buttons (docs/hid-devices.md §6.4):
//  - the six axes are kept as state; with a split layout, motion starts once every report that
//    carries axes has been seen, and from then on every axis report gives motion with the whole
//    updated state, even when nothing changed;
//  - the buttons are the union of every Button-page bit and key number, button n for Button
//    usage n (1..256: enough for the Enterprise's key numbers, docs/hid-devices.md §2.4, which go
//    past 32);
//  - reports with an unknown ID, and reports shorter than the layout says, change nothing;
//    longer ones are fine (Windows pads reads to the longest input report).
// Axis values stay in the device's logical units: the frame rule of docs/hid-devices.md §2.8 swaps
// and negates them, nothing scales them.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "button_set.h"
#include "hid_layout.h"
#include "protocol/axis_map.h"

namespace ballmouse::input {

// The whole set as a decimal mask (bit n - 1 = button n), however many digits it takes.
std::string button_mask_decimal(const ButtonSet& buttons);

class HidReportDecoder {
 public:
  // `frame` turns HID axes into canonical ones: hid_frame_map() of the device's VID:PID.
  HidReportDecoder(HidLayout layout, const AxisMap& frame);

  struct Update {
    bool motion = false;   // axes() holds a motion sample
    bool buttons = false;  // buttons() changed
  };

  // One report, its ID byte first when the layout uses report IDs.
  Update decode(std::span<const std::uint8_t> report);

  // Canonical frame (docs/protocols.md §5), device units, clamped to 16 bits.
  const std::array<std::int16_t, kAxisCount>& axes() const { return canonical_; }
  const ButtonSet& buttons() const { return buttons_; }
  const HidLayout& layout() const { return layout_; }

 private:
  void settle_guess(std::uint8_t report_id, std::size_t payload_length);
  bool decode_axes(std::uint8_t report_id, std::span<const std::uint8_t> payload);
  bool decode_buttons(std::uint8_t report_id, std::span<const std::uint8_t> payload);

  HidLayout layout_;
  AxisMap frame_;
  bool guess_settled_;
  std::array<std::int16_t, kAxisCount> hid_axes_{};
  std::array<std::int16_t, kAxisCount> canonical_{};
  std::vector<std::uint8_t> axis_reports_;
  std::vector<bool> axis_report_seen_;
  std::vector<ButtonSet> field_buttons_;  // per entry of layout_.button_fields
  ButtonSet buttons_;
};

}  // namespace ballmouse::input
