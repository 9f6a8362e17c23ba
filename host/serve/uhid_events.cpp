#include "host/serve/uhid_events.h"

#include <linux/uhid.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace ballmouse::serve {
namespace {

// The event's bytes from its type up to `end`, an offset into the struct.
std::vector<std::uint8_t> event_bytes(const uhid_event& event, std::size_t end) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(&event);
  return {bytes, bytes + end};
}

bool copy_string(const std::string& text, std::uint8_t* field, std::size_t capacity) {
  if (text.size() >= capacity) return false;  // the kernel wants a terminating zero
  std::memcpy(field, text.data(), text.size());
  return true;
}

UhidReportType report_type(std::uint8_t rtype) {
  switch (rtype) {
    case UHID_OUTPUT_REPORT:
      return UhidReportType::output;
    case UHID_INPUT_REPORT:
      return UhidReportType::input;
    default:
      return UhidReportType::feature;
  }
}

}  // namespace

std::size_t uhid_event_size() {
  return sizeof(uhid_event);
}

std::optional<std::vector<std::uint8_t>> encode_create2(const UhidIdentity& identity) {
  uhid_event event{};
  event.type = UHID_CREATE2;
  uhid_create2_req& request = event.u.create2;
  if (!copy_string(identity.name, request.name, sizeof request.name) ||
      !copy_string(identity.phys, request.phys, sizeof request.phys) ||
      !copy_string(identity.uniq, request.uniq, sizeof request.uniq) ||
      identity.report_descriptor.size() > sizeof request.rd_data) {
    return std::nullopt;
  }
  request.rd_size = static_cast<std::uint16_t>(identity.report_descriptor.size());
  request.bus = identity.bus;
  request.vendor = identity.vendor;
  request.product = identity.product;
  request.version = identity.version;
  request.country = identity.country;
  std::copy(identity.report_descriptor.begin(), identity.report_descriptor.end(), request.rd_data);
  return event_bytes(event, offsetof(uhid_event, u.create2.rd_data) + request.rd_size);
}

std::vector<std::uint8_t> encode_destroy() {
  uhid_event event{};
  event.type = UHID_DESTROY;
  return event_bytes(event, sizeof event.type);
}

std::vector<std::uint8_t> encode_input2(std::span<const std::uint8_t> report) {
  uhid_event event{};
  event.type = UHID_INPUT2;
  const std::size_t size = std::min(report.size(), sizeof event.u.input2.data);
  event.u.input2.size = static_cast<std::uint16_t>(size);
  std::copy_n(report.begin(), size, event.u.input2.data);
  return event_bytes(event, offsetof(uhid_event, u.input2.data) + size);
}

std::vector<std::uint8_t> encode_get_report_reply(std::uint32_t id, std::uint16_t error,
                                                  std::span<const std::uint8_t> report) {
  uhid_event event{};
  event.type = UHID_GET_REPORT_REPLY;
  uhid_get_report_reply_req& reply = event.u.get_report_reply;
  const std::size_t size = std::min(report.size(), sizeof reply.data);
  reply.id = id;
  reply.err = error;
  reply.size = static_cast<std::uint16_t>(size);
  std::copy_n(report.begin(), size, reply.data);
  return event_bytes(event, offsetof(uhid_event, u.get_report_reply.data) + size);
}

std::vector<std::uint8_t> encode_set_report_reply(std::uint32_t id, std::uint16_t error) {
  uhid_event event{};
  event.type = UHID_SET_REPORT_REPLY;
  event.u.set_report_reply.id = id;
  event.u.set_report_reply.err = error;
  return event_bytes(event,
                     offsetof(uhid_event, u.set_report_reply) + sizeof(uhid_set_report_reply_req));
}

UhidRequest decode_request(std::span<const std::uint8_t> bytes) {
  uhid_event event{};
  std::memcpy(&event, bytes.data(), std::min(bytes.size(), sizeof event));
  UhidRequest request;
  switch (event.type) {
    case UHID_START:
      request.kind = UhidRequest::Kind::start;
      break;
    case UHID_STOP:
      request.kind = UhidRequest::Kind::stop;
      break;
    case UHID_OPEN:
      request.kind = UhidRequest::Kind::open;
      break;
    case UHID_CLOSE:
      request.kind = UhidRequest::Kind::close;
      break;
    case UHID_OUTPUT: {
      const uhid_output_req& output = event.u.output;
      request.kind = UhidRequest::Kind::output;
      request.report_type = report_type(output.rtype);
      request.data.assign(output.data,
                          output.data + std::min<std::size_t>(output.size, sizeof output.data));
      break;
    }
    case UHID_GET_REPORT:
      request.kind = UhidRequest::Kind::get_report;
      request.id = event.u.get_report.id;
      request.report_id = event.u.get_report.rnum;
      request.report_type = report_type(event.u.get_report.rtype);
      break;
    case UHID_SET_REPORT: {
      const uhid_set_report_req& set = event.u.set_report;
      request.kind = UhidRequest::Kind::set_report;
      request.id = set.id;
      request.report_id = set.rnum;
      request.report_type = report_type(set.rtype);
      request.data.assign(set.data, set.data + std::min<std::size_t>(set.size, sizeof set.data));
      break;
    }
    default:
      break;
  }
  return request;
}

}  // namespace ballmouse::serve
