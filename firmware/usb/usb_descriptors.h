// Every descriptor the bridge gives the host, in one place: device, configuration (interface, HID
// and endpoint inside), strings, and the report descriptor of protocol/hid_descriptor.h. They
// follow the identity set last (docs/bridge.md §1 and §3):
//
// | identity                       | VID:PID   | manufacturer  | product                    |
// |--------------------------------|-----------|---------------|----------------------------|
// | spacemouse-pro, Pro USB ID 0   | 256F:C631 | "3Dconnexion" | "SpaceMouse Pro Wireless"  |
// | spacemouse-pro, Pro USB ID 1   | 046D:C62B | "3Dconnexion" | "SpaceMouse Pro"           |
// | generic                        | 1209:0001 | "ballmouse"   | "ballmouse bridge (test ID)"|
//
// The serial number is "ballmouse-" and the chip ID in hex in every identity, so the host can tell
// the bridge from a real SpaceMouse and one bridge from another.
#pragma once

#include <stdint.h>

#include "firmware/drivers/chip_id.h"
#include "protocol/bridge_settings.h"
#include "protocol/hid_reports.h"

namespace ballmouse {

enum InterfaceNumber : uint8_t { kHidInterfaceNumber, kInterfaceCount };

enum StringIndex : uint8_t {
  kLanguageStringIndex,
  kManufacturerStringIndex,
  kProductStringIndex,
  kSerialStringIndex,
};

constexpr uint8_t kConfigurationValue = 1;

// docs/bridge.md §2 and §3: one interrupt IN endpoint polled every 1 ms; 8 bytes hold the largest
// input report.
constexpr uint8_t kHidInEndpoint = 0x81;
constexpr uint8_t kHidInEndpointSize = 8;
constexpr uint8_t kHidPollIntervalMs = 1;
static_assert(kMaxInputReportLength <= kHidInEndpointSize, "an input report outgrew EP 0x81");

// The identity of the next enumeration: the personality and, under spacemouse-pro, the Pro USB
// ID of the settings.
void usb_descriptors_set_identity(const BridgeSettings& settings);
Personality usb_descriptors_personality();
UsbId usb_descriptors_usb_id();
void usb_descriptors_set_chip_id(const uint8_t id[kChipIdLength]);

}  // namespace ballmouse
