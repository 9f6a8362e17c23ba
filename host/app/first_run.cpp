#include "host/app/first_run.h"

#include <fstream>

namespace ballmouse::app {

bool first_interactive_start(const std::filesystem::path& state_directory) {
  const std::filesystem::path marker = state_directory / "help-shown";
  std::error_code error;
  if (std::filesystem::exists(marker, error)) return false;
  std::filesystem::create_directories(state_directory, error);
  std::ofstream{marker} << "The how-to help was shown on the first start.\n";
  return true;
}

}  // namespace ballmouse::app
