// What `ballmouse devices` shows for HID, and how every HID user finds a device's layout: the
// report descriptor when it can be had and parses, the VID:PID table otherwise
// (docs/hid-devices.md §6.2).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "hid_backend.h"
#include "hid_layout.h"
#include "protocol/bridge_settings.h"

namespace ballmouse::input {

// The layout of one device. A malformed descriptor falls back to the table too; then
// `descriptor_problem` says what was wrong with it, and stays empty otherwise.
HidLayout device_layout(HidBackend& backend, const HidDeviceEntry& entry,
                        std::string& descriptor_problem);

struct HidSurveyEntry {
  HidDeviceEntry entry;
  HidLayout layout;
  std::string descriptor_problem;
  HidOpenError access = HidOpenError::none;  // none: this user can open it
  std::string access_problem;                // the open's message otherwise
};

// Every 6-DOF device (select_6dof_devices) that declares axes (docs/hid-devices.md §6.1), each
// opened once and closed again to learn whether it can be: a hidraw node without the udev rule
// answers "permission denied: install the udev rule" (docs/hid-devices.md §9).
std::vector<HidSurveyEntry> survey_hid_devices(HidBackend& backend,
                                               std::span<const UsbId> extra_ids = {});

}  // namespace ballmouse::input
