// What the bridge sends for decoded events (docs/bridge.md §4, §4.1): per-family scales at the ends
// of the native ranges, the canonical-to-HID frame, the settings' dead zone, sensitivity, dominant
// axis and sign/swap, and the button maps of both personalities with the 3003 rule.
#include "protocol/bridge_mapping.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ballmouse {
namespace {

using Axes = std::array<int16_t, kAxisCount>;
using Bytes = std::vector<uint8_t>;

BridgeSettings plain_settings() {
  BridgeSettings settings = default_bridge_settings();
  settings.dead_zone = 0;
  return settings;
}

Axes map(const BridgeSettings& settings, Family family, const Axes& canonical) {
  Axes hid{};
  map_motion(settings, family, canonical.data(), hid.data());
  return hid;
}

// The HID X value for canonical tx alone, and the HID Rx value for canonical rx alone: both are
// unchanged by the frame (docs/bridge.md §4.1).
int16_t hid_x_for_tx(Family family, int16_t tx) {
  return map(plain_settings(), family, Axes{tx, 0, 0, 0, 0, 0})[kHidX];
}
int16_t hid_rx_for_rx(Family family, int16_t rx) {
  return map(plain_settings(), family, Axes{0, 0, 0, rx, 0, 0})[kHidRx];
}

TEST(BridgeMapping, SpaceballTranslationRangeEndsAtThreeHundredFifty) {
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, 8000), 350);
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, -8000), -350);
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, 4000), 175);
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, -4000), -175);
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, 0), 0);
}

TEST(BridgeMapping, SpaceballRotationRangeEndsAtThreeHundredFifty) {
  EXPECT_EQ(hid_rx_for_rx(Family::spaceball, 1600), 350);
  EXPECT_EQ(hid_rx_for_rx(Family::spaceball, -1600), -350);
  EXPECT_EQ(hid_rx_for_rx(Family::spaceball, 800), 175);
  // Rotation has its own scale: the translation scale would give 35 here.
  EXPECT_EQ(hid_rx_for_rx(Family::spaceball, 160), 35);
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, 160), 7);
}

TEST(BridgeMapping, MagellanLinearRangeEndsAtThreeHundredFifty) {
  EXPECT_EQ(hid_x_for_tx(Family::magellan, 400), 350);
  EXPECT_EQ(hid_x_for_tx(Family::magellan, -400), -350);
  EXPECT_EQ(hid_x_for_tx(Family::magellan, 200), 175);
  EXPECT_EQ(hid_rx_for_rx(Family::magellan, 400), 350);
  EXPECT_EQ(hid_rx_for_rx(Family::magellan, -200), -175);
}

TEST(BridgeMapping, SpaceOrbRangeEndsAtThreeHundredFifty) {
  EXPECT_EQ(hid_x_for_tx(Family::spaceorb, 508), 350);
  EXPECT_EQ(hid_x_for_tx(Family::spaceorb, -508), -350);
  EXPECT_EQ(hid_x_for_tx(Family::spaceorb, 254), 175);
  EXPECT_EQ(hid_rx_for_rx(Family::spaceorb, -254), -175);
}

TEST(BridgeMapping, ValuesPastTheNativeRangeSaturate) {
  for (const Family family : {Family::spaceball, Family::magellan, Family::spaceorb}) {
    EXPECT_EQ(hid_x_for_tx(family, 32767), 350);
    EXPECT_EQ(hid_x_for_tx(family, -32768), -350);
    EXPECT_EQ(hid_rx_for_rx(family, 32767), 350);
    EXPECT_EQ(hid_rx_for_rx(family, -32768), -350);
  }
  EXPECT_EQ(hid_x_for_tx(Family::spaceball, 8200), 350);
  EXPECT_EQ(hid_rx_for_rx(Family::spaceball, 1700), 350);
  EXPECT_EQ(hid_x_for_tx(Family::magellan, 2047), 350);
  EXPECT_EQ(hid_x_for_tx(Family::magellan, -2048), -350);
  EXPECT_EQ(hid_x_for_tx(Family::spaceorb, 511), 350);
  EXPECT_EQ(hid_x_for_tx(Family::spaceorb, -512), -350);
}

TEST(BridgeMapping, EveryCanonicalAxisLandsOnItsHidAxisWithItsSign) {
  // docs/bridge.md §4.1: X = tx, Y = -tz, Z = -ty, Rx = rx, Ry = -rz, Rz = -ry.
  const BridgeSettings settings = plain_settings();
  EXPECT_EQ(map(settings, Family::spaceball, {8000, 0, 0, 0, 0, 0}), (Axes{350, 0, 0, 0, 0, 0}));
  EXPECT_EQ(map(settings, Family::spaceball, {0, 8000, 0, 0, 0, 0}), (Axes{0, 0, -350, 0, 0, 0}));
  EXPECT_EQ(map(settings, Family::spaceball, {0, 0, 8000, 0, 0, 0}), (Axes{0, -350, 0, 0, 0, 0}));
  EXPECT_EQ(map(settings, Family::spaceball, {0, 0, 0, 1600, 0, 0}), (Axes{0, 0, 0, 350, 0, 0}));
  EXPECT_EQ(map(settings, Family::spaceball, {0, 0, 0, 0, 1600, 0}), (Axes{0, 0, 0, 0, 0, -350}));
  EXPECT_EQ(map(settings, Family::spaceball, {0, 0, 0, 0, 0, 1600}), (Axes{0, 0, 0, 0, -350, 0}));
  EXPECT_EQ(map(settings, Family::spaceball, {-8000, -8000, -8000, -1600, -1600, -1600}),
            (Axes{-350, 350, 350, -350, 350, 350}));
}

