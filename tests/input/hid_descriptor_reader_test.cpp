// Reading a hidraw node's descriptor from sysfs (docs/hid-devices.md §6.2), against a sysfs tree
// made here.
#include "host/input/hid_descriptor_reader.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

namespace ballmouse::input {
namespace {

class HidDescriptorReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        std::filesystem::temp_directory_path() / ("ballmouse-sysfs-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root_ / "class/hidraw/hidraw7/device");
    std::ofstream(root_ / "class/hidraw/hidraw7/device/report_descriptor", std::ios::binary)
        .write("\x05\x01\x09\x08\xA1\x01\xC0", 7);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path root_;
};

TEST_F(HidDescriptorReaderTest, ReadsTheSysfsCopyOfAHidrawNode) {
  const auto bytes = read_hidraw_descriptor("/dev/hidraw7", root_);
  ASSERT_TRUE(bytes.has_value());
  EXPECT_EQ(*bytes, (std::vector<std::uint8_t>{0x05, 0x01, 0x09, 0x08, 0xA1, 0x01, 0xC0}));
}

TEST_F(HidDescriptorReaderTest, NothingForOtherNodesOrPaths) {
  EXPECT_FALSE(read_hidraw_descriptor("/nonexistent/hidraw8", root_).has_value());
  EXPECT_FALSE(read_hidraw_descriptor("3-7:1.0", root_).has_value());  // hidapi's libusb paths
  EXPECT_FALSE(read_hidraw_descriptor("sim:0", root_).has_value());
}

}  // namespace
}  // namespace ballmouse::input
