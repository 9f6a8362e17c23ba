// Every descriptor the bridge gives the host, in one place: device, configuration (interface, HID
// and endpoint inside), strings, and the report descriptor. They follow the identity set last: the
// personality's row of protocol/personality_profile.h gives the VID:PID, the manufacturer and
// product strings and the report descriptor (docs/bridge.md §1 and §3). The interface table, which
// class driver owns which interface, is here too, so that the core (usbd.h) names no class.
//
// The serial number is "ballmouse-" and the chip ID in hex in every identity, so the host can tell
// the bridge from a real SpaceMouse and one bridge from another.
#pragma once

#include <stdint.h>

#include "firmware/drivers/chip_id.h"
#include "protocol/bridge_settings.h"
#include "protocol/personality_profile.h"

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

// The identity of the next enumeration: the personality and, where its row offers the choice, the
// Pro USB ID of the settings.
void usb_descriptors_set_identity(const BridgeSettings& settings);
const PersonalityProfile& usb_descriptors_profile();
UsbId usb_descriptors_usb_id();
void usb_descriptors_set_chip_id(const uint8_t id[kChipIdLength]);

}  // namespace ballmouse
