#include "host/common/user_directories.h"

#include <cstdlib>

namespace ballmouse {
namespace {

// $variable/ballmouse, or ~/fallback/ballmouse.
std::optional<std::filesystem::path> xdg_directory(const char* variable,
                                                   const std::filesystem::path& fallback) {
  // The XDG base directory specification ignores relative values.
  if (const char* set = std::getenv(variable);
      set != nullptr && std::filesystem::path(set).is_absolute())
    return std::filesystem::path(set) / "ballmouse";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / fallback / "ballmouse";
  return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> user_state_directory() {
  return xdg_directory("XDG_STATE_HOME", std::filesystem::path(".local") / "state");
}

std::optional<std::filesystem::path> user_config_directory() {
  return xdg_directory("XDG_CONFIG_HOME", ".config");
}

}  // namespace ballmouse
