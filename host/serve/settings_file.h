// Where `ballmouse serve` keeps the bridge's settings instead of EEPROM: a text file of KEY VALUE
// lines, the keys and values of `ballmouse bridge get` (host/input/hid_bridge_settings_text.h),
// with # comments. A file that does not exist holds the defaults; one that cannot be read fully
// is an error, never silently replaced. Saves are atomic (host/common/atomic_file.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "protocol/bridge_settings.h"

namespace ballmouse::serve {

// $XDG_CONFIG_HOME/ballmouse/serve-NAME.conf (~/.config when unset), NAME the port's file name,
// so that each port served keeps its own; empty when neither XDG_CONFIG_HOME nor HOME is set.
std::filesystem::path default_settings_path(const std::string& port);

// The settings, or nothing with the reason (naming the file and line) in `error`.
std::optional<BridgeSettings> load_settings(const std::filesystem::path& path, std::string& error);

// Creates the folder when needed. Returns why it failed, or empty.
std::string save_settings(const std::filesystem::path& path, const BridgeSettings& settings);

}  // namespace ballmouse::serve
