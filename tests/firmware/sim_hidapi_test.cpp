// The test-only hidapi, used only through the plain hidapi API (and hidsim.h for the set-up), as
// host code would use libhidapi-hidraw against a real bridge.
#include <hidapi/hidapi.h>

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "protocol/bridge_mapping.h"
#include "protocol/bridge_settings.h"
#include "protocol/hid_descriptor.h"
#include "protocol/hid_reports.h"
#include "protocol/magellan_commands.h"
#include "tests/firmware/bridge_test.h"
#include "tests/firmware/sim_hidapi/hidsim.h"

namespace ballmouse::hidsim {
namespace {

using emulator::kMillisecond;
using emulator::kSecond;

// The device is found and initialised within a few simulated seconds of power-up
// (bridge_test.h ready_within); the scripts act after that.
constexpr emulator::Micros kScriptStart = 9 * kSecond;

emulator::ScriptStep raw_step(emulator::Micros at, std::array<std::int16_t, kAxisCount> raw) {
  emulator::ScriptStep step;
  step.at = at;
  step.raw = raw;
  return step;
}

emulator::ScriptStep button_step(emulator::Micros at, std::uint16_t buttons) {
  emulator::ScriptStep step;
  step.at = at;
  step.buttons = buttons;
  return step;
}

class SimHidapiTest : public testing::Test {
 protected:
  void start(const std::string& model, std::vector<emulator::ScriptStep> script = {}) {
    Config config;
    config.device_model = model;
    config.script = std::move(script);
    configure(config);
    ASSERT_EQ(hid_init(), 0) << "hid_init: "
                             << testing::PrintToString(std::wstring(hid_error(nullptr)));
  }

  void TearDown() override {
    if (device_) hid_close(device_);
    hid_exit();
  }

  // The entry with usage page 1 / usage 8 (docs/hid-devices.md §6.1), opened.
  void open_bridge() {
    hid_device_info* entries = hid_enumerate(0, 0);
    ASSERT_NE(entries, nullptr);
    std::string path;
    for (const hid_device_info* entry = entries; entry; entry = entry->next) {
      if (entry->usage_page == 0x01 && entry->usage == 0x08) path = entry->path;
    }
    hid_free_enumeration(entries);
    ASSERT_FALSE(path.empty());
    device_ = hid_open_path(path.c_str());
    ASSERT_NE(device_, nullptr);
  }

  sim::Cycles now() {
    sim::Cycles cycle = 0;
    with_bridge([&](sim::SimulatedBridge& bridge) { cycle = bridge.board().now(); });
    return cycle;
  }

