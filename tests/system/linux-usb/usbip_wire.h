// The USB/IP messages vhci-hcd exchanges with a device server (docs/testing.md §6.6): every
// header field big-endian, the SETUP packet inside CMD_SUBMIT as on the bus, payloads raw.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ballmouse::usbip {

constexpr std::uint16_t kVersion = 0x0111;

// Operation codes before the socket is handed to vhci-hcd (§6.6.1). The device list is not
// offered: the guest's attach helper imports "1-1" directly.
constexpr std::uint16_t kOpRequestImport = 0x8003;
constexpr std::uint16_t kOpReplyImport = 0x0003;
constexpr std::size_t kOpHeaderSize = 8;
constexpr std::size_t kBusIdSize = 32;
constexpr std::size_t kDeviceRecordSize = 312;

// URB commands after the import (§6.6.2); every header is 48 bytes.
constexpr std::uint32_t kCmdSubmit = 1;
constexpr std::uint32_t kCmdUnlink = 2;
constexpr std::uint32_t kRetSubmit = 3;
constexpr std::uint32_t kRetUnlink = 4;
constexpr std::size_t kUrbHeaderSize = 48;

constexpr std::uint32_t kDirectionOut = 0;
constexpr std::uint32_t kDirectionIn = 1;

// URB status values, as the kernel's negative errno.
constexpr std::int32_t kStatusOk = 0;
constexpr std::int32_t kStatusStall = -32;      // EPIPE
constexpr std::int32_t kStatusUnlinked = -104;  // ECONNRESET
constexpr std::int32_t kStatusTimedOut = -110;  // ETIMEDOUT
constexpr std::int32_t kStatusNoDevice = -19;   // ENODEV

// The kernel's speed numbers.
constexpr std::uint32_t kSpeedFull = 2;

struct OpHeader {
  std::uint16_t version;
  std::uint16_t code;
  std::uint32_t status;
};

// What OP_REP_IMPORT says about the device.
struct DeviceRecord {
  std::string path;
  std::string bus_id;
  std::uint32_t bus_number;
  std::uint32_t device_number;
  std::uint32_t speed;
  std::uint16_t vendor_id;
  std::uint16_t product_id;
  std::uint16_t device_version;
  std::uint8_t device_class;
  std::uint8_t device_subclass;
  std::uint8_t device_protocol;
  std::uint8_t configuration_value;
  std::uint8_t configuration_count;
  std::uint8_t interface_count;
};

struct UrbHeader {
  std::uint32_t command;
  std::uint32_t seqnum;
  std::uint32_t devid;
  std::uint32_t direction;
  std::uint32_t endpoint;
};

struct SubmitCommand {
  UrbHeader header;
  std::uint32_t transfer_flags;
  std::int32_t buffer_length;
  std::array<std::uint8_t, 8> setup;
  std::vector<std::uint8_t> data;  // OUT only: buffer_length bytes
};

struct UnlinkCommand {
  UrbHeader header;
  std::uint32_t unlink_seqnum;
};

OpHeader parse_op_header(const std::uint8_t* bytes);
std::vector<std::uint8_t> op_header(std::uint16_t code, std::uint32_t status);
void append_device_record(std::vector<std::uint8_t>& out, const DeviceRecord& record);

// The URB header at the front of `bytes` (at least kUrbHeaderSize).
UrbHeader parse_urb_header(const std::uint8_t* bytes);
// CMD_SUBMIT: nothing until `bytes` holds the whole command with its OUT data; `used` is then
// its size.
std::optional<SubmitCommand> parse_submit(const std::vector<std::uint8_t>& bytes,
                                          std::size_t* used);
UnlinkCommand parse_unlink(const std::uint8_t* bytes);

std::vector<std::uint8_t> ret_submit(const SubmitCommand& command, std::int32_t status,
                                     std::int32_t actual_length,
                                     const std::vector<std::uint8_t>& in_data);
std::vector<std::uint8_t> ret_unlink(const UnlinkCommand& command, std::int32_t status);

}  // namespace ballmouse::usbip
