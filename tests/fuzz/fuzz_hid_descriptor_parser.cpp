// libFuzzer target for the HID report descriptor parser and what is built on it: no input may
// crash the parser, every field it accepts must lie inside its report within the documented
// limits, and input reports (the rest of the input) must decode against whatever layout it found
// without reading past the report. Each motion the decoder reports carries, for every axis of
// that report, the value read straight from the report's bits here: bit i of the field is bit
// i % 8 of payload byte i / 8, sign-extended when the logical minimum is negative, clamped to
// 16 bits.
#include <stddef.h>
#include <stdint.h>

#include <algorithm>
#include <optional>
#include <span>

#include "host/input/hid_descriptor_parser.h"
#include "host/input/hid_layout.h"
#include "host/input/hid_report_decoder.h"
#include "protocol/axis_map.h"

namespace ballmouse::input {
namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

void check_fields(const HidDescriptor& descriptor) {
  for (const HidField& field : descriptor.fields) {
    const HidReport* report = descriptor.find_report(field.type, field.report_id);
    check(report != nullptr);
    check(uint64_t{field.bit_offset} + uint64_t{field.bit_size} * field.count <=
          report->bit_length);
    check(report->bit_length <= kHidMaxReportBytes * 8);
    check(field.count <= kHidMaxReportCount);
    check(field.is_constant() || field.bit_size <= kHidMaxDataFieldBits);
    check(!descriptor.uses_report_ids || field.report_id != 0);
  }
}

int64_t bits_of(std::span<const uint8_t> payload, const HidAxisField& field) {
  uint64_t value = 0;
  for (uint32_t bit = 0; bit < field.bit_size; ++bit) {
    const uint32_t at = field.bit_offset + bit;
    value |= uint64_t{static_cast<uint8_t>(payload[at / 8] >> (at % 8) & 1)} << bit;
  }
  const bool negative =
      field.logical_minimum < 0 && field.bit_size > 0 && (value >> (field.bit_size - 1) & 1) != 0;
  return negative ? static_cast<int64_t>(value) - (int64_t{1} << field.bit_size)
                  : static_cast<int64_t>(value);
}

// After a report that gave motion: its own axes as its bits say (the identity frame keeps HID
// order).
void check_axes(const HidReportDecoder& decoder, std::span<const uint8_t> report) {
  const HidLayout& layout = decoder.layout();
  const uint8_t id = layout.uses_report_ids ? report[0] : 0;
  const std::span<const uint8_t> payload = layout.uses_report_ids ? report.subspan(1) : report;
  for (size_t axis = 0; axis < layout.axes.size(); ++axis) {
    const std::optional<HidAxisField>& field = layout.axes[axis];
    if (!field || field->report_id != id) continue;
    check(uint64_t{field->bit_offset} + field->bit_size <= payload.size() * 8);
    const int64_t expected = std::clamp<int64_t>(bits_of(payload, *field), INT16_MIN, INT16_MAX);
    check(decoder.axes()[axis] == expected);
  }
}

}  // namespace
}  // namespace ballmouse::input

// The first two bytes give the descriptor's length (little-endian, cut to what there is); the
// descriptor follows, then a stream of reports, each preceded by its length byte.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ballmouse::input;
  if (size < 2) return 0;
  const std::span<const uint8_t> rest(data + 2, size - 2);
  const size_t descriptor_length = std::min<size_t>(data[0] | data[1] << 8, rest.size());
  const std::span<const uint8_t> descriptor_bytes = rest.first(descriptor_length);
  HidDescriptor descriptor;
  HidParseError error;
  if (!parse_hid_descriptor(descriptor_bytes, descriptor, error)) {
    check(error.offset <= descriptor_bytes.size());
    check(!error.what.empty());
    return 0;
  }
  check_fields(descriptor);

  HidReportDecoder decoder(find_hid_layout(descriptor), ballmouse::kIdentityAxisMap);
  std::span<const uint8_t> reports = rest.subspan(descriptor_length);
  while (!reports.empty()) {
    const size_t length = reports[0] < reports.size() ? reports[0] : reports.size() - 1;
    const std::span<const uint8_t> report = reports.subspan(1, length);
    if (decoder.decode(report).motion) check_axes(decoder, report);
    reports = reports.subspan(1 + length);
  }
  button_mask_decimal(decoder.buttons());
  return 0;
}
