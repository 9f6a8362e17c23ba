// Byte-exact checks of the bridge's HID reports (docs/hid-devices.md conventions,
// docs/bridge.md §2): report ID first, signed 16-bit little-endian axes, bit n - 1 of report 3 =
// Button usage n.
#include "protocol/hid_reports.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace ballmouse {
namespace {

using Bytes = std::vector<uint8_t>;

Bytes first(const uint8_t* bytes, size_t length) {
  return Bytes(bytes, bytes + length);
}

TEST(HidReports, LengthsMatchTheDocumentedLayouts) {
  EXPECT_EQ(kAxisReportLength, 7u);
  EXPECT_EQ(button_report_length(Personality::spacemouse_pro), 7u);
  EXPECT_EQ(button_report_length(Personality::generic), 3u);
  EXPECT_EQ(kLedReportLength, 2u);
  EXPECT_EQ(kMaxInputReportLength, 7u);
}

TEST(HidReports, TranslationReportCarriesXYZLittleEndian) {
  const int16_t axes[kAxisCount] = {350, -350, -1, 11, 22, 33};
  uint8_t report[kAxisReportLength];
  encode_translation_report(axes, report);
  EXPECT_EQ(first(report, sizeof report), (Bytes{0x01, 0x5E, 0x01, 0xA2, 0xFE, 0xFF, 0xFF}));
}

TEST(HidReports, RotationReportCarriesRxRyRz) {
  const int16_t axes[kAxisCount] = {11, 22, 33, 0x0102, -2, 0};
  uint8_t report[kAxisReportLength];
  encode_rotation_report(axes, report);
  EXPECT_EQ(first(report, sizeof report), (Bytes{0x02, 0x02, 0x01, 0xFE, 0xFF, 0x00, 0x00}));
}

TEST(HidReports, AxisReportsDecodeIntoTheirOwnHalfOnly) {
  int16_t axes[kAxisCount] = {7, 7, 7, 7, 7, 7};
  const uint8_t translation[] = {0x01, 0x00, 0x80, 0xFF, 0x7F, 0x5E, 0x01};
  ASSERT_TRUE(decode_axis_report(translation, sizeof translation, axes));
  EXPECT_EQ(axes[kHidX], -32768);
  EXPECT_EQ(axes[kHidY], 32767);
  EXPECT_EQ(axes[kHidZ], 350);
  EXPECT_EQ(axes[kHidRx], 7);
  EXPECT_EQ(axes[kHidRz], 7);

  const uint8_t rotation[] = {0x02, 0xA2, 0xFE, 0x01, 0x00, 0x00, 0x00};
  ASSERT_TRUE(decode_axis_report(rotation, sizeof rotation, axes));
  EXPECT_EQ(axes[kHidRx], -350);
  EXPECT_EQ(axes[kHidRy], 1);
  EXPECT_EQ(axes[kHidRz], 0);
  EXPECT_EQ(axes[kHidX], -32768);
}

TEST(HidReports, AxisDecodeAcceptsAPaddedReadButNotAShortOneOrAnotherId) {
  int16_t axes[kAxisCount] = {};
  // Windows pads reads to the longest input report (docs/hid-devices.md §6.4).
  const uint8_t padded[] = {0x01, 0x05, 0x00, 0x06, 0x00, 0x07, 0x00, 0xAA, 0xBB};
  ASSERT_TRUE(decode_axis_report(padded, sizeof padded, axes));
  EXPECT_EQ(axes[kHidX], 5);
  EXPECT_EQ(axes[kHidZ], 7);

  int16_t untouched[kAxisCount] = {1, 2, 3, 4, 5, 6};
  const uint8_t short_report[] = {0x01, 0x05, 0x00, 0x06, 0x00, 0x07};
  EXPECT_FALSE(decode_axis_report(short_report, sizeof short_report, untouched));
  const uint8_t buttons[] = {0x03, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_FALSE(decode_axis_report(buttons, sizeof buttons, untouched));
  EXPECT_EQ(untouched[0], 1);
  EXPECT_EQ(untouched[3], 4);
}

TEST(HidReports, AxisValuesRoundTrip) {
  const int16_t values[] = {-32768, -350, -1, 0, 1, 255, 256, 350, 32767};
  for (const int16_t value : values) {
    const int16_t axes[kAxisCount] = {value, value, value, value, value, value};
    uint8_t report[kAxisReportLength];
    int16_t decoded[kAxisCount] = {};
    encode_translation_report(axes, report);
    ASSERT_TRUE(decode_axis_report(report, sizeof report, decoded));
    encode_rotation_report(axes, report);
    ASSERT_TRUE(decode_axis_report(report, sizeof report, decoded));
    for (const int16_t decoded_value : decoded)
      EXPECT_EQ(decoded_value, value);
  }
}

TEST(HidReports, SpaceMouseProButtonReportIsFortyEightBits) {
  uint8_t report[kMaxInputReportLength];
  // All fifteen Pro keys: the populated mask 0x07C0F137 of docs/hid-devices.md §2.4.
  ASSERT_EQ(encode_button_report(Personality::spacemouse_pro, 0x07C0F137, report), 7u);
  EXPECT_EQ(first(report, 7), (Bytes{0x03, 0x37, 0xF1, 0xC0, 0x07, 0x00, 0x00}));

  // Button usage 9 is bit 8: the first bit of the second payload byte.
  ASSERT_EQ(encode_button_report(Personality::spacemouse_pro, 1u << 8, report), 7u);
  EXPECT_EQ(first(report, 7), (Bytes{0x03, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00}));
}

TEST(HidReports, SpaceMouseProReportLeavesUndeclaredUsagesInThePaddingAtZero) {
  uint8_t report[kMaxInputReportLength];
  // Usages 4, 7, 8, 10-12, 17-22 and 28-32 are padding in the Pro layout.
  const uint32_t undeclared = ~uint32_t{0x07C0F137};
  ASSERT_EQ(encode_button_report(Personality::spacemouse_pro, undeclared, report), 7u);
  EXPECT_EQ(first(report, 7), (Bytes{0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}));
}

TEST(HidReports, GenericButtonReportIsSixteenBits) {
  uint8_t report[kMaxInputReportLength];
  ASSERT_EQ(encode_button_report(Personality::generic, 0x8001, report), 3u);
  EXPECT_EQ(first(report, 3), (Bytes{0x03, 0x01, 0x80}));
  // Usage 17 and up would be BTN_LEFT on Linux (docs/hid-devices.md §1.1): never sent.
  ASSERT_EQ(encode_button_report(Personality::generic, 0x00010000, report), 3u);
  EXPECT_EQ(first(report, 3), (Bytes{0x03, 0x00, 0x00}));
}

TEST(HidReports, ButtonReportsDecodeToDeclaredUsagesOnly) {
  uint32_t usages = 0;
  const uint8_t pro[] = {0x03, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  ASSERT_TRUE(decode_button_report(Personality::spacemouse_pro, pro, sizeof pro, &usages));
  EXPECT_EQ(usages, 0x07C0F137u);

  const uint8_t pro_menu_and_rotate_lock[] = {0x03, 0x01, 0x00, 0x00, 0x04, 0x00, 0x00};
  ASSERT_TRUE(decode_button_report(Personality::spacemouse_pro, pro_menu_and_rotate_lock,
                                   sizeof pro_menu_and_rotate_lock, &usages));
  EXPECT_EQ(usages, (1u << 0) | (1u << 26));

  const uint8_t generic[] = {0x03, 0x34, 0x12};
  ASSERT_TRUE(decode_button_report(Personality::generic, generic, sizeof generic, &usages));
  EXPECT_EQ(usages, 0x1234u);
}

TEST(HidReports, ButtonDecodeRejectsShortReportsAndOtherIds) {
  uint32_t usages = 0xDEAD;
  const uint8_t generic[] = {0x03, 0x01, 0x00};
  // Three bytes are a whole generic report but a short Pro one.
  EXPECT_FALSE(decode_button_report(Personality::spacemouse_pro, generic, sizeof generic, &usages));
  const uint8_t led[] = {0x04, 0x01, 0x00};
  EXPECT_FALSE(decode_button_report(Personality::generic, led, sizeof led, &usages));
  EXPECT_EQ(usages, 0xDEADu);
}

TEST(HidReports, LedReportIsOneBitAfterReportIdFour) {
  uint8_t report[kLedReportLength];
  encode_led_report(true, report);
  EXPECT_EQ(first(report, 2), (Bytes{0x04, 0x01}));
  encode_led_report(false, report);
  EXPECT_EQ(first(report, 2), (Bytes{0x04, 0x00}));

  bool led = false;
  const uint8_t on_with_padding_set[] = {0x04, 0xFF};
  ASSERT_TRUE(decode_led_report(on_with_padding_set, sizeof on_with_padding_set, &led));
  EXPECT_TRUE(led);
  const uint8_t off_with_padding_set[] = {0x04, 0xFE};
  ASSERT_TRUE(decode_led_report(off_with_padding_set, sizeof off_with_padding_set, &led));
  EXPECT_FALSE(led);

  led = true;
  const uint8_t wrong_id[] = {0x05, 0x00};
  EXPECT_FALSE(decode_led_report(wrong_id, sizeof wrong_id, &led));
  const uint8_t id_only[] = {0x04};
  EXPECT_FALSE(decode_led_report(id_only, sizeof id_only, &led));
  EXPECT_TRUE(led);
}

}  // namespace
}  // namespace ballmouse
