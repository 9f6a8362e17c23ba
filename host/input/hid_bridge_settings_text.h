// The bridge's settings (protocol/bridge_settings.h) as KEY VALUE pairs, for
// `ballmouse bridge get` and `ballmouse bridge set KEY VALUE`:
//
// | key           | values                                                                     |
// |---------------|----------------------------------------------------------------------------|
// | personality   | spacemouse-pro, generic (docs/bridge.md §1) | | pro-usb-id    | 256f:c631,
// 046d:c62b: the ID spacemouse-pro enumerates with                | | axes          | six HID axes,
// comma-separated, each x, y, z, rx, ry or rz with an optional | |               | "-": the source
// and sign of HID X, Y, Z, Rx, Ry, Rz in turn               | | sensitivity   | 0.0625 to 16, a
// multiple of 1/256                                          | | dead-zone     | 0 to 100, HID
// units of the +-350 range                                     | | dominant-axis | on, off | |
// report-period | 4 to 64 (ms)                                                               | |
// keep-alive    | on, off                                                                    |
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "protocol/bridge_settings.h"

namespace ballmouse::input {

// Every key with its value, in the order of the table above.
std::vector<std::pair<std::string, std::string>> format_bridge_settings(
    const BridgeSettings& settings);

// The keys, in the same order.
std::vector<std::string_view> bridge_setting_keys();

// What a key takes, in words: "on or off", "an integer from 0 to 100", ...
std::string bridge_setting_values(std::string_view key);

// Sets one key from its text. Returns false and says why in `error` for an unknown key or a
// value the key does not take; `settings` is unchanged then.
bool set_bridge_setting(BridgeSettings& settings, std::string_view key, std::string_view value,
                        std::string& error);

}  // namespace ballmouse::input
