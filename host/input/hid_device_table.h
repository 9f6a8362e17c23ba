// What is known about HID 6-DOF devices by VID:PID (docs/hid-devices.md §3): names, layouts for
// when no report descriptor can be had (docs/hid-devices.md §6.2), which devices are no 6-DOF
// devices at all (docs/hid-devices.md §6.1), and which get the rule from the 3Dconnexion USB frame
// to the canonical one (docs/hid-devices.md §2.8).
#pragma once

#include <cstdint>

#include "hid_layout.h"
#include "protocol/axis_map.h"
#include "protocol/personality_profile.h"

namespace ballmouse::input {

constexpr std::uint16_t kLogitechVendorId = 0x046D;
constexpr std::uint16_t k3DconnexionVendorId = 0x256F;
// The bridge's generic personality: a pid.codes test ID (docs/bridge.md §1).
constexpr std::uint16_t kPidCodesVendorId = 0x1209;
constexpr std::uint16_t kBridgeGenericProductId = 0x0001;

enum class HidTableLayout : std::uint8_t { split, combined, unknown };

struct HidKnownDevice {
  std::uint16_t vendor_id;
  std::uint16_t product_id;
  const char* name;
  HidTableLayout layout;
  std::uint32_t button_usages;       // bitmap of report 3, bit n - 1 = Button usage n; 0 unknown
  std::uint8_t button_array_report;  // a report of key numbers on the Button page, 0 for none
};

// A 6-DOF device of docs/hid-devices.md §3, or the bridge's generic ID; nullptr for anything else.
const HidKnownDevice* find_known_hid_device(std::uint16_t vendor_id, std::uint16_t product_id);

// True for exactly the devices of docs/hid-devices.md §2.8 whose HID frame is the 3Dconnexion USB
// frame: the 046D PIDs spacenavd flips, every 256F PID and the bridge in every personality of
// kPersonalityTable.
bool uses_usb_frame(std::uint16_t vendor_id, std::uint16_t product_id);

// kUsbAxisMap for those, kIdentityAxisMap (values passed through) for the rest.
const AxisMap& hid_frame_map(std::uint16_t vendor_id, std::uint16_t product_id);

// The CadMouse, keyboard and other PIDs of docs/hid-devices.md §3 that share 3Dconnexion's VID but
// have no axes.
bool is_known_non_6dof(std::uint16_t vendor_id, std::uint16_t product_id);

// The allow-list for devices that enumerate without usage page and usage (docs/hid-devices.md §6.1
// step 3): the 046D PIDs of section 3, any 256F PID that is not a known non-6-DOF one, the bridge's
// generic ID.
bool is_6dof_vendor_product(std::uint16_t vendor_id, std::uint16_t product_id);

// True for a VID:PID of any of the table's rows, under any Pro USB ID.
bool is_bridge_usb_id(const PersonalityTable& table, std::uint16_t vendor_id,
                      std::uint16_t product_id);

// The bridge's layout, parsed from the report descriptor of the table's row whose USB identities
// hold the VID:PID, or of its first row for any other ID.
HidLayout bridge_layout(const PersonalityTable& table, std::uint16_t vendor_id,
                        std::uint16_t product_id);

// The layout to use when a device's descriptor cannot be had (docs/hid-devices.md §6.2): the
// bridge's own descriptor for a bridge (told by its serial number), the table's entry for a known
// device, otherwise the guess (split with a 2-byte button report unless report 1 brings 12 bytes).
HidLayout fallback_layout(std::uint16_t vendor_id, std::uint16_t product_id, bool is_bridge);

}  // namespace ballmouse::input