TEST(BridgeMapping, DeadZoneZeroesSmallDeflectionsOnly) {
  BridgeSettings settings = plain_settings();
  settings.dead_zone = 4;
  // Magellan scales by 7/8: native 5 is 4.375 (inside), native 6 is 5.25 (outside).
  EXPECT_EQ(map(settings, Family::magellan, {5, -5, 5, -5, 5, -5}), (Axes{}));
  EXPECT_EQ(map(settings, Family::magellan, {6, 0, 0, -6, 0, 0}), (Axes{5, 0, 0, -5, 0, 0}));
  EXPECT_EQ(map(settings, Family::magellan, {400, 0, 0, 0, 0, 0})[kHidX], 350);

  settings.dead_zone = 0;
  EXPECT_EQ(map(settings, Family::magellan, {1, 0, 0, 0, 0, 0})[kHidX], 1);
}

TEST(BridgeMapping, DefaultDeadZoneHidesRestingNoise) {
  const BridgeSettings settings = default_bridge_settings();
  // Spaceball +-90 is +-3.9 HID units.
  EXPECT_EQ(map(settings, Family::spaceball, {90, -90, 90, 0, 0, 0}), (Axes{}));
  EXPECT_EQ(map(settings, Family::spaceball, {8000, 0, 0, 0, 0, 0})[kHidX], 350);
}

TEST(BridgeMapping, SensitivityScalesAfterTheDeadZoneAndStillClamps) {
  BridgeSettings settings = plain_settings();
  settings.sensitivity = 0x0200;  // 2.0
  EXPECT_EQ(map(settings, Family::magellan, {200, 0, 0, 0, 0, 0})[kHidX], 350);
  EXPECT_EQ(map(settings, Family::magellan, {96, 0, 0, 0, 0, 0})[kHidX], 168);
  EXPECT_EQ(map(settings, Family::magellan, {400, 0, 0, 0, 0, 0})[kHidX], 350);
  EXPECT_EQ(map(settings, Family::magellan, {-400, 0, 0, 0, 0, 0})[kHidX], -350);

  settings.sensitivity = 0x0080;  // 0.5: 175 / 2 = 87.5 rounds away from zero
  EXPECT_EQ(map(settings, Family::magellan, {200, 0, 0, 0, 0, 0})[kHidX], 88);
  EXPECT_EQ(map(settings, Family::magellan, {-200, 0, 0, 0, 0, 0})[kHidX], -88);

  // The dead zone is a deflection of the cap: sensitivity does not move it.
  settings.sensitivity = 0x1000;
  settings.dead_zone = 4;
  EXPECT_EQ(map(settings, Family::magellan, {5, 0, 0, 0, 0, 0})[kHidX], 0);
  EXPECT_EQ(map(settings, Family::magellan, {6, 0, 0, 0, 0, 0})[kHidX], 80);
}

TEST(BridgeMapping, SwapAndSignApplyInTheHidFrame) {
  BridgeSettings settings = plain_settings();
  // X from HID-frame Y, Y from HID-frame X, Rz negated.
  settings.axis_map = AxisMap{{1, 0, 2, 3, 4, 5}, {1, 1, 1, 1, 1, -1}};
  // tx 8000 is HID-frame X = 350; tz 4000 is HID-frame Y = -175; ry 1600 is Rz = -350.
  EXPECT_EQ(map(settings, Family::spaceball, {8000, 0, 4000, 0, 1600, 0}),
            (Axes{-175, 350, 0, 0, 0, 350}));
}

TEST(BridgeMapping, DominantAxisKeepsOnlyTheLargest) {
  BridgeSettings settings = plain_settings();
  settings.dominant_axis = true;
  // HID X 88, Z 263 (from ty -300), Ry -175 (from rz 200).
  EXPECT_EQ(map(settings, Family::magellan, {100, -300, 0, 0, 0, 200}), (Axes{0, 0, 263, 0, 0, 0}));
  EXPECT_EQ(map(settings, Family::magellan, {100, 0, 0, 0, 0, -400}), (Axes{0, 0, 0, 0, 350, 0}));
  // A tie goes to the lower HID index: X before Rx.
  EXPECT_EQ(map(settings, Family::magellan, {-200, 0, 0, 200, 0, 0}), (Axes{-175, 0, 0, 0, 0, 0}));
  EXPECT_EQ(map(settings, Family::magellan, {}), (Axes{}));

  settings.dominant_axis = false;
  EXPECT_EQ(map(settings, Family::magellan, {100, -300, 0, 0, 0, 200}),
            (Axes{88, 0, 263, 0, -175, 0}));
}

