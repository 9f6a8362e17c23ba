#include "host/app/state_directory.h"

#include <cstdlib>

namespace ballmouse::app {

std::optional<std::filesystem::path> user_state_directory() {
  // The XDG base directory specification ignores relative values.
  if (const char* state = std::getenv("XDG_STATE_HOME");
      state != nullptr && std::filesystem::path(state).is_absolute())
    return std::filesystem::path(state) / "ballmouse";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".local" / "state" / "ballmouse";
  return std::nullopt;
}

}  // namespace ballmouse::app
