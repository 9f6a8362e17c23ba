#include "hid_device_table.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <span>

#include "protocol/personality_profile.h"

namespace ballmouse::input {
namespace {

// Button bitmaps of section 3 and 2.6, bit n - 1 = Button usage n.
constexpr std::uint32_t kTwoButtons = 0x00000003;
constexpr std::uint32_t kSpaceMouseProButtons = 0x07C0F137;  // docs/hid-devices.md §2.4
constexpr std::uint32_t kThirtyOneButtons = 0x7FFFFFFF;
// docs/hid-devices.md §2.4; 0x1D is on the vendor page.
constexpr std::uint8_t kEnterpriseKeyReport = 0x1C;

using Layout = HidTableLayout;

// docs/hid-devices.md §3, the 6-DOF rows, and the bridge's generic ID (docs/bridge.md §1).
constexpr std::array kKnownDevices = {
    HidKnownDevice{0x046D, 0xC603, "SpaceMouse Plus XT USB", Layout::unknown, 0, 0},
    HidKnownDevice{0x046D, 0xC605, "CadMan", Layout::unknown, 0, 0},
    HidKnownDevice{0x046D, 0xC606, "SpaceMouse Classic USB", Layout::unknown, 0x000009FF, 0},
    HidKnownDevice{0x046D, 0xC621, "Spaceball 5000 USB", Layout::split, 0x00000FFF, 0},
    HidKnownDevice{0x046D, 0xC623, "SpaceTraveler", Layout::split, 0x000000FF, 0},
    HidKnownDevice{0x046D, 0xC625, "SpacePilot", Layout::split, 0x001FFFFF, 0},
    HidKnownDevice{0x046D, 0xC626, "SpaceNavigator", Layout::split, kTwoButtons, 0},
    HidKnownDevice{0x046D, 0xC627, "SpaceExplorer", Layout::split, 0x00007FFF, 0},
    HidKnownDevice{0x046D, 0xC628, "SpaceNavigator for Notebooks", Layout::split, kTwoButtons, 0},
    HidKnownDevice{0x046D, 0xC629, "SpacePilot Pro", Layout::split, kThirtyOneButtons, 0},
    HidKnownDevice{0x046D, 0xC62B, "SpaceMouse Pro", Layout::split, kSpaceMouseProButtons, 0},
    HidKnownDevice{0x046D, 0xC640, "NuLOOQ", Layout::unknown, 0, 0},
    HidKnownDevice{0x256F, 0xC62E, "SpaceMouse Wireless (cabled)", Layout::combined, kTwoButtons,
                   0},
    HidKnownDevice{0x256F, 0xC62F, "SpaceMouse Wireless receiver", Layout::combined, kTwoButtons,
                   0},
    // Emulators get motion through 3DxWare only with split reports under this ID, and the real
    // device's layout is not on record: let the reports decide.
    HidKnownDevice{0x256F, 0xC631, "SpaceMouse Pro Wireless (cabled)", Layout::unknown,
                   kSpaceMouseProButtons, 0},
    HidKnownDevice{0x256F, 0xC632, "SpaceMouse Pro Wireless receiver", Layout::combined,
                   kSpaceMouseProButtons, 0},
    HidKnownDevice{0x256F, 0xC633, "SpaceMouse Enterprise", Layout::combined, kThirtyOneButtons,
                   kEnterpriseKeyReport},
    HidKnownDevice{0x256F, 0xC635, "SpaceMouse Compact", Layout::split, kTwoButtons, 0},
    HidKnownDevice{0x256F, 0xC636, "SpaceMouse Module", Layout::unknown, 0, 0},
    HidKnownDevice{0x256F, 0xC638, "SpaceMouse Pro Wireless (Bluetooth)", Layout::combined,
                   kSpaceMouseProButtons, 0},
    HidKnownDevice{0x256F, 0xC63A, "SpaceMouse Wireless (Bluetooth)", Layout::combined, kTwoButtons,
                   0},
    HidKnownDevice{0x256F, 0xC652, "Universal Receiver", Layout::combined, kThirtyOneButtons, 0},
    HidKnownDevice{kPidCodesVendorId, kBridgeGenericProductId, "ballmouse bridge (generic)",
                   Layout::split, 0x0000FFFF, 0},
};

// The 046D entries of section 3 that spacenavd flips (docs/hid-devices.md §2.8).
constexpr std::array<std::uint16_t, 9> kLogitechUsbFrameProducts = {
    0xC605, 0xC621, 0xC623, 0xC625, 0xC626, 0xC627, 0xC628, 0xC629, 0xC62B};

// CadMouse family, Keyboard Pro, Numpad Pro and "lipari" (docs/hid-devices.md §3).
constexpr std::array<std::uint16_t, 11> k3DconnexionNon6DofProducts = {
    0xC650, 0xC651, 0xC654, 0xC655, 0xC656, 0xC657, 0xC658, 0xC664, 0xC665, 0xC668, 0xC62C};

// When the layout is unknown and so are the buttons: a 2-byte button report
// (docs/hid-devices.md §6.2).
constexpr std::uint32_t kGuessedButtons = 0x0000FFFF;

template <std::size_t n>
bool contains(const std::array<std::uint16_t, n>& values, std::uint16_t value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

bool has_usb_id_of(const PersonalityProfile& profile, std::uint16_t vendor_id,
                   std::uint16_t product_id) {
  return std::any_of(std::begin(profile.identities), std::end(profile.identities),
                     [&](const PersonalityIdentity& identity) {
                       return identity.usb_id.vendor == vendor_id &&
                              identity.usb_id.product == product_id;
                     });
}

}  // namespace

bool is_bridge_usb_id(const PersonalityTable& table, std::uint16_t vendor_id,
                      std::uint16_t product_id) {
  for (std::uint8_t i = 0; i < table.count; ++i) {
    if (has_usb_id_of(personality_row(table, i), vendor_id, product_id)) return true;
  }
  return false;
}

HidLayout bridge_layout(const PersonalityTable& table, std::uint16_t vendor_id,
                        std::uint16_t product_id) {
  PersonalityProfile profile = personality_row(table, 0);
  for (std::uint8_t i = 0; i < table.count; ++i) {
    const PersonalityProfile row = personality_row(table, i);
    if (has_usb_id_of(row, vendor_id, product_id)) {
      profile = row;
      break;
    }
  }
  HidDescriptor descriptor;
  HidParseError error;
  parse_hid_descriptor(std::span(profile.report_descriptor, profile.report_descriptor_length),
                       descriptor, error);
  HidLayout layout = find_hid_layout(descriptor);
  layout.origin = HidLayoutOrigin::table;
  return layout;
}

const HidKnownDevice* find_known_hid_device(std::uint16_t vendor_id, std::uint16_t product_id) {
  for (const HidKnownDevice& device : kKnownDevices) {
    if (device.vendor_id == vendor_id && device.product_id == product_id) return &device;
  }
  return nullptr;
}

bool uses_usb_frame(std::uint16_t vendor_id, std::uint16_t product_id) {
  if (is_bridge_usb_id(kPersonalityTable, vendor_id, product_id)) return true;
  switch (vendor_id) {
    case k3DconnexionVendorId:
      return true;
    case kLogitechVendorId:
      return contains(kLogitechUsbFrameProducts, product_id);
    default:
      return false;
  }
}

const AxisMap& hid_frame_map(std::uint16_t vendor_id, std::uint16_t product_id) {
  return uses_usb_frame(vendor_id, product_id) ? kUsbAxisMap : kIdentityAxisMap;
}

bool is_known_non_6dof(std::uint16_t vendor_id, std::uint16_t product_id) {
  return vendor_id == k3DconnexionVendorId && contains(k3DconnexionNon6DofProducts, product_id);
}

bool is_6dof_vendor_product(std::uint16_t vendor_id, std::uint16_t product_id) {
  if (vendor_id == k3DconnexionVendorId) return !is_known_non_6dof(vendor_id, product_id);
  return find_known_hid_device(vendor_id, product_id) != nullptr;
}

HidLayout fallback_layout(std::uint16_t vendor_id, std::uint16_t product_id, bool is_bridge) {
  if (is_bridge) return bridge_layout(kPersonalityTable, vendor_id, product_id);
  const HidKnownDevice* known = find_known_hid_device(vendor_id, product_id);
  if (known == nullptr || known->layout == HidTableLayout::unknown) {
    const std::uint32_t buttons =
        known != nullptr && known->button_usages != 0 ? known->button_usages : kGuessedButtons;
    return standard_hid_layout(HidLayoutShape::split, buttons, 0, HidLayoutOrigin::guess);
  }
  const HidLayoutShape shape =
      known->layout == HidTableLayout::split ? HidLayoutShape::split : HidLayoutShape::combined;
  const std::uint32_t buttons = known->button_usages != 0 ? known->button_usages : kGuessedButtons;
  return standard_hid_layout(shape, buttons, known->button_array_report, HidLayoutOrigin::table);
}

}  // namespace ballmouse::input
