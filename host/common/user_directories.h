// Where the programs keep what they remember between runs: state (ballmouse-sculpt's recovery file
// and first-run mark) in $XDG_STATE_HOME/ballmouse or ~/.local/state/ballmouse, settings (where
// the sculptor's panels are, `ballmouse serve`'s bridge settings) in $XDG_CONFIG_HOME/ballmouse or
// ~/.config/ballmouse.
#pragma once

#include <filesystem>
#include <optional>

namespace ballmouse {

/// @return the folder (not created here), or nothing when neither XDG_STATE_HOME nor HOME is set
std::optional<std::filesystem::path> user_state_directory();
/// @return the folder (not created here), or nothing when neither XDG_CONFIG_HOME nor HOME is set
std::optional<std::filesystem::path> user_config_directory();

}  // namespace ballmouse