  hid_device* device_ = nullptr;
};

TEST_F(SimHidapiTest, EnumerateFindsTheBridgeAsAMultiAxisController) {
  ASSERT_NO_FATAL_FAILURE(start("4000flx"));
  hid_device_info* entries = hid_enumerate(0, 0);
  ASSERT_NE(entries, nullptr);
  std::set<std::string> paths;
  bool multi_axis = false;
  for (const hid_device_info* entry = entries; entry; entry = entry->next) {
    paths.insert(entry->path);
    EXPECT_EQ(entry->vendor_id, 0x256F);
    EXPECT_EQ(entry->product_id, 0xC631);
    EXPECT_EQ(std::wstring(entry->serial_number).rfind(L"ballmouse", 0), 0u);
    EXPECT_EQ(std::wstring(entry->manufacturer_string), L"3Dconnexion");
    EXPECT_EQ(entry->interface_number, 0);
    EXPECT_EQ(entry->bus_type, HID_API_BUS_USB);
    multi_axis |= entry->usage_page == 0x01 && entry->usage == 0x08;
  }
  hid_free_enumeration(entries);
  EXPECT_TRUE(multi_axis);
  EXPECT_EQ(paths.size(), 1u) << "hidapi 0.13 lists every collection under the one path";
  EXPECT_EQ(hid_enumerate(0x1209, 0x0001), nullptr);
  EXPECT_EQ(std::string(hid_version_str()), "0.13.1");
}

TEST_F(SimHidapiTest, ReadsGiveReportsOneTwoAndThreeAsTheBridgeMapsThem) {
  const std::array<std::int16_t, kAxisCount> raw = {2000, 0, -1000, 0, 400, 0};
  ASSERT_NO_FATAL_FAILURE(start(
      "3003", {raw_step(kScriptStart, raw), button_step(kScriptStart + 500 * kMillisecond, 1 << 9),
               raw_step(kScriptStart + 800 * kMillisecond, {}),
               button_step(kScriptStart + 900 * kMillisecond, 0)}));
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  std::vector<std::vector<std::uint8_t>> reports;
  unsigned char buffer[64];
  while (now() < static_cast<sim::Cycles>(kScriptStart + 1500 * kMillisecond) * 16) {
    const int length = hid_read_timeout(device_, buffer, sizeof buffer, 100);
    ASSERT_GE(length, 0) << testing::PrintToString(std::wstring(hid_error(device_)));
    if (length > 0) reports.emplace_back(buffer, buffer + length);
  }

  int16_t expected[kAxisCount];
  map_motion(default_bridge_settings(), Family::spaceball, raw.data(), expected);
  bool translation = false;
  bool rotation = false;
  bool buttons = false;
  for (const auto& report : reports) {
    int16_t axes[kAxisCount] = {};
    if (report[0] == kTranslationReportId && !translation && report.size() == 7) {
      ASSERT_TRUE(decode_axis_report(report.data(), report.size(), axes));
      EXPECT_EQ(axes[kHidX], expected[kHidX]);
      EXPECT_EQ(axes[kHidY], expected[kHidY]);
      EXPECT_EQ(axes[kHidZ], expected[kHidZ]);
      translation = true;
    } else if (report[0] == kRotationReportId && !rotation && report.size() == 7) {
      ASSERT_TRUE(decode_axis_report(report.data(), report.size(), axes));
      EXPECT_EQ(axes[kHidRz], expected[kHidRz]);
      rotation = true;
    } else if (report[0] == kButtonReportId && !buttons) {
      std::uint32_t usages = 0;
      ASSERT_TRUE(
          decode_button_report(Personality::spacemouse_pro, report.data(), report.size(), &usages));
      EXPECT_EQ(usages, map_buttons(Personality::spacemouse_pro, Model::sb3003c, 1 << 9));
      buttons = true;
    }
  }
  EXPECT_TRUE(translation && rotation && buttons) << reports.size() << " reports";
}

TEST_F(SimHidapiTest, FeatureReportGetAndSetWork) {
  ASSERT_NO_FATAL_FAILURE(start(""));
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  unsigned char report[1 + kBridgeSettingsLength] = {kSettingsReportId};
  ASSERT_EQ(hid_get_feature_report(device_, report, sizeof report), 19);
  BridgeSettings settings{};
  ASSERT_EQ(decode_bridge_settings(report + 1, kBridgeSettingsLength, &settings),
            SettingsError::none);
  EXPECT_EQ(settings.dead_zone, default_bridge_settings().dead_zone);

  settings.dead_zone = 30;
  ASSERT_EQ(encode_bridge_settings(settings, report + 1), SettingsError::none);
  EXPECT_EQ(hid_send_feature_report(device_, report, sizeof report), 19);
  unsigned char read_back[1 + kBridgeSettingsLength] = {kSettingsReportId};
  ASSERT_EQ(hid_get_feature_report(device_, read_back, sizeof read_back), 19);
  EXPECT_EQ(read_back[1 + 12], 30);

  report[1 + 16] ^= 0xFF;  // a broken CRC
  EXPECT_EQ(hid_send_feature_report(device_, report, sizeof report), -1);
  EXPECT_NE(std::wstring(hid_error(device_)), L"Success");
}

TEST_F(SimHidapiTest, WriteSendsTheLedReport) {
  ASSERT_NO_FATAL_FAILURE(start("magellan"));
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  advance(9 * kSecond);
  const unsigned char led_on[kLedReportLength] = {kLedReportId, 1};
  EXPECT_EQ(hid_write(device_, led_on, sizeof led_on), 2);
  advance(100 * kMillisecond);
  std::string sent;
  with_bridge([&](sim::SimulatedBridge& bridge) { sent = bridge.serial().sent_text(); });
  EXPECT_NE(sent.find(sim::encoded([](std::uint8_t* out, std::size_t capacity) {
    return magellan_encode_leds(0x07, out, capacity);
  })),
            std::string::npos);
}

TEST_F(SimHidapiTest, TimePassesOnlyInsideCallsThatWait) {
  ASSERT_NO_FATAL_FAILURE(start(""));
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  const sim::Cycles before = now();
  unsigned char buffer[64];
  EXPECT_EQ(hid_read_timeout(device_, buffer, sizeof buffer, 50), 0);
  const sim::Cycles after = now();
  EXPECT_GE(after - before, sim::milliseconds(50));
  EXPECT_LT(after - before, sim::milliseconds(52));
  EXPECT_EQ(now(), after);
}

TEST_F(SimHidapiTest, ANewPersonalityEndsTheOldHandleAndAppearsUnderANewPath) {
  ASSERT_NO_FATAL_FAILURE(start(""));
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  BridgeSettings generic = default_bridge_settings();
  generic.personality = Personality::generic;
  unsigned char report[1 + kBridgeSettingsLength] = {kSettingsReportId};
  ASSERT_EQ(encode_bridge_settings(generic, report + 1), SettingsError::none);
  ASSERT_EQ(hid_send_feature_report(device_, report, sizeof report), 19);
  unsigned char buffer[64];
  EXPECT_EQ(hid_read_timeout(device_, buffer, sizeof buffer, 1000), -1);
  advance(kSecond);

  hid_device_info* entries = hid_enumerate(0x1209, 0x0001);
  ASSERT_NE(entries, nullptr);
  EXPECT_EQ(std::wstring(entries->product_string), L"ballmouse bridge (test ID)");
  EXPECT_EQ(std::string(entries->path), "sim:1");
  const auto descriptor = report_descriptor(entries->path);
  hid_free_enumeration(entries);
  ASSERT_TRUE(descriptor.has_value());
  std::size_t length = 0;
  const std::uint8_t* expected = hid_report_descriptor(Personality::generic, &length);
  EXPECT_EQ(*descriptor, std::vector<std::uint8_t>(expected, expected + length));
  EXPECT_EQ(report_descriptor("sim:0"), std::nullopt);
}

TEST_F(SimHidapiTest, AnUnpluggedBridgeFailsReadsAndIsFoundWhenPluggedBack) {
  ASSERT_NO_FATAL_FAILURE(start(""));
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  unplug();
  unsigned char buffer[64];
  EXPECT_EQ(hid_read_timeout(device_, buffer, sizeof buffer, 10), -1);
  EXPECT_EQ(hid_enumerate(0, 0), nullptr);
  plug();
  hid_close(device_);
  device_ = nullptr;
  ASSERT_NO_FATAL_FAILURE(open_bridge());
  EXPECT_EQ(hid_read_timeout(device_, buffer, sizeof buffer, 10), 0);
}

}  // namespace
}  // namespace ballmouse::hidsim
