// The HID backend on hidapi (the hidraw backend on Linux: docs/hid-devices.md §7). Programs link
// hidapi; the bridge test links the simulated bridge's test-only hidapi in its place.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hid_backend.h"

namespace ballmouse::input {

using HidDescriptorReader =
    std::function<std::optional<std::vector<std::uint8_t>>(const HidDeviceEntry& entry)>;

// Calls hid_init() now and hid_exit() when destroyed: have one at a time. A device's report
// descriptor comes from `read_descriptor` (read_hidraw_descriptor() of its path when empty) and,
// built against hidapi 0.14 or later, from hid_get_report_descriptor() when that has none.
std::unique_ptr<HidBackend> make_hidapi_backend(HidDescriptorReader read_descriptor = {});

}  // namespace ballmouse::input
