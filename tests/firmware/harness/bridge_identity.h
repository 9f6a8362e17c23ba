// What the bridge must look like to a USB host for given settings: the identity of
// docs/bridge.md §1 (VID:PID, strings) and the USB level of docs/bridge.md §3, with the values
// docs/bridge.md §3.1 documents, and the report descriptor of protocol/hid_descriptor.h byte for
// byte.
#pragma once

#include <string>
#include <vector>

#include "enumeration.h"
#include "protocol/bridge_settings.h"

namespace ballmouse::sim {

struct BridgeIdentity {
  UsbId usb_id;
  std::string manufacturer;
  std::string product;
};

BridgeIdentity expected_identity(const BridgeSettings& settings);

// The serial number of every identity: "ballmouse-" and 20 upper-case hex digits of the chip's
// signature row (docs/bridge.md §1), so hosts tell the bridge from a real SpaceMouse
// (docs/hid-devices.md §2.8).
bool is_bridge_serial_number(const std::string& serial_number);

// Every way the enumerated device differs from the bridge with these settings; empty when it is
// exactly that bridge.
std::vector<std::string> identity_problems(const EnumeratedDevice& device,
                                           const BridgeSettings& settings);

}  // namespace ballmouse::sim
