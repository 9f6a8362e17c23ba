// The bridge's settings through feature report 0x42, byte-exact against the record layout of
// protocol/bridge_settings.h, and the bootloader request, feature report 0x43, on a fake bridge
// that keeps what it is sent.
#include "host/input/hid_bridge.h"

#include <gtest/gtest.h>

#include "input/hid_fake_backend.h"
#include "protocol/bridge_settings.h"

namespace ballmouse::input {
namespace {

using test::Bytes;

// Report 0x42 with a version 1 record: its 16 bytes, then their CRC-16/CCITT-FALSE,
// little-endian.
Bytes settings_report(Bytes record) {
  const std::uint16_t crc = crc16_ccitt_false(record.data(), record.size());
  record.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  record.push_back(static_cast<std::uint8_t>(crc >> 8));
  record.insert(record.begin(), 0x42);
  return record;
}

// Defaults: spacemouse-pro, 256F:C631, identity axes, sensitivity 1.0 (0x0100), dead zone 4,
// dominant off, 8 ms, keep-alive on.
const Bytes kDefaultRecord = {1, 0, 0, 0, 1, 2, 3, 4, 5, 0x00, 0x00, 0x01, 4, 0, 8, 1};

TEST(HidBridge, ReadsTheSettingsRecord) {
  auto state = std::make_shared<test::FakeDeviceState>();
  // generic, 046D:C62B kept, HID X from Y negated, sensitivity 1.5, dead zone 10, dominant on,
  // 16 ms, keep-alive off.
  state->features[0x42] =
      settings_report({1, 1, 1, 1, 1, 2, 3, 4, 5, 0x01, 0x80, 0x01, 10, 1, 16, 0});
  test::FakeDevice device(state);
  BridgeSettings settings = default_bridge_settings();
  std::string error;
  ASSERT_TRUE(read_bridge_settings(device, settings, error)) << error;
  EXPECT_EQ(settings.personality, Personality::generic);
  EXPECT_EQ(settings.pro_usb_id, ProUsbId::pro_wired_046d_c62b);
  EXPECT_EQ(settings.axis_map.source[0], 1);
  EXPECT_EQ(settings.axis_map.sign[0], -1);
  EXPECT_EQ(settings.axis_map.sign[1], 1);
  EXPECT_EQ(settings.sensitivity, 0x0180);
  EXPECT_EQ(settings.dead_zone, 10);
  EXPECT_TRUE(settings.dominant_axis);
  EXPECT_EQ(settings.report_period_ms, 16);
  EXPECT_FALSE(settings.keep_alive);
}

TEST(HidBridge, WritesTheRecordByteForByte) {
  auto state = std::make_shared<test::FakeDeviceState>();
  test::FakeDevice device(state);
  std::string error;
  ASSERT_TRUE(write_bridge_settings(device, default_bridge_settings(), error)) << error;
  ASSERT_EQ(state->sent_features.size(), 1u);
  EXPECT_EQ(state->sent_features[0], settings_report(kDefaultRecord));
}

TEST(HidBridge, InvalidSettingsAreNotSent) {
  auto state = std::make_shared<test::FakeDeviceState>();
  test::FakeDevice device(state);
  BridgeSettings settings = default_bridge_settings();
  settings.report_period_ms = 2;
  std::string error;
  EXPECT_FALSE(write_bridge_settings(device, settings, error));
  EXPECT_EQ(error, "report period out of range");
  EXPECT_TRUE(state->sent_features.empty());
}

TEST(HidBridge, ABadRecordOrNoAnswerIsAnErrorAndChangesNothing) {
  auto state = std::make_shared<test::FakeDeviceState>();
  Bytes corrupt = settings_report(kDefaultRecord);
  corrupt[5] ^= 0x01;
  state->features[0x42] = corrupt;
  test::FakeDevice device(state);
  BridgeSettings settings = default_bridge_settings();
  settings.dead_zone = 99;
  std::string error;
  EXPECT_FALSE(read_bridge_settings(device, settings, error));
  EXPECT_NE(error.find("CRC"), std::string::npos) << error;
  EXPECT_EQ(settings.dead_zone, 99);

  state->features[0x42] = Bytes{0x42, 1, 0, 0};
  EXPECT_FALSE(read_bridge_settings(device, settings, error));
  EXPECT_NE(error.find("too short"), std::string::npos) << error;

  state->refuse_features = true;
  EXPECT_FALSE(read_bridge_settings(device, settings, error));
  EXPECT_NE(error.find("did not answer"), std::string::npos) << error;
}

// docs/bridge.md §6.1: report 0x43 carrying ASCII "boot".
TEST(HidBridge, TheBootloaderRequestIsReport0x43WithTheMagicValue) {
  auto state = std::make_shared<test::FakeDeviceState>();
  test::FakeDevice device(state);
  std::string error;
  ASSERT_TRUE(request_bridge_bootloader(device, error)) << error;
  ASSERT_EQ(state->sent_features.size(), 1u);
  EXPECT_EQ(state->sent_features[0], (Bytes{0x43, 'b', 'o', 'o', 't'}));

  state->refuse_features = true;
  EXPECT_FALSE(request_bridge_bootloader(device, error));
  EXPECT_NE(error.find("0x43"), std::string::npos) << error;
}

TEST(HidBridge, BridgesAreFoundBySerialNumber) {
  const std::vector<HidDeviceEntry> devices = {
      test::hid_entry("/dev/hidraw0", 0x256F, 0xC631),
      test::hid_entry("/dev/hidraw1", 0x256F, 0xC631, "ballmouse-01"),
      test::hid_entry("/dev/hidraw2", 0x1209, 0x0001, "ballmouse-02"),
  };
  const std::vector<HidDeviceEntry> bridges = find_bridges(devices);
  ASSERT_EQ(bridges.size(), 2u);
  EXPECT_EQ(bridges[0].path, "/dev/hidraw1");
  EXPECT_EQ(bridges[1].path, "/dev/hidraw2");
}

}  // namespace
}  // namespace ballmouse::input
