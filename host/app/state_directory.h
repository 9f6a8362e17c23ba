// Where ballmouse-sculpt keeps what it remembers between runs: $XDG_STATE_HOME/ballmouse, or
// ~/.local/state/ballmouse.
#pragma once

#include <filesystem>
#include <optional>

namespace ballmouse::app {

/// @return the folder (not created here), or nothing when neither XDG_STATE_HOME nor HOME is set
std::optional<std::filesystem::path> user_state_directory();

}  // namespace ballmouse::app
