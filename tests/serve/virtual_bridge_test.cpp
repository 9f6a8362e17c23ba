// The bridge without hardware against the protocol/ functions the firmware runs: its reports are
// those of the mapping and the report pacer, GET_REPORT and SET_REPORT answer as the bridge's
// (docs/bridge.md §2), and new settings wait for the caller before they take effect.
#include "host/serve/virtual_bridge.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "protocol/bridge_mapping.h"
#include "protocol/hid_descriptor.h"

namespace ballmouse::serve {
namespace {

using Bytes = std::vector<std::uint8_t>;

input::InputEvent motion(std::array<std::int16_t, kAxisCount> axes) {
  input::InputEvent event;
  event.kind = input::InputEvent::Kind::motion;
  event.axes = axes;
  return event;
}

input::InputEvent buttons(std::uint32_t mask) {
  input::InputEvent event;
  event.kind = input::InputEvent::Kind::buttons;
  event.buttons = input::ButtonSet::from_mask(mask);
  return event;
}

Bytes settings_report(const BridgeSettings& settings) {
  Bytes report(1 + kBridgeSettingsLength);
  report[0] = kSettingsReportId;
  encode_bridge_settings(settings, report.data() + 1);
  return report;
}

TEST(VirtualBridge, MotionGoesOutMappedAsReportsOneAndTwo) {
  const BridgeSettings settings = default_bridge_settings();
  VirtualBridge bridge(settings, 1000);
  const std::array<std::int16_t, kAxisCount> canonical = {4000, -2000, 1000, 800, -400, 200};
  bridge.on_event(motion(canonical), Family::spaceball, Model::sb4000flx);

  int16_t hid_axes[kAxisCount];
  map_motion(settings, Family::spaceball, canonical.data(), hid_axes);
  Bytes translation(kAxisReportLength), rotation(kAxisReportLength);
  encode_translation_report(hid_axes, translation.data());
  encode_rotation_report(hid_axes, rotation.data());
  EXPECT_EQ(bridge.take_report(1000), translation);
  EXPECT_EQ(bridge.take_report(1000), rotation);
  EXPECT_TRUE(bridge.take_report(1000).empty());
  // Off-centre: the next repeat one report period after the last report.
  EXPECT_EQ(bridge.next_report_in_ms(1000), settings.report_period_ms);
  EXPECT_EQ(bridge.next_report_in_ms(1000 + settings.report_period_ms), 0u);
  EXPECT_EQ(bridge.take_report(1000 + settings.report_period_ms)[0], kTranslationReportId);
}

TEST(VirtualBridge, ButtonsGoThroughThePersonalitysMap) {
  VirtualBridge bridge(default_bridge_settings(), 0);
  bridge.on_event(buttons(0x0001), Family::spaceball, Model::sb4000flx);
  Bytes expected(kMaxInputReportLength);
  expected.resize(
      map_button_report(Personality::spacemouse_pro, Model::sb4000flx, 0x0001, expected.data()));
  EXPECT_EQ(bridge.take_report(0), expected);
  EXPECT_FALSE(bridge.next_report_in_ms(0));
}

TEST(VirtualBridge, ALostDeviceReturnsToRest) {
  VirtualBridge bridge(default_bridge_settings(), 0);
  bridge.on_event(motion({4000, 0, 0, 0, 0, 0}), Family::spaceball, Model::sb4000flx);
  bridge.take_report(0);
  bridge.on_device_lost();
  const Bytes zero_translation = {kTranslationReportId, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(bridge.take_report(1), zero_translation);
}

TEST(VirtualBridge, GetReportAnswersAsTheBridge) {
  const BridgeSettings settings = default_bridge_settings();
  VirtualBridge bridge(settings, 0);
  EXPECT_EQ(bridge.get_report(UhidReportType::feature, kSettingsReportId),
            settings_report(settings));
  const std::optional<Bytes> led = bridge.get_report(UhidReportType::output, kLedReportId);
  EXPECT_EQ(led, (Bytes{kLedReportId, 0}));
  EXPECT_EQ(bridge.get_report(UhidReportType::input, kTranslationReportId),
            (Bytes{kTranslationReportId, 0, 0, 0, 0, 0, 0}));
  EXPECT_FALSE(bridge.get_report(UhidReportType::feature, 0x77));
}

TEST(VirtualBridge, VendorFeaturesOfSpaceMouseProReadAsZeros) {
  VirtualBridge bridge(default_bridge_settings(), 0);
  const PersonalityProfile profile = personality_profile(Personality::spacemouse_pro);
  ASSERT_GT(profile.vendor_feature_count, 0);
  const std::uint8_t id = profile.vendor_features[0].first_id;
  const std::optional<Bytes> report = bridge.get_report(UhidReportType::feature, id);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->size(), feature_report_length(profile, id) + 1);
  EXPECT_EQ((*report)[0], id);
  for (std::size_t i = 1; i < report->size(); ++i)
    EXPECT_EQ((*report)[i], 0);
}

TEST(VirtualBridge, NewSettingsWaitForTheCaller) {
  VirtualBridge bridge(default_bridge_settings(), 0);
  BridgeSettings wanted = default_bridge_settings();
  wanted.personality = Personality::generic;
  wanted.dead_zone = 20;
  BridgeSettings returned{};
  EXPECT_EQ(bridge.set_report(UhidReportType::feature, settings_report(wanted), returned),
            VirtualBridge::SetReport::new_settings);
  EXPECT_EQ(returned.dead_zone, 20);
  EXPECT_EQ(bridge.settings().dead_zone, default_bridge_settings().dead_zone);
  bridge.apply_settings(returned);
  EXPECT_EQ(bridge.settings().dead_zone, 20);
  EXPECT_EQ(bridge.profile().personality, Personality::generic);
}

TEST(VirtualBridge, BadReportsAreRefused) {
  VirtualBridge bridge(default_bridge_settings(), 0);
  BridgeSettings returned{};
  Bytes corrupt = settings_report(default_bridge_settings());
  corrupt[5] ^= 0xFF;  // the CRC no longer matches
  EXPECT_EQ(bridge.set_report(UhidReportType::feature, corrupt, returned),
            VirtualBridge::SetReport::refused);
  EXPECT_EQ(bridge.set_report(UhidReportType::feature, Bytes{kSettingsReportId, 1}, returned),
            VirtualBridge::SetReport::refused);
  EXPECT_EQ(bridge.set_report(UhidReportType::output, Bytes{kLedReportId}, returned),
            VirtualBridge::SetReport::refused);
  EXPECT_EQ(bridge.set_report(UhidReportType::input, Bytes{kTranslationReportId}, returned),
            VirtualBridge::SetReport::refused);
}

TEST(VirtualBridge, TheLedReportSetsTheHostLed) {
  VirtualBridge bridge(default_bridge_settings(), 0);
  BridgeSettings returned{};
  EXPECT_EQ(bridge.set_report(UhidReportType::output, Bytes{kLedReportId, 1}, returned),
            VirtualBridge::SetReport::accepted);
  EXPECT_TRUE(bridge.host_led());
  EXPECT_EQ(bridge.get_report(UhidReportType::output, kLedReportId), (Bytes{kLedReportId, 1}));
}

}  // namespace
}  // namespace ballmouse::serve
