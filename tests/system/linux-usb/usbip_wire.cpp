#include "usbip_wire.h"

#include <algorithm>

namespace ballmouse::usbip {

namespace {

std::uint16_t get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] << 8 | p[1]);
}
std::uint32_t get32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}
void put16(std::vector<std::uint8_t>& out, std::uint16_t value) {
  out.push_back(static_cast<std::uint8_t>(value >> 8));
  out.push_back(static_cast<std::uint8_t>(value));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<std::uint8_t>(value >> shift));
}
void put_text(std::vector<std::uint8_t>& out, const std::string& text, std::size_t size) {
  const std::size_t used = std::min(text.size(), size - 1);  // always NUL-terminated
  out.insert(out.end(), text.begin(), text.begin() + static_cast<std::ptrdiff_t>(used));
  out.insert(out.end(), size - used, 0);
}
void put_urb_header(std::vector<std::uint8_t>& out, std::uint32_t command, std::uint32_t seqnum,
                    std::uint32_t devid) {
  put32(out, command);
  put32(out, seqnum);
  put32(out, devid);
  put32(out, 0);  // direction and endpoint of a reply: vhci-hcd reads neither
  put32(out, 0);
}

}  // namespace

OpHeader parse_op_header(const std::uint8_t* bytes) {
  return {get16(bytes), get16(bytes + 2), get32(bytes + 4)};
}

std::vector<std::uint8_t> op_header(std::uint16_t code, std::uint32_t status) {
  std::vector<std::uint8_t> out;
  put16(out, kVersion);
  put16(out, code);
  put32(out, status);
  return out;
}

void append_device_record(std::vector<std::uint8_t>& out, const DeviceRecord& record) {
  put_text(out, record.path, 256);
  put_text(out, record.bus_id, kBusIdSize);
  put32(out, record.bus_number);
  put32(out, record.device_number);
  put32(out, record.speed);
  put16(out, record.vendor_id);
  put16(out, record.product_id);
  put16(out, record.device_version);
  out.push_back(record.device_class);
  out.push_back(record.device_subclass);
  out.push_back(record.device_protocol);
  out.push_back(record.configuration_value);
  out.push_back(record.configuration_count);
  out.push_back(record.interface_count);
}

UrbHeader parse_urb_header(const std::uint8_t* bytes) {
  return {get32(bytes), get32(bytes + 4), get32(bytes + 8), get32(bytes + 12), get32(bytes + 16)};
}

std::optional<SubmitCommand> parse_submit(const std::vector<std::uint8_t>& bytes,
                                          std::size_t* used) {
  if (bytes.size() < kUrbHeaderSize) return std::nullopt;
  SubmitCommand command;
  command.header = parse_urb_header(bytes.data());
  command.transfer_flags = get32(bytes.data() + 20);
  command.buffer_length = static_cast<std::int32_t>(get32(bytes.data() + 24));
  std::copy_n(bytes.begin() + 40, 8, command.setup.begin());
  const std::size_t data_length =
      command.header.direction == kDirectionOut && command.buffer_length > 0
          ? static_cast<std::size_t>(command.buffer_length)
          : 0;
  if (bytes.size() < kUrbHeaderSize + data_length) return std::nullopt;
  command.data.assign(bytes.begin() + kUrbHeaderSize,
                      bytes.begin() + static_cast<std::ptrdiff_t>(kUrbHeaderSize + data_length));
  *used = kUrbHeaderSize + data_length;
  return command;
}

UnlinkCommand parse_unlink(const std::uint8_t* bytes) {
  return {parse_urb_header(bytes), get32(bytes + 20)};
}

std::vector<std::uint8_t> ret_submit(const SubmitCommand& command, std::int32_t status,
                                     std::int32_t actual_length,
                                     const std::vector<std::uint8_t>& in_data) {
  std::vector<std::uint8_t> out;
  put_urb_header(out, kRetSubmit, command.header.seqnum, command.header.devid);
  put32(out, static_cast<std::uint32_t>(status));
  put32(out, static_cast<std::uint32_t>(actual_length));
  put32(out, 0);  // start_frame
  put32(out, 0);  // number_of_packets: none, not isochronous (vhci-hcd copies it into the URB)
  put32(out, 0);  // error_count
  out.insert(out.end(), 8, 0);
  out.insert(out.end(), in_data.begin(), in_data.end());
  return out;
}

std::vector<std::uint8_t> ret_unlink(const UnlinkCommand& command, std::int32_t status) {
  std::vector<std::uint8_t> out;
  put_urb_header(out, kRetUnlink, command.header.seqnum, command.header.devid);
  put32(out, static_cast<std::uint32_t>(status));
  out.insert(out.end(), 24, 0);
  return out;
}

}  // namespace ballmouse::usbip
