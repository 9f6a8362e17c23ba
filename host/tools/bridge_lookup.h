// The one bridge a `ballmouse bridge` verb talks to: the HID 6-DOF device whose serial number
// starts with "ballmouse" (docs/hid-devices.md §2.8), or the one at --path when there are several.
#pragma once

#include <memory>
#include <string>

#include "host/input/hid_backend.h"

namespace ballmouse {

// What the `bridge` verbs start their messages with.
inline constexpr const char* kBridgePrefix = "ballmouse bridge: ";

// The bridge, opened, with its entry in `chosen`; nullptr after saying why not on stderr.
std::unique_ptr<input::HidDevice> open_bridge(input::HidBackend& backend, const std::string& path,
                                              input::HidDeviceEntry& chosen);

}  // namespace ballmouse
