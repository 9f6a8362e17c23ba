// Picking 6-DOF devices out of hid_enumerate()'s list (docs/hid-devices.md §6.1): usage (1, 8),
// hidapi 0.13's repeated paths, the allow-list when usages are missing, the ignore list, the
// bridge.
#include "host/input/hid_enumeration.h"

#include <gtest/gtest.h>

#include <vector>

namespace ballmouse::input {
namespace {

HidDeviceEntry entry(std::string path, std::uint16_t vendor_id, std::uint16_t product_id,
                     std::uint16_t usage_page, std::uint16_t usage) {
  HidDeviceEntry e;
  e.path = std::move(path);
  e.vendor_id = vendor_id;
  e.product_id = product_id;
  e.usage_page = usage_page;
  e.usage = usage;
  return e;
}

std::vector<std::string> paths(const std::vector<HidDeviceEntry>& entries) {
  std::vector<std::string> out;
  for (const HidDeviceEntry& e : entries)
    out.push_back(e.path);
  return out;
}

TEST(HidEnumeration, RepeatedPathsOfHidapi013AreListedOnce) {
  // A 3Dconnexion device under hidapi 0.13: (1, 8), (0xFF00, 1) and (0xFF00, 0x3A), one path.
  const std::vector<HidDeviceEntry> entries = {
      entry("/dev/hidraw2", 0x256F, 0xC635, 0x01, 0x08),
      entry("/dev/hidraw2", 0x256F, 0xC635, 0xFF00, 0x01),
      entry("/dev/hidraw2", 0x256F, 0xC635, 0xFF00, 0x3A),
      entry("/dev/hidraw2", 0x256F, 0xC635, 0x01, 0x08),
  };
  const std::vector<HidDeviceEntry> selected = select_6dof_devices(entries);
  ASSERT_EQ(selected.size(), 1u);
  EXPECT_EQ(selected[0].usage_page, 0x01);
  EXPECT_EQ(selected[0].usage, 0x08);
}

TEST(HidEnumeration, MultiAxisControllersOfAnyVendorAreKept) {
  const std::vector<HidDeviceEntry> entries = {
      entry("/dev/hidraw0", 0x046D, 0xC52B, 0x01, 0x06),  // a keyboard
      entry("/dev/hidraw1", 0x1234, 0x5678, 0x01, 0x08),  // someone's 6-DOF device
      entry("/dev/hidraw3", 0x046D, 0xC626, 0x01, 0x08),
  };
  EXPECT_EQ(paths(select_6dof_devices(entries)),
            (std::vector<std::string>{"/dev/hidraw1", "/dev/hidraw3"}));
}

TEST(HidEnumeration, WithoutUsagesTheAllowListDecides) {
  // hidapi's libusb backend fills no usages without INVASIVE_GET_USAGE.
  const std::vector<HidDeviceEntry> entries = {
      entry("3-1:1.0", 0x046D, 0xC626, 0, 0), entry("3-2:1.0", 0x046D, 0xC52B, 0, 0),
      entry("3-3:1.0", 0x256F, 0xC641, 0, 0), entry("3-4:1.0", 0x256F, 0xC650, 0, 0),
      entry("3-5:1.0", 0x1209, 0x0001, 0, 0), entry("3-6:1.0", 0x1234, 0x5678, 0, 0),
  };
  EXPECT_EQ(paths(select_6dof_devices(entries)),
            (std::vector<std::string>{"3-1:1.0", "3-3:1.0", "3-5:1.0"}));
  const UsbId extra[] = {{0x1234, 0x5678}};
  EXPECT_EQ(paths(select_6dof_devices(entries, extra)),
            (std::vector<std::string>{"3-1:1.0", "3-3:1.0", "3-5:1.0", "3-6:1.0"}));
}

TEST(HidEnumeration, KnownNonSixDofProductsAreDroppedWhateverTheirUsage) {
  const std::vector<HidDeviceEntry> entries = {
      entry("/dev/hidraw4", 0x256F, 0xC658, 0x01, 0x08),
      entry("/dev/hidraw5", 0x256F, 0xC664, 0x01, 0x08),
  };
  EXPECT_TRUE(select_6dof_devices(entries).empty());
}

TEST(HidEnumeration, TheSameMouseOnCableAndReceiverIsListedTwice) {
  const std::vector<HidDeviceEntry> entries = {
      entry("/dev/hidraw6", 0x256F, 0xC62E, 0x01, 0x08),
      entry("/dev/hidraw7", 0x256F, 0xC62F, 0x01, 0x08),
  };
  EXPECT_EQ(select_6dof_devices(entries).size(), 2u);
}

TEST(HidEnumeration, TheBridgeIsToldByItsSerialNumber) {
  HidDeviceEntry bridge = entry("/dev/hidraw8", 0x256F, 0xC631, 0x01, 0x08);
  bridge.serial_number = "ballmouse-3F2A";
  EXPECT_TRUE(is_ballmouse_bridge(bridge));
  HidDeviceEntry real = entry("/dev/hidraw9", 0x256F, 0xC631, 0x01, 0x08);
  EXPECT_FALSE(is_ballmouse_bridge(real));
  real.serial_number = "X-ballmouse";
  EXPECT_FALSE(is_ballmouse_bridge(real));
}

TEST(HidEnumeration, LabelsAndNames) {
  HidDeviceEntry device = entry("/dev/hidraw3", 0x256F, 0xC631, 0x01, 0x08);
  EXPECT_EQ(device_label(device), "256f:c631 /dev/hidraw3");
  EXPECT_EQ(device_name(device), "SpaceMouse Pro Wireless (cabled)");
  device.manufacturer = "3Dconnexion";
  device.product = "SpaceMouse Pro Wireless";
  EXPECT_EQ(device_name(device), "3Dconnexion SpaceMouse Pro Wireless");
  EXPECT_EQ(device_name(entry("x", 0x1234, 0x5678, 1, 8)), "unknown device");
  EXPECT_EQ(vendor_product_text(0x046D, 0xC62B), "046d:c62b");
}

}  // namespace
}  // namespace ballmouse::input
