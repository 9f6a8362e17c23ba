// Layouts found in the descriptors of real devices (docs/hid-devices.md §2.2 to §2.4) and of the
// bridge (docs/bridge.md §2): where the six axes are, which fields are buttons, and which are not.
#include "host/input/hid_layout.h"

#include <gtest/gtest.h>

#include "input/hid_test_descriptors.h"
#include "protocol/hid_reports.h"

namespace ballmouse::input {
namespace {

HidLayout layout_of(const test::Bytes& bytes) {
  HidDescriptor descriptor;
  HidParseError error;
  EXPECT_TRUE(parse_hid_descriptor(bytes, descriptor, error)) << error.to_string();
  return find_hid_layout(descriptor);
}

// Bit n - 1 for every Button usage n that a bitmap field declares.
std::uint32_t bitmap_usages(const HidLayout& layout) {
  std::uint32_t mask = 0;
  for (const HidField& field : layout.button_fields) {
    if (!field.is_variable()) continue;
    for (std::uint32_t i = 0; i < field.count; ++i) {
      const std::optional<HidUsage> usage = field.variable_usage(i);
      if (usage && usage_page_of(*usage) == kButtonPage && usage_id_of(*usage) <= 32) {
        mask |= 1u << (usage_id_of(*usage) - 1);
      }
    }
  }
  return mask;
}

void expect_axis(const HidLayout& layout, int axis, std::uint8_t report_id,
                 std::uint32_t bit_offset) {
  ASSERT_TRUE(layout.axes[axis].has_value()) << "axis " << axis;
  EXPECT_EQ(layout.axes[axis]->report_id, report_id) << "axis " << axis;
  EXPECT_EQ(layout.axes[axis]->bit_offset, bit_offset) << "axis " << axis;
  EXPECT_EQ(layout.axes[axis]->bit_size, 16u);
  EXPECT_EQ(layout.axes[axis]->logical_minimum, -350);
  EXPECT_EQ(layout.axes[axis]->logical_maximum, 350);
}

void expect_split_axes(const HidLayout& layout) {
  for (int axis = 0; axis < 3; ++axis)
    expect_axis(layout, axis, 1, 16u * axis);
  for (int axis = 3; axis < 6; ++axis)
    expect_axis(layout, axis, 2, 16u * (axis - 3));
  EXPECT_TRUE(layout.is_split());
  EXPECT_EQ(layout.axis_reports(), (std::vector<std::uint8_t>{1, 2}));
}

void expect_combined_axes(const HidLayout& layout) {
  for (int axis = 0; axis < 6; ++axis)
    expect_axis(layout, axis, 1, 16u * axis);
  EXPECT_FALSE(layout.is_split());
  EXPECT_EQ(layout.axis_reports(), (std::vector<std::uint8_t>{1}));
}

TEST(HidLayout, SpaceNavigatorIsSplitWithTwoButtonsAndRelativeAxes) {
  const HidLayout layout = layout_of(test::space_navigator_descriptor());
  EXPECT_EQ(layout.origin, HidLayoutOrigin::descriptor);
  expect_split_axes(layout);
  EXPECT_TRUE(layout.axes[0]->relative);
  ASSERT_EQ(layout.button_fields.size(), 1u);
  EXPECT_EQ(layout.button_fields[0].report_id, 3);
  EXPECT_EQ(bitmap_usages(layout), 0x3u);
}

TEST(HidLayout, SpaceMouseProDeclaresItsFifteenKeysAndNoVendorBits) {
  const HidLayout layout = layout_of(test::space_mouse_pro_descriptor());
  expect_split_axes(layout);
  // docs/hid-devices.md §2.4: the populated bits of report 3 form 0x07C0F137; report 0x16 is vendor
  // data.
  EXPECT_EQ(bitmap_usages(layout), 0x07C0F137u);
  for (const HidField& field : layout.button_fields)
    EXPECT_EQ(field.report_id, 3);
}

TEST(HidLayout, SpaceMouseWirelessIsCombinedAndItsBatteryIsNoButton) {
  const HidLayout layout = layout_of(test::space_mouse_wireless_descriptor());
  expect_combined_axes(layout);
  EXPECT_FALSE(layout.axes[0]->relative);
  EXPECT_EQ(bitmap_usages(layout), 0x3u);
  for (const HidField& field : layout.button_fields)
    EXPECT_EQ(field.report_id, 3);
}

TEST(HidLayout, EnterpriseHasABitmapAndTheButtonPageKeyArray) {
  const HidLayout layout = layout_of(test::space_mouse_enterprise_descriptor());
  expect_combined_axes(layout);
  EXPECT_EQ(bitmap_usages(layout), 0x7FFFFFFFu);
  bool key_array = false;
  for (const HidField& field : layout.button_fields) {
    EXPECT_NE(field.report_id, 0x1D) << "0x1D is on the vendor page (docs/hid-devices.md §6.3)";
    if (field.report_id == 0x1C) {
      key_array = true;
      EXPECT_FALSE(field.is_variable());
      EXPECT_EQ(field.count, 6u);
      EXPECT_EQ(field.bit_size, 16u);
    }
  }
  EXPECT_TRUE(key_array);
}

TEST(HidLayout, TheBridgeIsSplitAbsoluteWithItsDeclaredButtons) {
  for (const Personality personality : {Personality::spacemouse_pro, Personality::generic}) {
    const HidLayout layout = layout_of(test::bridge_descriptor(personality));
    expect_split_axes(layout);
    EXPECT_FALSE(layout.axes[0]->relative);
    EXPECT_EQ(bitmap_usages(layout), declared_button_usages(personality));
  }
}

TEST(HidLayout, OnlyTheMultiAxisControllerCountsWhenThereIsOne) {
  // A receiver-like descriptor: a mouse collection with X and Y, then the 6-DOF one.
  test::DescriptorWriter writer;
  writer.usage_page(0x01).usage(0x02).collection(test::kApplication).report_id(7);
  writer.usage(0x30).usage(0x31).report_size(8).report_count(2).input(test::kDataVariable);
  writer.usage_page(0x09).usage_minimum(1).usage_maximum(3).report_size(1).report_count(3);
  writer.input(test::kDataVariable).end_collection();
  test::open_multi_axis_controller(writer);
  test::write_axes(writer, 1, test::kX, 6, test::kDataVariable);
  writer.end_collection();
  const HidLayout layout = layout_of(writer.bytes());
  expect_combined_axes(layout);
  EXPECT_TRUE(layout.button_fields.empty());
}

TEST(HidLayout, WithoutAMultiAxisControllerEveryInputFieldCounts) {
  test::DescriptorWriter writer;
  writer.usage_page(0x01).usage(0x04).collection(test::kApplication);
  writer.usage(0x30).usage(0x31).logical_minimum(0).logical_maximum(255).report_size(8);
  writer.report_count(2).input(test::kDataVariable).end_collection();
  const HidLayout layout = layout_of(writer.bytes());
  ASSERT_TRUE(layout.axes[0] && layout.axes[1]);
  EXPECT_FALSE(layout.axes[2].has_value());
  EXPECT_EQ(layout.axes[1]->bit_offset, 8u);
  EXPECT_EQ(layout.axes[1]->logical_maximum, 255);
  EXPECT_FALSE(layout.uses_report_ids);
}

TEST(HidLayout, AKeyboardHasNoAxes) {
  test::DescriptorWriter writer;
  writer.usage_page(0x01).usage(0x06).collection(test::kApplication).usage_page(0x07);
  writer.usage_minimum(0xE0).usage_maximum(0xE7).report_size(1).report_count(8);
  writer.input(test::kDataVariable).end_collection();
  EXPECT_FALSE(layout_of(writer.bytes()).has_axes());
}

TEST(HidLayout, StandardLayoutsMatchTheDocumentedReports) {
  const HidLayout split =
      standard_hid_layout(HidLayoutShape::split, 0x07C0F137, 0, HidLayoutOrigin::table);
  expect_split_axes(split);
  EXPECT_EQ(bitmap_usages(split), 0x07C0F137u);
  const HidLayout combined =
      standard_hid_layout(HidLayoutShape::combined, 0x7FFFFFFF, 0x1C, HidLayoutOrigin::table);
  expect_combined_axes(combined);
  EXPECT_EQ(bitmap_usages(combined), 0x7FFFFFFFu);
  EXPECT_EQ(combined.button_fields.back().report_id, 0x1C);
}

TEST(HidLayout, DescriptionNamesShapeOriginAxesAndButtons) {
  const std::string text = describe_layout(layout_of(test::space_mouse_pro_descriptor()));
  EXPECT_NE(text.find("split layout, axes in reports 1 and 2, from the descriptor"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("X: report 1, bits 0-15, logical -350..350, relative"), std::string::npos)
      << text;
  EXPECT_NE(text.find("Rz: report 2, bits 32-47"), std::string::npos) << text;
  EXPECT_NE(text.find("buttons: report 3, bits 22-26: usages 23-27"), std::string::npos) << text;
  const std::string enterprise =
      describe_layout(layout_of(test::space_mouse_enterprise_descriptor()));
  EXPECT_NE(enterprise.find("combined layout, axes in report 1"), std::string::npos) << enterprise;
  EXPECT_NE(enterprise.find("key numbers: report 0x1C, 6 x 16 bits"), std::string::npos)
      << enterprise;
}

}  // namespace
}  // namespace ballmouse::input
