// The first interactive start shows the how-to help once; a marker in the state folder
// remembers that it was shown.
#pragma once

#include <filesystem>

namespace ballmouse::app {

/// Whether this is the first interactive start; marks it as seen, so the next one is not.
bool first_interactive_start(const std::filesystem::path& state_directory);

}  // namespace ballmouse::app
