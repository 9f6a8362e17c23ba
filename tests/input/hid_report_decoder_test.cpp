// Report decoding (docs/hid-devices.md §6.4): split halves, the canonical frame per VID:PID (2.8),
// the button union with padding, vendor data and key arrays, and the reports that must change
// nothing.
#include "host/input/hid_report_decoder.h"

#include <gtest/gtest.h>

#include <array>

#include "host/input/hid_device_table.h"
#include "input/hid_test_descriptors.h"

namespace ballmouse::input {
namespace {

using test::Bytes;
using Axes = std::array<std::int16_t, kAxisCount>;

HidLayout layout_of(const Bytes& bytes) {
  HidDescriptor descriptor;
  HidParseError error;
  EXPECT_TRUE(parse_hid_descriptor(bytes, descriptor, error)) << error.to_string();
  return find_hid_layout(descriptor);
}

HidReportDecoder decoder_for(const Bytes& descriptor, std::uint16_t vendor_id,
                             std::uint16_t product_id) {
  return HidReportDecoder(layout_of(descriptor), hid_frame_map(vendor_id, product_id));
}

// Report `id` with int16 values, little-endian (docs/hid-devices.md conventions).
Bytes axis_report(std::uint8_t id, std::initializer_list<std::int16_t> values) {
  Bytes report{id};
  for (const std::int16_t value : values) {
    report.push_back(static_cast<std::uint8_t>(value & 0xFF));
    report.push_back(static_cast<std::uint8_t>((value >> 8) & 0xFF));
  }
  return report;
}

TEST(HidReportDecoder, ReadsLittleEndianSignedAxes) {
  HidReportDecoder decoder = decoder_for(test::space_mouse_wireless_descriptor(), 0x1234, 0x5678);
  // X = 350, Y = -350, Z = -1, Rx = 0x0102, Ry = 0, Rz = -32768 (past the declared range, kept).
  const Bytes report = {0x01, 0x5E, 0x01, 0xA2, 0xFE, 0xFF, 0xFF,
                        0x02, 0x01, 0x00, 0x00, 0x00, 0x80};
  ASSERT_TRUE(decoder.decode(report).motion);
  EXPECT_EQ(decoder.axes(), (Axes{350, -350, -1, 258, 0, -32768}));
}

TEST(HidReportDecoder, SplitLayoutWaitsForBothHalvesThenReportsEveryAxisReport) {
  HidReportDecoder decoder = decoder_for(test::space_navigator_descriptor(), 0x046D, 0xC626);
  EXPECT_FALSE(decoder.decode(axis_report(1, {100, 200, 300})).motion);
  EXPECT_FALSE(decoder.decode(axis_report(1, {101, 201, 301})).motion);
  ASSERT_TRUE(decoder.decode(axis_report(2, {10, 20, 30})).motion);
  // docs/hid-devices.md §2.8: tx = X, ty = -Z, tz = -Y, rx = Rx, ry = -Rz, rz = -Ry.
  EXPECT_EQ(decoder.axes(), (Axes{101, -301, -201, 10, -30, -20}));
  ASSERT_TRUE(decoder.decode(axis_report(1, {0, 0, 0})).motion);
  EXPECT_EQ(decoder.axes(), (Axes{0, 0, 0, 10, -30, -20}));
  // The three zero rounds at the end of a movement: every report is an event
  // (docs/hid-devices.md §6.5).
  ASSERT_TRUE(decoder.decode(axis_report(2, {0, 0, 0})).motion);
  EXPECT_TRUE(decoder.decode(axis_report(1, {0, 0, 0})).motion);
  EXPECT_TRUE(decoder.decode(axis_report(2, {0, 0, 0})).motion);
  EXPECT_EQ(decoder.axes(), (Axes{}));
}

TEST(HidReportDecoder, FrameRuleFollowsTheVendorAndProduct) {
  struct Case {
    std::uint16_t vendor_id;
    std::uint16_t product_id;
    bool rule;
  };
  const Case cases[] = {
      {0x046D, 0xC626, true},  {0x046D, 0xC62B, true},  {0x256F, 0xC631, true},
      {0x256F, 0xC652, true},  {0x1209, 0x0001, true},  {0x046D, 0xC603, false},
      {0x046D, 0xC606, false}, {0x046D, 0xC640, false}, {0x1234, 0x5678, false},
  };
  for (const Case& c : cases) {
    HidReportDecoder decoder =
        decoder_for(test::space_mouse_wireless_descriptor(), c.vendor_id, c.product_id);
    ASSERT_TRUE(decoder.decode(axis_report(1, {1, 2, 3, 4, 5, 6})).motion);
    const Axes expected = c.rule ? Axes{1, -3, -2, 4, -6, -5} : Axes{1, 2, 3, 4, 5, 6};
    EXPECT_EQ(decoder.axes(), expected) << std::hex << c.vendor_id << ":" << c.product_id;
  }
}

TEST(HidReportDecoder, ButtonsChangeOnlyWhenTheMaskDoesAndPaddingIsIgnored) {
  HidReportDecoder decoder = decoder_for(test::space_navigator_descriptor(), 0x046D, 0xC626);
  EXPECT_TRUE(decoder.decode(Bytes{0x03, 0x01, 0x00}).buttons);
  EXPECT_EQ(decoder.buttons().low_mask(), 0x1u);
  EXPECT_FALSE(decoder.decode(Bytes{0x03, 0x01, 0x00}).buttons);
  EXPECT_TRUE(decoder.decode(Bytes{0x03, 0x03, 0x00}).buttons);
  EXPECT_EQ(decoder.buttons().low_mask(), 0x3u);
  // Bits 2-15 are constant padding.
  EXPECT_TRUE(decoder.decode(Bytes{0x03, 0xFD, 0xFF}).buttons);
  EXPECT_EQ(decoder.buttons().low_mask(), 0x1u);
  EXPECT_FALSE(decoder.decode(Bytes{0x03, 0x01, 0x00}).motion);
}

TEST(HidReportDecoder, SpaceMouseProKeepsOnlyItsKeysAndIgnoresVendorReport16) {
  HidReportDecoder decoder = decoder_for(test::space_mouse_pro_descriptor(), 0x046D, 0xC62B);
  ASSERT_TRUE(decoder.decode(Bytes{0x03, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}).buttons);
  EXPECT_EQ(decoder.buttons().low_mask(), 0x07C0F137u);
  // Bit 22 alone is Button usage 23 (Esc).
  ASSERT_TRUE(decoder.decode(Bytes{0x03, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00}).buttons);
  EXPECT_EQ(decoder.buttons().low_mask(), 1u << 22);
  const HidReportDecoder::Update vendor = decoder.decode(Bytes{0x16, 0xFF, 0xFF, 0xFF, 0xFF});
  EXPECT_FALSE(vendor.buttons);
  EXPECT_FALSE(vendor.motion);
  EXPECT_EQ(decoder.buttons().low_mask(), 1u << 22);
}

TEST(HidReportDecoder, WirelessBatteryReportGivesNothing) {
  HidReportDecoder decoder = decoder_for(test::space_mouse_wireless_descriptor(), 0x256F, 0xC62E);
  const HidReportDecoder::Update battery = decoder.decode(Bytes{0x17, 0x64, 0x01});
  EXPECT_FALSE(battery.motion);
  EXPECT_FALSE(battery.buttons);
  EXPECT_EQ(decoder.buttons().count(), 0);
}

TEST(HidReportDecoder, EnterpriseKeyNumbersJoinTheBitmapInOneMask) {
  HidReportDecoder decoder = decoder_for(test::space_mouse_enterprise_descriptor(), 0x256F, 0xC633);
  ASSERT_TRUE(decoder.decode(Bytes{0x03, 0x01, 0x00, 0x00, 0x00}).buttons);
  // Key numbers 36 and 175 (spacenavd's evdev codes 291 and 430: 256 + usage - 1), 0 = none.
  const Bytes keys = {0x1C, 36, 0, 175, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  ASSERT_TRUE(decoder.decode(keys).buttons);
  EXPECT_TRUE(decoder.buttons().test(1));
  EXPECT_TRUE(decoder.buttons().test(36));
  EXPECT_TRUE(decoder.buttons().test(175));
  EXPECT_EQ(decoder.buttons().count(), 3);
  EXPECT_EQ(button_mask_decimal(decoder.buttons()),
            "23945242826029513411849172299223580994042833143857153");  // 1 + 2^35 + 2^174
  EXPECT_EQ(decoder.buttons().low_mask(), 0x1u);
  // Long presses (0x1D) are on the vendor page: no buttons.
  EXPECT_FALSE(decoder.decode(Bytes{0x1D, 36, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}).buttons);
  ASSERT_TRUE(decoder.decode(Bytes{0x1C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}).buttons);
  EXPECT_EQ(button_mask_decimal(decoder.buttons()), "1");
}

TEST(HidReportDecoder, ShortAndUnknownReportsChangeNothingButPaddedOnesCount) {
  HidReportDecoder decoder = decoder_for(test::space_mouse_wireless_descriptor(), 0x256F, 0xC62E);
  const Bytes whole = axis_report(1, {1, 2, 3, 4, 5, 6});
  EXPECT_FALSE(decoder.decode(Bytes(whole.begin(), whole.end() - 1)).motion);
  EXPECT_FALSE(decoder.decode(Bytes{0x09, 0x01, 0x02}).motion);
  EXPECT_FALSE(decoder.decode(Bytes{}).motion);
  EXPECT_FALSE(decoder.decode(Bytes{0x03}).buttons);
  EXPECT_EQ(decoder.axes(), (Axes{}));
  Bytes padded = whole;
  padded.resize(64, 0xEE);  // Windows pads to the longest input report
  ASSERT_TRUE(decoder.decode(padded).motion);
  EXPECT_EQ(decoder.axes(), (Axes{1, -3, -2, 4, -6, -5}));
}

TEST(HidReportDecoder, UnsignedAndNarrowFieldsWithoutReportIds) {
  // A joystick-like device: X and Y 8-bit 0..255, Z signed 8-bit, no report IDs.
  test::DescriptorWriter writer;
  writer.usage_page(0x01).usage(0x04).collection(test::kApplication);
  writer.usage(0x30).usage(0x31).logical_minimum(0).logical_maximum(255).report_size(8);
  writer.report_count(2).input(test::kDataVariable);
  writer.usage(0x32).logical_minimum(-127).logical_maximum(127).report_count(1);
  writer.input(test::kDataVariable).end_collection();
  HidReportDecoder decoder(layout_of(writer.bytes()), kIdentityAxisMap);
  ASSERT_TRUE(decoder.decode(Bytes{200, 17, 0xC8}).motion);
  EXPECT_EQ(decoder.axes(), (Axes{200, 17, -56, 0, 0, 0}));
}

TEST(HidReportDecoder, AGuessedLayoutBecomesCombinedWhenReport1BringsTwelveBytes) {
  HidReportDecoder decoder(fallback_layout(0x1234, 0x5678, false), kIdentityAxisMap);
  ASSERT_TRUE(decoder.decode(axis_report(1, {1, 2, 3, 4, 5, 6})).motion);
  EXPECT_EQ(decoder.axes(), (Axes{1, 2, 3, 4, 5, 6}));
  EXPECT_FALSE(decoder.layout().is_split());
}

TEST(HidReportDecoder, AGuessedLayoutStaysSplitWhenReport2Arrives) {
  HidReportDecoder decoder(fallback_layout(0x1234, 0x5678, false), kIdentityAxisMap);
  EXPECT_FALSE(decoder.decode(axis_report(1, {1, 2, 3})).motion);
  ASSERT_TRUE(decoder.decode(axis_report(2, {4, 5, 6})).motion);
  EXPECT_EQ(decoder.axes(), (Axes{1, 2, 3, 4, 5, 6}));
  // Once split, a long report 1 is a padded read, not a combined one.
  ASSERT_TRUE(decoder.decode(axis_report(1, {7, 8, 9, 10, 11, 12})).motion);
  EXPECT_EQ(decoder.axes(), (Axes{7, 8, 9, 4, 5, 6}));
  // A 2-byte button report (docs/hid-devices.md §6.2).
  ASSERT_TRUE(decoder.decode(Bytes{0x03, 0x00, 0x80}).buttons);
  EXPECT_EQ(decoder.buttons().low_mask(), 1u << 15);
}

TEST(HidReportDecoder, ButtonMaskDecimalCoversTheWholeSet) {
  ButtonSet buttons;
  EXPECT_EQ(button_mask_decimal(buttons), "0");
  buttons.set(1);
  buttons.set(32);
  EXPECT_EQ(button_mask_decimal(buttons), "2147483649");
  buttons = ButtonSet().set(256);
  EXPECT_EQ(button_mask_decimal(buttons),
            "57896044618658097711785492504343953926634992332820282019728792003956564819968");
}

}  // namespace
}  // namespace ballmouse::input
