// The report descriptor parser (docs/hid-devices.md §6.3): item state, bit offsets per (report
// type, report ID), usages, signedness, and every malformed case, each with what and where.
#include "host/input/hid_descriptor_parser.h"

#include <gtest/gtest.h>

#include <string>

#include "input/hid_test_descriptors.h"
#include "protocol/bridge_settings.h"
#include "protocol/hid_reports.h"

namespace ballmouse::input {
namespace {

using test::Bytes;
using test::DescriptorWriter;

HidDescriptor parse_ok(const Bytes& bytes) {
  HidDescriptor descriptor;
  HidParseError error;
  EXPECT_TRUE(parse_hid_descriptor(bytes, descriptor, error)) << error.to_string();
  return descriptor;
}

HidParseError parse_error(const Bytes& bytes) {
  HidDescriptor descriptor;
  HidParseError error;
  EXPECT_FALSE(parse_hid_descriptor(bytes, descriptor, error));
  return error;
}

const HidReport& report(const HidDescriptor& descriptor, HidReportType type, std::uint8_t id) {
  const HidReport* found = descriptor.find_report(type, id);
  EXPECT_NE(found, nullptr) << report_type_name(type) << " report " << int{id};
  static const HidReport kMissing{};
  return found != nullptr ? *found : kMissing;
}

TEST(HidDescriptorParser, SpaceNavigatorReportsHaveTheDocumentedLengths) {
  const HidDescriptor descriptor = parse_ok(test::space_navigator_descriptor());
  EXPECT_TRUE(descriptor.uses_report_ids);
  ASSERT_EQ(descriptor.applications.size(), 1u);
  EXPECT_EQ(descriptor.applications[0], hid_usage(0x01, 0x08));
  // docs/hid-devices.md §2.2 and §2.4: 6, 6 and 2 payload bytes in, 1 out; features as in 2.5.
  EXPECT_EQ(report(descriptor, HidReportType::input, 1).payload_bytes(), 6u);
  EXPECT_EQ(report(descriptor, HidReportType::input, 2).payload_bytes(), 6u);
  EXPECT_EQ(report(descriptor, HidReportType::input, 3).payload_bytes(), 2u);
  EXPECT_EQ(report(descriptor, HidReportType::output, 4).payload_bytes(), 1u);
  EXPECT_EQ(report(descriptor, HidReportType::feature, 8).payload_bytes(), 7u);
  EXPECT_EQ(report(descriptor, HidReportType::feature, 0x13).payload_bytes(), 1u);
  EXPECT_EQ(descriptor.find_report(HidReportType::input, 4), nullptr);
}

TEST(HidDescriptorParser, AxisFieldsCarryTheirUsagesRangeAndFlags) {
  const HidDescriptor descriptor = parse_ok(test::space_navigator_descriptor());
  const HidField& translation = descriptor.fields[0];
  EXPECT_EQ(translation.type, HidReportType::input);
  EXPECT_EQ(translation.report_id, 1);
  EXPECT_EQ(translation.bit_offset, 0u);
  EXPECT_EQ(translation.bit_size, 16u);
  EXPECT_EQ(translation.count, 3u);
  EXPECT_TRUE(translation.is_variable());
  EXPECT_TRUE(translation.is_relative());
  EXPECT_FALSE(translation.is_constant());
  EXPECT_EQ(translation.logical_minimum, -350);
  EXPECT_EQ(translation.logical_maximum, 350);
  EXPECT_EQ(translation.physical_minimum, -1400);
  EXPECT_EQ(translation.physical_maximum, 1400);
  EXPECT_EQ(translation.unit_exponent, -4);
  EXPECT_EQ(translation.unit, 0x11u);
  EXPECT_EQ(translation.variable_usage(0), hid_usage(0x01, 0x30));
  EXPECT_EQ(translation.variable_usage(2), hid_usage(0x01, 0x32));
  EXPECT_EQ(translation.application, hid_usage(0x01, 0x08));

  const HidField& rotation = descriptor.fields[1];
  EXPECT_EQ(rotation.report_id, 2);
  EXPECT_EQ(rotation.bit_offset, 0u);  // its own report starts again at bit 0
  EXPECT_EQ(rotation.variable_usage(0), hid_usage(0x01, 0x33));
}

TEST(HidDescriptorParser, BitOffsetsRunPerReportTypeAndId) {
  DescriptorWriter writer;
  writer.usage_page(0x01).usage(0x08).collection(test::kApplication);
  writer.report_id(1).report_size(8).report_count(2).usage(0x30).input(test::kDataVariable);
  writer.report_id(2).report_count(1).usage(0x31).input(test::kDataVariable);
  writer.report_id(1).report_size(4).report_count(1).usage(0x32).input(test::kDataVariable);
  writer.report_id(1).report_size(8).usage(0x33).feature(test::kDataVariable);
  writer.report_id(1).usage(0x34).output(test::kDataVariable);
  writer.end_collection();
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  ASSERT_EQ(descriptor.fields.size(), 5u);
  EXPECT_EQ(descriptor.fields[0].bit_offset, 0u);
  EXPECT_EQ(descriptor.fields[1].bit_offset, 0u);   // report 2
  EXPECT_EQ(descriptor.fields[2].bit_offset, 16u);  // report 1 continues after its 2 bytes
  EXPECT_EQ(descriptor.fields[3].bit_offset, 0u);   // feature 1 is another report
  EXPECT_EQ(descriptor.fields[4].bit_offset, 0u);   // and so is output 1
  EXPECT_EQ(report(descriptor, HidReportType::input, 1).bit_length, 20u);
  EXPECT_EQ(report(descriptor, HidReportType::input, 1).payload_bytes(), 3u);
}

TEST(HidDescriptorParser, PushAndPopSaveAndRestoreTheGlobalState) {
  DescriptorWriter writer;
  writer.usage_page(0x01).report_id(1).logical_minimum(-350).logical_maximum(350).report_size(16);
  writer.report_count(1).push();
  writer.usage_page(0x09).report_id(3).logical_minimum(0).logical_maximum(1).report_size(1);
  writer.usage(1).input(test::kDataVariable);
  writer.pop().usage(0x30).input(test::kDataVariable);
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  ASSERT_EQ(descriptor.fields.size(), 2u);
  EXPECT_EQ(descriptor.fields[0].report_id, 3);
  EXPECT_EQ(descriptor.fields[0].usages[0].first, hid_usage(0x09, 1));
  const HidField& restored = descriptor.fields[1];
  EXPECT_EQ(restored.report_id, 1);
  EXPECT_EQ(restored.bit_size, 16u);
  EXPECT_EQ(restored.logical_minimum, -350);
  EXPECT_EQ(restored.usages[0].first, hid_usage(0x01, 0x30));
}

TEST(HidDescriptorParser, LocalUsagesEndWithEachMainItem) {
  DescriptorWriter writer;
  writer.usage_page(0x01).report_size(8).report_count(1).usage(0x30).input(test::kDataVariable);
  writer.input(test::kDataVariable);
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  ASSERT_EQ(descriptor.fields.size(), 2u);
  EXPECT_EQ(descriptor.fields[0].usages.size(), 1u);
  EXPECT_TRUE(descriptor.fields[1].usages.empty());
  EXPECT_EQ(descriptor.fields[1].bit_offset, 8u);
}

TEST(HidDescriptorParser, ShortUsagesTakeThePageInForceAtTheMainItem) {
  DescriptorWriter writer;
  writer.usage_page(0x01).usage(0x05).usage_page(0x09).report_size(1).report_count(2);
  writer.extended_usage(0x01, 0x30).input(test::kDataVariable);
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  ASSERT_EQ(descriptor.fields.size(), 1u);
  // The 1-byte usage was written under page 1 but the main item sees page 9; the 4-byte one
  // keeps its own page.
  EXPECT_EQ(descriptor.fields[0].variable_usage(0), hid_usage(0x09, 0x05));
  EXPECT_EQ(descriptor.fields[0].variable_usage(1), hid_usage(0x01, 0x30));
}

TEST(HidDescriptorParser, UsageRangesExpandAndTheLastUsageRepeats) {
  DescriptorWriter writer;
  writer.usage_page(0x09).usage_minimum(3).usage_maximum(5).usage(9).report_size(1).report_count(6);
  writer.input(test::kDataVariable);
  const HidField field = parse_ok(writer.bytes()).fields.at(0);
  EXPECT_EQ(field.variable_usage(0), hid_usage(0x09, 3));
  EXPECT_EQ(field.variable_usage(2), hid_usage(0x09, 5));
  EXPECT_EQ(field.variable_usage(3), hid_usage(0x09, 9));
  EXPECT_EQ(field.variable_usage(5), hid_usage(0x09, 9));
  EXPECT_EQ(field.usage_at(3), hid_usage(0x09, 9));
  EXPECT_EQ(field.usage_at(4), std::nullopt);
}

TEST(HidDescriptorParser, NegativeMinimumMeansSignedAndAShortMaximumCanBeUnsigned) {
  DescriptorWriter writer;
  writer.report_size(8).report_count(1);
  writer.raw({0x15, 0x00, 0x25, 0xFF}).input(test::kDataVariable);  // 0..255 in one byte each
  writer.raw({0x15, 0xFF, 0x25, 0x01}).input(test::kDataVariable);  // -1..1
  writer.raw({0x15, 0x81, 0x25, 0x7F}).input(test::kDataVariable);  // -127..127
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  ASSERT_EQ(descriptor.fields.size(), 3u);
  EXPECT_FALSE(descriptor.fields[0].is_signed());
  EXPECT_EQ(descriptor.fields[0].logical_maximum, 255);
  EXPECT_TRUE(descriptor.fields[1].is_signed());
  EXPECT_EQ(descriptor.fields[1].logical_minimum, -1);
  EXPECT_EQ(descriptor.fields[2].logical_minimum, -127);
  EXPECT_EQ(descriptor.fields[2].logical_maximum, 127);
}

TEST(HidDescriptorParser, LongItemsAreSkipped) {
  DescriptorWriter writer;
  writer.raw({0xFE, 0x03, 0x42, 0xAA, 0xBB, 0xCC});
  writer.usage_page(0x01).report_size(8).report_count(1).usage(0x30).input(test::kDataVariable);
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  ASSERT_EQ(descriptor.fields.size(), 1u);
  EXPECT_EQ(descriptor.fields[0].variable_usage(0), hid_usage(0x01, 0x30));
}

TEST(HidDescriptorParser, ADelimitedSetKeepsItsFirstUsage) {
  DescriptorWriter writer;
  writer.usage_page(0x01).raw({0xA9, 0x01}).usage(0x30).usage(0x31).raw({0xA9, 0x00});
  writer.usage(0x32).report_size(8).report_count(2).input(test::kDataVariable);
  const HidField field = parse_ok(writer.bytes()).fields.at(0);
  EXPECT_EQ(field.variable_usage(0), hid_usage(0x01, 0x30));
  EXPECT_EQ(field.variable_usage(1), hid_usage(0x01, 0x32));
}

TEST(HidDescriptorParser, ConstantPaddingMayBeWide) {
  DescriptorWriter writer;
  writer.report_size(64).report_count(1).input(test::kPaddingFlags);
  const HidDescriptor descriptor = parse_ok(writer.bytes());
  EXPECT_EQ(report(descriptor, HidReportType::input, 0).payload_bytes(), 8u);
}

TEST(HidDescriptorParser, TheBridgeDescriptorsParse) {
  for (const Personality personality : {Personality::spacemouse_pro, Personality::generic}) {
    const HidDescriptor descriptor = parse_ok(test::bridge_descriptor(personality));
    EXPECT_EQ(report(descriptor, HidReportType::input, 1).payload_bytes(), 6u);
    EXPECT_EQ(report(descriptor, HidReportType::input, 3).payload_bytes(),
              button_report_length(personality) - 1);
    EXPECT_EQ(report(descriptor, HidReportType::feature, kSettingsReportId).payload_bytes(),
              kBridgeSettingsLength);
  }
}

// docs/hid-devices.md §6.3, one case each: the error says what, and at which byte.

void expect_error(const Bytes& bytes, std::size_t offset, const std::string& what) {
  const HidParseError error = parse_error(bytes);
  EXPECT_EQ(error.offset, offset) << error.to_string();
  EXPECT_NE(error.what.find(what), std::string::npos) << error.to_string();
  EXPECT_NE(error.to_string().find("at byte " + std::to_string(offset)), std::string::npos);
}

TEST(HidDescriptorParserErrors, ItemRunningPastTheEnd) {
  expect_error({0x05, 0x01, 0x26, 0x5E}, 2, "needs 2 data bytes");
  expect_error({0x05, 0x01, 0x27, 0x00, 0x00}, 2, "needs 4 data bytes");
}

TEST(HidDescriptorParserErrors, LongItemRunningPastTheEnd) {
  expect_error({0x05, 0x01, 0xFE, 0x05, 0x10, 0x01, 0x02}, 2, "long item");
  expect_error({0x05, 0x01, 0xFE, 0x05}, 2, "long item");
}

TEST(HidDescriptorParserErrors, PopWithAnEmptyStack) {
  expect_error({0x05, 0x01, 0xA4, 0xB4, 0xB4}, 4, "Pop with an empty stack");
}

TEST(HidDescriptorParserErrors, PushBeyondTheStackDepth) {
  Bytes bytes(kHidMaxPushDepth + 1, 0xA4);
  expect_error(bytes, kHidMaxPushDepth, "Push beyond");
  bytes.pop_back();
  parse_ok(bytes);  // exactly the depth is fine
}

TEST(HidDescriptorParserErrors, EndCollectionWithNoOpenCollection) {
  expect_error({0xA1, 0x01, 0xC0, 0xC0}, 3, "End Collection with no open collection");
}

TEST(HidDescriptorParserErrors, CollectionsLeftOpenAtTheEnd) {
  expect_error({0x05, 0x01, 0x09, 0x08, 0xA1, 0x01, 0xA1, 0x00}, 8, "2 collection(s) left open");
}

TEST(HidDescriptorParserErrors, CollectionsNestedTooDeep) {
  Bytes bytes;
  for (std::size_t i = 0; i <= kHidMaxCollectionDepth; ++i)
    bytes.insert(bytes.end(), {0xA1, 0x02});
  expect_error(bytes, 2 * kHidMaxCollectionDepth, "nested deeper");
}

TEST(HidDescriptorParserErrors, ReportIdZeroOrAboveOneByte) {
  expect_error({0x05, 0x01, 0x85, 0x00}, 2, "Report ID 0");
  expect_error({0x86, 0x00, 0x01}, 0, "Report ID 256 beyond 255");
}

TEST(HidDescriptorParserErrors, ReportSizeOver32BitsForADataField) {
  expect_error({0x75, 0x21, 0x95, 0x01, 0x81, 0x02}, 4, "Report Size 33 over 32 bits");
}

TEST(HidDescriptorParserErrors, ReportCountBeyondTheLimit) {
  expect_error({0x75, 0x01, 0x96, 0x01, 0x10}, 2, "Report Count 4097");
}

TEST(HidDescriptorParserErrors, ReportLongerThanTheLimit) {
  // 32768 bits of padding is exactly 4096 bytes: fine; one more bit is not.
  DescriptorWriter writer;
  writer.report_size(0x8000).report_count(1).input(test::kPaddingFlags);
  const std::size_t last_input = writer.size() + 4;
  writer.report_size(1).report_count(1).input(test::kPaddingFlags);
  expect_error(writer.bytes(), last_input, "input report 0 longer than 4096 bytes");
}

TEST(HidDescriptorParserErrors, OffsetArithmeticDoesNotWrap) {
  // 0xFFFFFFFF bits twice wraps a 32-bit sum round to a small number.
  expect_error({0x77, 0xFF, 0xFF, 0xFF, 0xFF, 0x95, 0x02, 0x81, 0x01}, 7, "longer than");
}

TEST(HidDescriptorParserErrors, ReservedTypesAndUnknownTags) {
  expect_error({0x0C}, 0, "reserved item type");
  expect_error({0x05, 0x01, 0xD0}, 2, "unknown main item tag");
  expect_error({0xF4}, 0, "unknown global item tag");
}

TEST(HidDescriptorParserErrors, UsageRangeTheWrongWayRound) {
  expect_error({0x05, 0x09, 0x19, 0x05, 0x29, 0x02}, 4, "Usage Maximum below Usage Minimum");
}

TEST(HidDescriptorParserErrors, TooManyUsagesBeforeOneMainItem) {
  DescriptorWriter writer;
  for (std::size_t i = 0; i <= kHidMaxLocalUsages; ++i)
    writer.usage(1);
  expect_error(writer.bytes(), 2 * kHidMaxLocalUsages, "more than 256 usages");
}

TEST(HidDescriptorParserErrors, FieldsWithAndWithoutReportIds) {
  // A field, then a Report ID: the first field's reports would carry no ID byte.
  expect_error({0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01}, 6,
               "Report ID after fields declared without one");
  // Pop brings back the state from before the first Report ID.
  expect_error({0xA4, 0x85, 0x01, 0xB4, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}, 8,
               "without a Report ID");
}

}  // namespace
}  // namespace ballmouse::input
