// The VID:PID table (docs/hid-devices.md §3): the frame rule of §2.8 for exactly the listed
// devices, the allow-list and ignore list of §6.1, and the fallback layouts of §6.2.
#include "host/input/hid_device_table.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <tuple>

#include "protocol/hid_reports.h"

namespace ballmouse::input {
namespace {

using Products = std::initializer_list<std::uint16_t>;

std::uint32_t bitmap_usages(const HidLayout& layout) {
  std::uint32_t mask = 0;
  for (const HidField& field : layout.button_fields) {
    if (!field.is_variable()) continue;
    for (std::uint32_t i = 0; i < field.count; ++i) {
      const std::uint16_t usage = usage_id_of(*field.variable_usage(i));
      if (usage >= 1 && usage <= 32) mask |= 1u << (usage - 1);
    }
  }
  return mask;
}

TEST(HidDeviceTable, UsbFrameRuleForExactlyTheListedLogitechProducts) {
  for (const std::uint16_t product :
       Products{0xC605, 0xC621, 0xC623, 0xC625, 0xC626, 0xC627, 0xC628, 0xC629, 0xC62B}) {
    EXPECT_TRUE(uses_usb_frame(0x046D, product)) << std::hex << product;
  }
  // Plus XT and Classic are not flipped by spacenavd, nor is any other 046D PID.
  for (const std::uint16_t product : Products{0xC603, 0xC606, 0xC640, 0xC62A, 0xC52B, 0x0001}) {
    EXPECT_FALSE(uses_usb_frame(0x046D, product)) << std::hex << product;
  }
}

TEST(HidDeviceTable, UsbFrameRuleForEvery3DconnexionProductAndTheBridge) {
  for (const std::uint16_t product :
       Products{0xC62E, 0xC631, 0xC633, 0xC641, 0xC652, 0x0000, 0xFFFF}) {
    EXPECT_TRUE(uses_usb_frame(0x256F, product)) << std::hex << product;
  }
  EXPECT_TRUE(uses_usb_frame(0x1209, 0x0001));
  EXPECT_FALSE(uses_usb_frame(0x1209, 0x0002));
  EXPECT_FALSE(uses_usb_frame(0x1234, 0x5678));
}

TEST(HidDeviceTable, FrameMapIsTheUsbMapOrTheIdentity) {
  const AxisMap& usb = hid_frame_map(0x256F, 0xC631);
  const AxisMap& identity = hid_frame_map(0x046D, 0xC606);
  for (int i = 0; i < kAxisCount; ++i) {
    EXPECT_EQ(usb.source[i], kUsbAxisMap.source[i]);
    EXPECT_EQ(usb.sign[i], kUsbAxisMap.sign[i]);
    EXPECT_EQ(identity.source[i], i);
    EXPECT_EQ(identity.sign[i], 1);
  }
}

TEST(HidDeviceTable, NonSixDofProductsAreKnown) {
  for (const std::uint16_t product : Products{0xC650, 0xC651, 0xC654, 0xC655, 0xC656, 0xC657,
                                              0xC658, 0xC664, 0xC665, 0xC668, 0xC62C}) {
    EXPECT_TRUE(is_known_non_6dof(0x256F, product)) << std::hex << product;
    EXPECT_FALSE(is_6dof_vendor_product(0x256F, product)) << std::hex << product;
  }
  EXPECT_FALSE(is_known_non_6dof(0x256F, 0xC635));
}

TEST(HidDeviceTable, AllowListIsTheTableAnd3DconnexionWide) {
  for (const std::uint16_t product : Products{0xC603, 0xC605, 0xC606, 0xC621, 0xC623, 0xC625,
                                              0xC626, 0xC627, 0xC628, 0xC629, 0xC62B, 0xC640}) {
    EXPECT_TRUE(is_6dof_vendor_product(0x046D, product)) << std::hex << product;
  }
  EXPECT_FALSE(is_6dof_vendor_product(0x046D, 0xC52B));  // never the whole Logitech VID
  EXPECT_TRUE(is_6dof_vendor_product(0x256F, 0xC641));   // missing from old lists
  EXPECT_TRUE(is_6dof_vendor_product(0x256F, 0xC6FF));
  EXPECT_TRUE(is_6dof_vendor_product(0x1209, 0x0001));
  EXPECT_FALSE(is_6dof_vendor_product(0x1209, 0x0002));
}

TEST(HidDeviceTable, NamesComeFromSection3) {
  ASSERT_NE(find_known_hid_device(0x046D, 0xC626), nullptr);
  EXPECT_STREQ(find_known_hid_device(0x046D, 0xC626)->name, "SpaceNavigator");
  EXPECT_STREQ(find_known_hid_device(0x256F, 0xC633)->name, "SpaceMouse Enterprise");
  EXPECT_EQ(find_known_hid_device(0x256F, 0xC650), nullptr);
}

TEST(HidDeviceTable, FallbackLayoutsOfKnownDevices) {
  const HidLayout navigator = fallback_layout(0x046D, 0xC626, false);
  EXPECT_EQ(navigator.origin, HidLayoutOrigin::table);
  EXPECT_TRUE(navigator.is_split());
  EXPECT_EQ(bitmap_usages(navigator), 0x3u);

  const HidLayout pro = fallback_layout(0x046D, 0xC62B, false);
  EXPECT_TRUE(pro.is_split());
  EXPECT_EQ(bitmap_usages(pro), 0x07C0F137u);

  const HidLayout wireless = fallback_layout(0x256F, 0xC62E, false);
  EXPECT_FALSE(wireless.is_split());
  EXPECT_EQ(bitmap_usages(wireless), 0x3u);

  const HidLayout enterprise = fallback_layout(0x256F, 0xC633, false);
  EXPECT_FALSE(enterprise.is_split());
  EXPECT_EQ(bitmap_usages(enterprise), 0x7FFFFFFFu);
  EXPECT_EQ(enterprise.button_fields.back().report_id, 0x1C);
}

TEST(HidDeviceTable, UnknownDevicesAndUnknownLayoutsAreGuessed) {
  const HidLayout unknown = fallback_layout(0x1234, 0x5678, false);
  EXPECT_EQ(unknown.origin, HidLayoutOrigin::guess);
  EXPECT_EQ(bitmap_usages(unknown), 0xFFFFu);  // a 2-byte button report (docs/hid-devices.md §6.2)
  const HidLayout pro_wireless = fallback_layout(0x256F, 0xC631, false);
  EXPECT_EQ(pro_wireless.origin, HidLayoutOrigin::guess);
  EXPECT_EQ(bitmap_usages(pro_wireless), 0x07C0F137u);
}

TEST(HidDeviceTable, ABridgeFallsBackToItsOwnDescriptor) {
  for (const auto& [vendor, product, personality] :
       {std::tuple{0x256F, 0xC631, Personality::spacemouse_pro},
        std::tuple{0x046D, 0xC62B, Personality::spacemouse_pro},
        std::tuple{0x1209, 0x0001, Personality::generic}}) {
    const HidLayout layout = fallback_layout(static_cast<std::uint16_t>(vendor),
                                             static_cast<std::uint16_t>(product), true);
    EXPECT_EQ(layout.origin, HidLayoutOrigin::table);
    EXPECT_TRUE(layout.is_split());
    EXPECT_EQ(bitmap_usages(layout), declared_button_usages(personality));
  }
}

}  // namespace
}  // namespace ballmouse::input
