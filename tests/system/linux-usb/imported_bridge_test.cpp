// The USB/IP device side without a kernel: URBs as vhci-hcd sends them, straight into
// ImportedBridge, against the real firmware in simavr. The guest test meets the UNLINK race only
// when the timing happens to produce it; here both of its sides are forced.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "imported_bridge.h"
#include "tests/firmware/harness/usb_requests.h"

namespace ballmouse::usbip {
namespace {

constexpr std::uint32_t kDevid = 1 << 16 | 2;

void put32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<std::uint8_t>(value >> shift));
}

std::uint32_t get32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return std::uint32_t{bytes[at]} << 24 | std::uint32_t{bytes[at + 1]} << 16 |
         std::uint32_t{bytes[at + 2]} << 8 | bytes[at + 3];
}

std::vector<std::uint8_t> submit(std::uint32_t seqnum, std::uint32_t direction,
                                 std::uint32_t endpoint, std::uint32_t length,
                                 const sim::SetupPacket& setup = {},
                                 const std::vector<std::uint8_t>& out_data = {}) {
  std::vector<std::uint8_t> command;
  for (std::uint32_t field :
       {kCmdSubmit, seqnum, kDevid, direction, endpoint, 0u, length, 0u, 0xFFFFFFFFu, 0u}) {
    put32(command, field);
  }
  const std::uint8_t bytes[8] = {setup.request_type,
                                 setup.request,
                                 static_cast<std::uint8_t>(setup.value),
                                 static_cast<std::uint8_t>(setup.value >> 8),
                                 static_cast<std::uint8_t>(setup.index),
                                 static_cast<std::uint8_t>(setup.index >> 8),
                                 static_cast<std::uint8_t>(setup.length),
                                 static_cast<std::uint8_t>(setup.length >> 8)};
  command.insert(command.end(), bytes, bytes + 8);
  command.insert(command.end(), out_data.begin(), out_data.end());
  return command;
}

std::vector<std::uint8_t> unlink(std::uint32_t seqnum, std::uint32_t victim) {
  std::vector<std::uint8_t> command;
  for (std::uint32_t field : {kCmdUnlink, seqnum, kDevid, 0u, 0u, victim})
    put32(command, field);
  command.resize(kUrbHeaderSize);
  return command;
}

struct Reply {
  std::uint32_t command;
  std::uint32_t seqnum;
  std::int32_t status;
  std::vector<std::uint8_t> data;
};

class ImportedBridgeTest : public testing::Test {
 protected:
  ImportedBridgeTest()
      : imported_(
            bridge_,
            [this](const std::vector<std::uint8_t>& bytes) {
              replies_.push_back({get32(bytes, 0),
                                  get32(bytes, 4),
                                  static_cast<std::int32_t>(get32(bytes, 20)),
                                  {bytes.begin() + kUrbHeaderSize, bytes.end()}});
            },
            [](const std::string&) {}) {}

  std::optional<DeviceRecord> import() {
    std::string problem;
    auto record = imported_.import("1-1", problem);
    EXPECT_TRUE(record) << problem;
    return record;
  }
  void send(std::vector<std::uint8_t> command) { ASSERT_TRUE(imported_.receive(command)); }
  std::optional<Reply> reply_to(std::uint32_t seqnum) const {
    for (const Reply& reply : replies_) {
      if (reply.seqnum == seqnum) return reply;
    }
    return std::nullopt;
  }
  void configure() {
    send(submit(1, kDirectionOut, 0, 0, sim::set_configuration(1)));
    ASSERT_TRUE(reply_to(1));
    ASSERT_EQ(reply_to(1)->status, kStatusOk);
  }

  sim::SimulatedBridge bridge_;
  std::vector<Reply> replies_;
  ImportedBridge imported_;
};

TEST_F(ImportedBridgeTest, ImportDescribesTheDefaultIdentityAtFullSpeed) {
  const auto record = import();
  ASSERT_TRUE(record);
  EXPECT_EQ(record->vendor_id, 0x256F);
  EXPECT_EQ(record->product_id, 0xC631);
  EXPECT_EQ(record->speed, kSpeedFull);
  EXPECT_EQ(record->interface_count, 1);
  EXPECT_EQ(record->bus_id, "1-1");
}

