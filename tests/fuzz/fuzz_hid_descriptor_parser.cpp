// libFuzzer target for the HID report descriptor parser and what is built on it: no input may
// crash the parser, every field it accepts must lie inside its report within the documented
// limits, and input reports (the rest of the input) must decode against whatever layout it found
// without reading past the report.
#include <stddef.h>
#include <stdint.h>

#include <algorithm>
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

  HidReportDecoder decoder(find_hid_layout(descriptor), ballmouse::kUsbAxisMap);
  std::span<const uint8_t> reports = rest.subspan(descriptor_length);
  while (!reports.empty()) {
    const size_t length = reports[0] < reports.size() ? reports[0] : reports.size() - 1;
    decoder.decode(reports.subspan(1, length));
    reports = reports.subspan(1 + length);
  }
  button_mask_decimal(decoder.buttons());
  return 0;
}
