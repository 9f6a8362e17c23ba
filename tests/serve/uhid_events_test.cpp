// The uhid events of `ballmouse serve`, byte for byte as linux/uhid.h lays them out: the
// expected bytes are written out here from the header's field order and sizes (type 4 bytes, then
// the packed request), so a wrong offset or type number fails whatever the struct says.
#include "host/serve/uhid_events.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace ballmouse::serve {
namespace {

using Bytes = std::vector<std::uint8_t>;

// The event types of linux/uhid.h's enum uhid_event_type.
constexpr std::uint8_t kDestroy = 1, kStart = 2, kOpen = 4, kClose = 5, kOutput = 6, kGetReport = 9,
                       kGetReportReply = 10, kCreate2 = 11, kInput2 = 12, kSetReport = 13,
                       kSetReportReply = 14;

void put16(Bytes& bytes, std::size_t at, std::uint16_t value) {
  bytes[at] = static_cast<std::uint8_t>(value);
  bytes[at + 1] = static_cast<std::uint8_t>(value >> 8);
}

void put32(Bytes& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i)
    bytes[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

Bytes typed(std::uint8_t type, std::size_t length) {
  Bytes bytes(length, 0);
  bytes[0] = type;
  return bytes;
}

TEST(UhidEvents, Create2LaysOutNamesIdsAndDescriptor) {
  const Bytes descriptor = {0x05, 0x01, 0x09, 0x08, 0xA1, 0x01, 0xC0};
  UhidIdentity identity;
  identity.name = "3Dconnexion SpaceMouse Pro";
  identity.phys = "ballmouse-serve/ttyS1";
  identity.uniq = "ballmouse-serve-ttyS1";
  identity.bus = 0x03;
  identity.vendor = 0x256F;
  identity.product = 0xC631;
  identity.version = 0x0010;
  identity.country = 0;
  identity.report_descriptor = descriptor;

  // name[128] at 4, phys[64] at 132, uniq[64] at 196, rd_size at 260, bus 262, vendor 264,
  // product 268, version 272, country 276, rd_data at 280.
  Bytes expected = typed(kCreate2, 280 + descriptor.size());
  std::copy(identity.name.begin(), identity.name.end(), expected.begin() + 4);
  std::copy(identity.phys.begin(), identity.phys.end(), expected.begin() + 132);
  std::copy(identity.uniq.begin(), identity.uniq.end(), expected.begin() + 196);
  put16(expected, 260, static_cast<std::uint16_t>(descriptor.size()));
  put16(expected, 262, 0x03);
  put32(expected, 264, 0x256F);
  put32(expected, 268, 0xC631);
  put32(expected, 272, 0x0010);
  std::copy(descriptor.begin(), descriptor.end(), expected.begin() + 280);

  const std::optional<Bytes> event = encode_create2(identity);
  ASSERT_TRUE(event);
  EXPECT_EQ(*event, expected);
}

TEST(UhidEvents, Create2RefusesWhatDoesNotFit) {
  UhidIdentity identity;
  identity.uniq = std::string(64, 'b');  // no room left for the terminating zero
  EXPECT_FALSE(encode_create2(identity));
  identity.uniq.clear();
  const Bytes too_long(4097, 0);
  identity.report_descriptor = too_long;
  EXPECT_FALSE(encode_create2(identity));
}

TEST(UhidEvents, Input2IsSizeThenReport) {
  const Bytes report = {0x01, 0x5E, 0x01, 0xA2, 0xFE, 0x00, 0x00};
  Bytes expected = typed(kInput2, 6 + report.size());
  put16(expected, 4, static_cast<std::uint16_t>(report.size()));
  std::copy(report.begin(), report.end(), expected.begin() + 6);
  EXPECT_EQ(encode_input2(report), expected);
}

TEST(UhidEvents, DestroyIsItsTypeAlone) {
  EXPECT_EQ(encode_destroy(), typed(kDestroy, 4));
}

TEST(UhidEvents, GetReportReplyEchoesTheIdWithErrorSizeAndData) {
  const Bytes report = {0x42, 0x01, 0x00};
  // id u32 at 4, err u16 at 8, size u16 at 10, data at 12.
  Bytes expected = typed(kGetReportReply, 12 + report.size());
  put32(expected, 4, 0xA1B2C3D4);
  put16(expected, 10, static_cast<std::uint16_t>(report.size()));
  std::copy(report.begin(), report.end(), expected.begin() + 12);
  EXPECT_EQ(encode_get_report_reply(0xA1B2C3D4, 0, report), expected);

  Bytes refused = typed(kGetReportReply, 12);
  put32(refused, 4, 7);
  put16(refused, 8, 5);  // EIO
  EXPECT_EQ(encode_get_report_reply(7, 5, {}), refused);
}

TEST(UhidEvents, SetReportReplyIsIdAndError) {
  Bytes expected = typed(kSetReportReply, 10);
  put32(expected, 4, 0x01020304);
  put16(expected, 8, 5);
  EXPECT_EQ(encode_set_report_reply(0x01020304, 5), expected);
}

TEST(UhidEvents, DecodesTheKernelsRequests) {
  EXPECT_EQ(decode_request(typed(kStart, 12)).kind, UhidRequest::Kind::start);
  EXPECT_EQ(decode_request(typed(kOpen, 4)).kind, UhidRequest::Kind::open);
  EXPECT_EQ(decode_request(typed(kClose, 4)).kind, UhidRequest::Kind::close);
  EXPECT_EQ(decode_request(typed(kDestroy, 4)).kind, UhidRequest::Kind::other);
}

TEST(UhidEvents, DecodesOutputWithItsSizeAfterTheData) {
  // data[4096] at 4, size u16 at 4100, rtype at 4102.
  Bytes event = typed(kOutput, 4103);
  event[4] = 0x04;
  event[5] = 0x01;
  put16(event, 4100, 2);
  event[4102] = 1;  // UHID_OUTPUT_REPORT
  const UhidRequest request = decode_request(event);
  EXPECT_EQ(request.kind, UhidRequest::Kind::output);
  EXPECT_EQ(request.report_type, UhidReportType::output);
  EXPECT_EQ(request.data, (Bytes{0x04, 0x01}));
}

TEST(UhidEvents, DecodesGetReport) {
  // id u32 at 4, rnum at 8, rtype at 9.
  Bytes event = typed(kGetReport, 10);
  put32(event, 4, 99);
  event[8] = 0x42;
  event[9] = 0;  // UHID_FEATURE_REPORT
  const UhidRequest request = decode_request(event);
  EXPECT_EQ(request.kind, UhidRequest::Kind::get_report);
  EXPECT_EQ(request.id, 99u);
  EXPECT_EQ(request.report_id, 0x42);
  EXPECT_EQ(request.report_type, UhidReportType::feature);
  event[9] = 2;  // UHID_INPUT_REPORT
  EXPECT_EQ(decode_request(event).report_type, UhidReportType::input);
}

TEST(UhidEvents, DecodesSetReport) {
  // id u32 at 4, rnum at 8, rtype at 9, size u16 at 10, data at 12.
  Bytes event = typed(kSetReport, 15);
  put32(event, 4, 1234);
  event[8] = 0x42;
  put16(event, 10, 3);
  event[12] = 0x42;
  event[13] = 0x01;
  event[14] = 0x02;
  const UhidRequest request = decode_request(event);
  EXPECT_EQ(request.kind, UhidRequest::Kind::set_report);
  EXPECT_EQ(request.id, 1234u);
  EXPECT_EQ(request.report_id, 0x42);
  EXPECT_EQ(request.data, (Bytes{0x42, 0x01, 0x02}));
}

TEST(UhidEvents, AShortEventReadsAsZeros) {
  const UhidRequest request = decode_request(typed(kSetReport, 8));
  EXPECT_EQ(request.kind, UhidRequest::Kind::set_report);
  EXPECT_TRUE(request.data.empty());
}

}  // namespace
}  // namespace ballmouse::serve
