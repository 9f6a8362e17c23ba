// UhidDevice over one end of a socketpair standing in for /dev/uhid: each call writes exactly
// one event, requests are read back as the kernel writes them, and opening a missing node or one
// without permission says what to do.
#include "host/serve/uhid_device.h"

#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ballmouse::serve {
namespace {

using Bytes = std::vector<std::uint8_t>;

class UhidDeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    int fds[2];
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    device_.emplace(fds[0]);
    kernel_ = fds[1];
  }
  void TearDown() override { ::close(kernel_); }

  // The next event the device wrote, as the kernel would read it.
  Bytes next_event() {
    std::vector<std::uint8_t> buffer(uhid_event_size());
    const ssize_t got = ::read(kernel_, buffer.data(), buffer.size());
    if (got < 0) return {};
    buffer.resize(static_cast<std::size_t>(got));
    return buffer;
  }

  std::optional<UhidDevice> device_;
  int kernel_ = -1;
};

TEST_F(UhidDeviceTest, EachCallWritesOneEvent) {
  const Bytes descriptor = {0x05, 0x01};
  UhidIdentity identity;
  identity.name = "x";
  identity.report_descriptor = descriptor;
  ASSERT_TRUE(device_->create(identity));
  EXPECT_EQ(next_event(), *encode_create2(identity));

  const Bytes report = {0x03, 0x01, 0x00};
  ASSERT_TRUE(device_->send_input(report));
  EXPECT_EQ(next_event(), encode_input2(report));

  ASSERT_TRUE(device_->reply_get_report(5, Bytes{0x04, 0x00}));
  EXPECT_EQ(next_event(), encode_get_report_reply(5, 0, Bytes{0x04, 0x00}));
  ASSERT_TRUE(device_->reply_get_report(6, std::nullopt));
  EXPECT_EQ(next_event(), encode_get_report_reply(6, 5, {}));  // EIO

  ASSERT_TRUE(device_->reply_set_report(7, false));
  EXPECT_EQ(next_event(), encode_set_report_reply(7, 5));
  ASSERT_TRUE(device_->destroy());
  EXPECT_EQ(next_event(), encode_destroy());
}

TEST_F(UhidDeviceTest, ReadsTheKernelsRequests) {
  // UHID_GET_REPORT of feature 0x42, id 3, as the kernel writes it.
  const std::array<std::uint8_t, 10> get = {9, 0, 0, 0, 3, 0, 0, 0, 0x42, 0};
  ASSERT_EQ(::write(kernel_, get.data(), get.size()), static_cast<ssize_t>(get.size()));
  const std::optional<UhidRequest> request = device_->read_request();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->kind, UhidRequest::Kind::get_report);
  EXPECT_EQ(request->id, 3u);
  EXPECT_EQ(request->report_id, 0x42);
}

TEST(UhidDeviceClosed, AClosedPeerIsAnError) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  ::close(fds[1]);
  UhidDevice orphan(fds[0]);
  EXPECT_FALSE(orphan.read_request());
  EXPECT_FALSE(orphan.error().empty());
}

TEST(UhidDeviceOpen, AMissingNodeSaysToLoadTheModule) {
  std::string error;
  EXPECT_FALSE(UhidDevice::open("/nonexistent/uhid", error));
  EXPECT_NE(error.find("cannot open /nonexistent/uhid"), std::string::npos) << error;
  EXPECT_NE(error.find("modprobe uhid"), std::string::npos) << error;
}

}  // namespace
}  // namespace ballmouse::serve
