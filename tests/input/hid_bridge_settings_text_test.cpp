// `ballmouse bridge get` and `set KEY VALUE` text for the settings record.
#include "host/input/hid_bridge_settings_text.h"

#include <gtest/gtest.h>

namespace ballmouse::input {
namespace {

using Items = std::vector<std::pair<std::string, std::string>>;

BridgeSettings with(std::string_view key, std::string_view value) {
  BridgeSettings settings = default_bridge_settings();
  std::string error;
  EXPECT_TRUE(set_bridge_setting(settings, key, value, error)) << error;
  return settings;
}

TEST(HidBridgeSettingsText, DefaultsReadAsDocumented) {
  EXPECT_EQ(format_bridge_settings(default_bridge_settings()),
            (Items{{"personality", "spacemouse-pro"},
                   {"pro-usb-id", "256f:c631"},
                   {"axes", "x,y,z,rx,ry,rz"},
                   {"sensitivity", "1"},
                   {"dead-zone", "4"},
                   {"dominant-axis", "off"},
                   {"report-period", "8"},
                   {"keep-alive", "on"}}));
  EXPECT_EQ(bridge_setting_keys().size(), 8u);
}

TEST(HidBridgeSettingsText, EveryKeyTakesItsValues) {
  EXPECT_EQ(with("personality", "generic").personality, Personality::generic);
  EXPECT_EQ(with("pro-usb-id", "046d:c62b").pro_usb_id, ProUsbId::pro_wired_046d_c62b);
  EXPECT_EQ(with("sensitivity", "1.5").sensitivity, 0x0180);
  EXPECT_EQ(with("sensitivity", "0.0625").sensitivity, 0x0010);
  EXPECT_EQ(with("sensitivity", "16").sensitivity, 0x1000);
  EXPECT_EQ(with("dead-zone", "0").dead_zone, 0);
  EXPECT_EQ(with("dead-zone", "100").dead_zone, 100);
  EXPECT_TRUE(with("dominant-axis", "on").dominant_axis);
  EXPECT_EQ(with("report-period", "64").report_period_ms, 64);
  EXPECT_FALSE(with("keep-alive", "off").keep_alive);

  const BridgeSettings swapped = with("axes", "-y,x,z,rx,-rz,ry");
  EXPECT_EQ(swapped.axis_map.source[0], 1);
  EXPECT_EQ(swapped.axis_map.sign[0], -1);
  EXPECT_EQ(swapped.axis_map.source[1], 0);
  EXPECT_EQ(swapped.axis_map.source[4], 5);
  EXPECT_EQ(swapped.axis_map.sign[4], -1);
  EXPECT_EQ(format_bridge_settings(swapped)[2].second, "-y,x,z,rx,-rz,ry");
  EXPECT_EQ(format_bridge_settings(with("sensitivity", "0.0625"))[3].second, "0.0625");
}

TEST(HidBridgeSettingsText, BadValuesAndKeysAreRejectedAndChangeNothing) {
  const std::pair<std::string_view, std::string_view> bad[] = {
      {"personality", "mouse"},     {"pro-usb-id", "256f:c62e"}, {"axes", "x,y,z"},
      {"axes", "x,y,z,rx,ry,rz,x"}, {"axes", "x,y,z,rx,ry,w"},   {"sensitivity", "17"},
      {"sensitivity", "0.01"},      {"sensitivity", "fast"},     {"dead-zone", "101"},
      {"dead-zone", "-1"},          {"dead-zone", "4mm"},        {"dominant-axis", "yes"},
      {"report-period", "3"},       {"report-period", "65"},     {"keep-alive", ""},
  };
  for (const auto& [key, value] : bad) {
    BridgeSettings settings = default_bridge_settings();
    std::string error;
    EXPECT_FALSE(set_bridge_setting(settings, key, value, error)) << key << " " << value;
    EXPECT_NE(error.find(std::string(key)), std::string::npos) << error;
    EXPECT_EQ(format_bridge_settings(settings), format_bridge_settings(default_bridge_settings()));
  }
  BridgeSettings settings = default_bridge_settings();
  std::string error;
  EXPECT_FALSE(set_bridge_setting(settings, "colour", "red", error));
  EXPECT_EQ(error, "unknown setting \"colour\"");
}

}  // namespace
}  // namespace ballmouse::input
