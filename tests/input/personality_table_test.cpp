// A third personality is one row: a table with a throwaway row next to the bridge's two, read by
// the same descriptor lookup, codec, mapping and host device table code, with no other edit.
#include <gtest/gtest.h>

#include <cstdint>

#include "hid_test_descriptors.h"
#include "host/input/hid_device_table.h"
#include "protocol/bridge_mapping.h"
#include "protocol/hid_descriptor.h"
#include "protocol/personality_profile.h"

namespace ballmouse::input {
namespace {

constexpr Personality kThrowaway = static_cast<Personality>(2);
constexpr std::uint16_t kThrowawayVendor = 0x1209;
constexpr std::uint16_t kThrowawayProduct = 0x0002;
constexpr std::uint32_t kThrowawayUsages = 0x000000FF;  // usages 1..8 in one byte
constexpr std::size_t kThrowawayButtonReportLength = 1 + 1;

// Serial buttons 1 and 2 swap; the others have no usage.
constexpr std::uint8_t kThrowawayUsageOfSerialButton[] = {2, 1};
constexpr FeatureReportRange kThrowawayFeatures[] = {{0x20, 0x21, 3}};

const test::Bytes& throwaway_descriptor() {
  static const test::Bytes bytes = test::DescriptorWriter()
                                       .usage_page(test::kGenericDesktop)
                                       .usage(test::kMultiAxis)
                                       .collection(test::kApplication)
                                       .report_id(kTranslationReportId)
                                       .usage(test::kX)
                                       .usage(test::kX + 1)
                                       .usage(test::kX + 2)
                                       .logical_minimum(-kHidAxisMax)
                                       .logical_maximum(kHidAxisMax)
                                       .report_size(16)
                                       .report_count(3)
                                       .input(test::kDataVariable)
                                       .report_id(kRotationReportId)
                                       .usage(test::kRx)
                                       .usage(test::kRx + 1)
                                       .usage(test::kRx + 2)
                                       .input(test::kDataVariable)
                                       .report_id(kButtonReportId)
                                       .usage_page(test::kButtons)
                                       .usage_minimum(1)
                                       .usage_maximum(8)
                                       .logical_minimum(0)
                                       .logical_maximum(1)
                                       .report_size(1)
                                       .report_count(8)
                                       .input(test::kDataVariable)
                                       .end_collection()
                                       .bytes();
  return bytes;
}

PersonalityProfile throwaway_row() {
  return PersonalityProfile{kThrowaway,
                            "throwaway",
                            "nobody",
                            {{{kThrowawayVendor, kThrowawayProduct}, "throwaway bridge"},
                             {{kThrowawayVendor, kThrowawayProduct}, "throwaway bridge"}},
                            throwaway_descriptor().data(),
                            static_cast<std::uint16_t>(throwaway_descriptor().size()),
                            kThrowawayButtonReportLength,
                            kThrowawayUsages,
                            kThrowawayUsageOfSerialButton,
                            sizeof(kThrowawayUsageOfSerialButton),
                            kThrowawayFeatures,
                            1};
}

class PersonalityTableTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rows_[0] = personality_profile(Personality::spacemouse_pro);
    rows_[1] = personality_profile(Personality::generic);
    rows_[2] = throwaway_row();
  }
  PersonalityTable table() const { return PersonalityTable{rows_, 3}; }
  PersonalityProfile find(Personality personality) const {
    PersonalityProfile profile{};
    EXPECT_TRUE(find_personality(table(), personality, &profile));
    return profile;
  }

  PersonalityProfile rows_[3];
};

TEST_F(PersonalityTableTest, TheBridgesTableHasNoThirdRow) {
  PersonalityProfile profile{};
  EXPECT_FALSE(find_personality(kPersonalityTable, kThrowaway, &profile));
  EXPECT_TRUE(find_personality(table(), kThrowaway, &profile));
  EXPECT_STREQ(profile.name, "throwaway");
}

TEST_F(PersonalityTableTest, CodecWritesAndReadsTheThirdRowsButtonReport) {
  const PersonalityProfile profile = find(kThrowaway);
  std::uint8_t report[kMaxInputReportLength] = {};
  EXPECT_EQ(encode_button_report(profile, 0x00000181, report), kThrowawayButtonReportLength);
  EXPECT_EQ(report[0], kButtonReportId);
  EXPECT_EQ(report[1], 0x81);  // usage 9 is not declared

  std::uint32_t usages = 0;
  ASSERT_TRUE(decode_button_report(profile, report, kThrowawayButtonReportLength, &usages));
  EXPECT_EQ(usages, 0x00000081u);
  EXPECT_FALSE(decode_button_report(profile, report, kThrowawayButtonReportLength - 1, &usages));
}

TEST_F(PersonalityTableTest, MappingUsesTheThirdRowsButtonMap) {
  const PersonalityProfile profile = find(kThrowaway);
  EXPECT_EQ(map_buttons(profile, Model::sb4000flx, 0x0001), 0x00000002u);
  EXPECT_EQ(map_buttons(profile, Model::sb4000flx, 0x0002), 0x00000001u);
  EXPECT_EQ(map_buttons(profile, Model::sb4000flx, 0x0004), 0x00000000u);
  std::uint8_t report[kMaxInputReportLength] = {};
  EXPECT_EQ(map_button_report(profile, Model::sb4000flx, 0x0003, report),
            kThrowawayButtonReportLength);
  EXPECT_EQ(report[1], 0x03);
}

TEST_F(PersonalityTableTest, FeatureReportsAreTheThirdRowsPlusTheSettings) {
  const PersonalityProfile profile = find(kThrowaway);
  EXPECT_EQ(feature_report_length(profile, 0x20), 3u);
  EXPECT_EQ(feature_report_length(profile, 0x21), 3u);
  EXPECT_EQ(feature_report_length(profile, 0x22), 0u);
  EXPECT_EQ(feature_report_length(profile, 0x05), 0u);  // spacemouse-pro's, not this row's
  EXPECT_EQ(feature_report_length(profile, kSettingsReportId), kBridgeSettingsLength);
}

TEST_F(PersonalityTableTest, DeviceTableKnowsTheThirdRowsUsbIdAsABridge) {
  EXPECT_TRUE(is_bridge_usb_id(table(), kThrowawayVendor, kThrowawayProduct));
  EXPECT_FALSE(is_bridge_usb_id(kPersonalityTable, kThrowawayVendor, kThrowawayProduct));
  EXPECT_TRUE(is_bridge_usb_id(table(), 0x046D, 0xC62B));
  EXPECT_FALSE(is_bridge_usb_id(table(), 0x046D, 0xC626));
}

TEST_F(PersonalityTableTest, DeviceTableParsesTheThirdRowsDescriptorByItsUsbId) {
  const HidLayout layout = bridge_layout(table(), kThrowawayVendor, kThrowawayProduct);
  EXPECT_EQ(layout.origin, HidLayoutOrigin::table);
  ASSERT_EQ(layout.button_fields.size(), 1u);
  EXPECT_EQ(layout.button_fields[0].count, 8u);

  // The other two rows keep their descriptors in the same table.
  EXPECT_EQ(bridge_layout(table(), 0x1209, 0x0001).button_fields[0].count, 16u);
  const HidLayout pro = bridge_layout(table(), 0x256F, 0xC631);
  EXPECT_EQ(pro.button_fields.size(),
            bridge_layout(kPersonalityTable, 0x256F, 0xC631).button_fields.size());
}

}  // namespace
}  // namespace ballmouse::input
