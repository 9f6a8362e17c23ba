// The bridge's settings record through its feature report 0x42 (protocol/hid_reports.h,
// protocol/bridge_settings.h), and its bootloader request, feature report 0x43, on a device
// opened through a HidBackend.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "hid_backend.h"
#include "protocol/bridge_settings.h"

namespace ballmouse::input {

// The bridges among 6-DOF devices: those whose serial number says "ballmouse"
// (docs/hid-devices.md §2.8).
std::vector<HidDeviceEntry> find_bridges(std::span<const HidDeviceEntry> devices);

// GET_REPORT(Feature 0x42) and the record's checks. Returns true and fills `settings`, or false
// and says why in `error` (then `settings` is unchanged).
bool read_bridge_settings(HidDevice& device, BridgeSettings& settings, std::string& error);

// SET_REPORT(Feature 0x42) with the record of valid settings. Returns false and says why in
// `error` when the settings are invalid or the bridge refused the report.
bool write_bridge_settings(HidDevice& device, const BridgeSettings& settings, std::string& error);

// SET_REPORT(Feature 0x43) with the magic value: the bridge detaches and enters its bootloader.
// Returns false and says why in `error` when the bridge refused the report.
bool request_bridge_bootloader(HidDevice& device, std::string& error);

}  // namespace ballmouse::input