TEST_F(ImportedBridgeTest, ControlTransfersReturnTheFirmwaresAnswer) {
  import();
  send(submit(7, kDirectionIn, 0, 64, sim::get_descriptor(sim::kDeviceDescriptor, 0, 64)));
  const auto device = reply_to(7);
  ASSERT_TRUE(device);
  EXPECT_EQ(device->command, kRetSubmit);
  EXPECT_EQ(device->status, kStatusOk);
  ASSERT_EQ(device->data.size(), 18u);
  EXPECT_EQ(device->data[1], sim::kDeviceDescriptor);

  // A full-speed device has no device qualifier: the firmware STALLs, the URB reports EPIPE.
  send(submit(8, kDirectionIn, 0, 10, sim::get_descriptor(sim::kDeviceQualifierDescriptor, 0, 10)));
  ASSERT_TRUE(reply_to(8));
  EXPECT_EQ(reply_to(8)->status, kStatusStall);
}

TEST_F(ImportedBridgeTest, TheLedReportArrivesAsSetReport) {
  import();
  configure();
  const std::vector<std::uint8_t> led = {4, 1};
  send(submit(9, kDirectionOut, 0, 2, sim::set_report(sim::ReportType::output, 4, 0, 2), led));
  ASSERT_TRUE(reply_to(9));
  EXPECT_EQ(reply_to(9)->status, kStatusOk);
  send(submit(10, kDirectionIn, 0, 2, sim::get_report(sim::ReportType::output, 4, 0, 2)));
  ASSERT_TRUE(reply_to(10));
  EXPECT_EQ(reply_to(10)->data, led);
}

// Found by fuzz_usbip_server: a control read with a negative buffer_length was cut to that
// length read as unsigned, and the server died on std::length_error.
TEST_F(ImportedBridgeTest, AControlReadWithANegativeBufferLengthGetsNoData) {
  import();
  send(
      submit(13, kDirectionIn, 0, 0xFFFFFFF0u, sim::get_descriptor(sim::kDeviceDescriptor, 0, 18)));
  ASSERT_TRUE(reply_to(13));
  EXPECT_EQ(reply_to(13)->status, kStatusOk);
  EXPECT_TRUE(reply_to(13)->data.empty());
}

TEST_F(ImportedBridgeTest, AnUndeclaredEndpointStalls) {
  import();
  configure();
  send(submit(11, kDirectionIn, 2, 8));
  send(submit(12, kDirectionOut, 1, 2, {}, {4, 1}));
  ASSERT_TRUE(reply_to(11));
  ASSERT_TRUE(reply_to(12));
  EXPECT_EQ(reply_to(11)->status, kStatusStall);
  EXPECT_EQ(reply_to(12)->status, kStatusStall);
}

TEST_F(ImportedBridgeTest, AHeldInterruptUrbIsDroppedByUnlinkAndNeverAnswered) {
  import();
  configure();
  send(submit(20, kDirectionIn, 1, 8));
  bridge_.run_for(sim::milliseconds(200));  // no serial device: no report to give
  EXPECT_FALSE(reply_to(20));

  send(unlink(21, 20));
  ASSERT_TRUE(reply_to(21));
  EXPECT_EQ(reply_to(21)->command, kRetUnlink);
  EXPECT_EQ(reply_to(21)->status, kStatusUnlinked);
  bridge_.run_for(sim::milliseconds(200));
  EXPECT_FALSE(reply_to(20));
}

TEST_F(ImportedBridgeTest, AnUnlinkAfterTheReportWentOutSucceeds) {
  bridge_.connect_device("4000flx");
  import();
  configure();
  send(submit(30, kDirectionIn, 1, 8));
  emulator::PhysicalState pushed;
  pushed.raw = {800, 0, 0, 0, 0, 0};
  bridge_.serial().set_state(pushed);
  bridge_.board().run_until([&] { return reply_to(30).has_value(); },
                            bridge_.board().now() + sim::milliseconds(10000));
  const auto report = reply_to(30);
  ASSERT_TRUE(report) << "no report within 10 s of simulated time";
  EXPECT_EQ(report->status, kStatusOk);
  ASSERT_FALSE(report->data.empty());
  EXPECT_EQ(report->data[0], 1);  // report 1: translation

  send(unlink(31, 30));
  ASSERT_TRUE(reply_to(31));
  EXPECT_EQ(reply_to(31)->status, kStatusOk);
}

TEST_F(ImportedBridgeTest, ReleaseDropsHeldUrbs) {
  import();
  configure();
  send(submit(40, kDirectionIn, 1, 8));
  imported_.release();
  EXPECT_FALSE(imported_.imported());
  bridge_.run_for(sim::milliseconds(100));
  EXPECT_FALSE(reply_to(40));
}

}  // namespace
}  // namespace ballmouse::usbip
