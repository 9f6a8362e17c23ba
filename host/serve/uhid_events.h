// The events of Linux's uhid interface (linux/uhid.h, Documentation/hid/uhid.rst) that
// `ballmouse serve` exchanges with the kernel, as the bytes written to and read from /dev/uhid.
// Each event is a struct uhid_event: a 32-bit type, then the request. What is written stops after
// the request's last used byte, as the kernel extends short events with zeros.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ballmouse::serve {

// What UHID_CREATE2 declares: the kernel's HID device takes its name, IDs and descriptor from it.
struct UhidIdentity {
  std::string name;  // HID_NAME; at most 127 bytes kept
  std::string phys;  // HID_PHYS; at most 63
  std::string uniq;  // HID_UNIQ, the serial number hidapi reports; at most 63
  std::uint16_t bus = 0;
  std::uint32_t vendor = 0;
  std::uint32_t product = 0;
  std::uint32_t version = 0;
  std::uint32_t country = 0;
  std::span<const std::uint8_t> report_descriptor;  // at most 4096 bytes
};

enum class UhidReportType : std::uint8_t { feature, output, input };

// What the kernel asks of the device; events serve does not answer read as Kind::other.
struct UhidRequest {
  enum class Kind { start, stop, open, close, output, get_report, set_report, other };
  Kind kind = Kind::other;
  std::uint32_t id = 0;        // get_report, set_report: echoed in the reply
  std::uint8_t report_id = 0;  // get_report, set_report: rnum
  UhidReportType report_type = UhidReportType::feature;
  std::vector<std::uint8_t> data;  // output, set_report: the report, its ID first
};

// Null when the descriptor or a string does not fit its field.
std::optional<std::vector<std::uint8_t>> encode_create2(const UhidIdentity& identity);
std::vector<std::uint8_t> encode_destroy();
// `report`: ID first, at most 4096 bytes.
std::vector<std::uint8_t> encode_input2(std::span<const std::uint8_t> report);
// `error`: 0, or an errno the kernel hands to the reader (EIO: the report was refused).
std::vector<std::uint8_t> encode_get_report_reply(std::uint32_t id, std::uint16_t error,
                                                  std::span<const std::uint8_t> report);
std::vector<std::uint8_t> encode_set_report_reply(std::uint32_t id, std::uint16_t error);

// One event as read; the kernel may write it short, so missing bytes read as zeros.
UhidRequest decode_request(std::span<const std::uint8_t> event);

// The size of struct uhid_event: what one read() may return.
std::size_t uhid_event_size();

}  // namespace ballmouse::serve