// docs/bridge.md §4.3: serial button k to the k-th of these SpaceMouse Pro usages.
constexpr int kProUsages[15] = {13, 14, 15, 16, 23, 26, 24, 25, 1, 2, 3, 5, 6, 9, 27};

TEST(BridgeMapping, SpaceMouseProMapsEverySerialButtonToItsDocumentedUsage) {
  for (int k = 1; k <= 15; ++k) {
    const uint16_t serial_mask = static_cast<uint16_t>(1u << (k - 1));
    EXPECT_EQ(map_buttons(Personality::spacemouse_pro, Model::sb4000flx, serial_mask),
              1u << (kProUsages[k - 1] - 1))
        << "serial button " << k;
  }
  EXPECT_EQ(map_buttons(Personality::spacemouse_pro, Model::sb4000flx, 0x8000), 0u);
  // All fifteen: exactly the Pro's populated keys (docs/hid-devices.md §2.4).
  EXPECT_EQ(map_buttons(Personality::spacemouse_pro, Model::magellan, 0x7FFF), 0x07C0F137u);
}

TEST(BridgeMapping, GenericMapsSerialButtonKToUsageK) {
  for (int k = 1; k <= 16; ++k) {
    const uint16_t serial_mask = static_cast<uint16_t>(1u << (k - 1));
    EXPECT_EQ(map_buttons(Personality::generic, Model::spaceorb360, serial_mask), serial_mask);
  }
  EXPECT_EQ(map_buttons(Personality::generic, Model::magellan, 0xFFFF), 0xFFFFu);
}

TEST(BridgeMapping, Model3003RightPressGivesOneButton) {
  const uint16_t pick = 1 << 7;    // button 8
  const uint16_t right = 1 << 10;  // button 11
  for (const Model model : {Model::sb3003, Model::sb3003c}) {
    EXPECT_EQ(map_buttons(Personality::generic, model, pick | right), right);
    EXPECT_EQ(map_buttons(Personality::spacemouse_pro, model, pick | right), 1u << (3 - 1));
    // Pick alone still counts, and other buttons are untouched.
    EXPECT_EQ(map_buttons(Personality::generic, model, pick), pick);
    EXPECT_EQ(map_buttons(Personality::generic, model, pick | right | 1), right | 1);
  }
}

TEST(BridgeMapping, Model3003RuleAppliesToNoOtherModel) {
  const uint16_t pick_and_right = (1 << 7) | (1 << 10);
  for (const Model model : {Model::unknown, Model::sb1003, Model::sb2003, Model::sb2003b,
                            Model::sb2003c, Model::sb4000flx, Model::sb5000flxa, Model::magellan,
                            Model::spaceball5000, Model::cadman, Model::spaceorb360}) {
    EXPECT_EQ(map_buttons(Personality::generic, model, pick_and_right), pick_and_right);
    EXPECT_EQ(map_buttons(Personality::spacemouse_pro, model, pick_and_right),
              (1u << (25 - 1)) | (1u << (3 - 1)));
  }
}

TEST(BridgeMapping, ButtonReportBytesForEachPersonality) {
  uint8_t report[kMaxInputReportLength];
  // Serial button 1 is Pro usage 13: bit 12, bit 4 of the second payload byte.
  ASSERT_EQ(map_button_report(Personality::spacemouse_pro, Model::sb2003, 0x0001, report), 7u);
  EXPECT_EQ(Bytes(report, report + 7), (Bytes{0x03, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00}));
  // Serial button 15 is Pro usage 27: bit 26.
  ASSERT_EQ(map_button_report(Personality::spacemouse_pro, Model::sb2003, 0x4000, report), 7u);
  EXPECT_EQ(Bytes(report, report + 7), (Bytes{0x03, 0x00, 0x00, 0x00, 0x04, 0x00, 0x00}));
  // Serial button 12 is generic usage 12.
  ASSERT_EQ(map_button_report(Personality::generic, Model::sb4000flx, 0x0800, report), 3u);
  EXPECT_EQ(Bytes(report, report + 3), (Bytes{0x03, 0x00, 0x08}));
  // The 3003 Right press: one bit in the report.
  ASSERT_EQ(map_button_report(Personality::generic, Model::sb3003, 0x0480, report), 3u);
  EXPECT_EQ(Bytes(report, report + 3), (Bytes{0x03, 0x00, 0x04}));
}

TEST(BridgeMapping, KeepAliveMovesEveryNonZeroAxisByOneWithinRange) {
  Axes axes = {0, 1, -1, 350, -350, 100};
  apply_keep_alive(axes.data());
  EXPECT_EQ(axes, (Axes{0, 2, -2, 349, -349, 101}));
}

}  // namespace
}  // namespace ballmouse
