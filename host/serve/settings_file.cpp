#include "host/serve/settings_file.h"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "host/common/atomic_file.h"
#include "host/common/user_directories.h"
#include "host/input/hid_bridge_settings_text.h"

namespace ballmouse::serve {

std::filesystem::path default_settings_path(const std::string& port) {
  const std::optional<std::filesystem::path> directory = user_config_directory();
  if (!directory) return {};
  return *directory / ("serve-" + std::filesystem::path(port).filename().string() + ".conf");
}

std::optional<BridgeSettings> load_settings(const std::filesystem::path& path, std::string& error) {
  BridgeSettings settings = default_bridge_settings();
  std::error_code exists_error;
  if (!std::filesystem::exists(path, exists_error) && !exists_error) return settings;
  std::ifstream file(path);
  if (!file) {
    error = path.string() + ": cannot read: " + std::system_category().message(errno);
    return std::nullopt;
  }
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    std::istringstream words(line.substr(start));
    std::string key, value, extra;
    words >> key >> value;
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    if (value.empty() || words >> extra) {
      error = where + "expected KEY VALUE, got \"" + line + "\"";
      return std::nullopt;
    }
    std::string why;
    if (!input::set_bridge_setting(settings, key, value, why)) {
      error = where + why;
      return std::nullopt;
    }
  }
  if (file.bad()) {
    error = path.string() + ": cannot read: " + std::system_category().message(errno);
    return std::nullopt;
  }
  return settings;
}

std::string save_settings(const std::filesystem::path& path, const BridgeSettings& settings) {
  std::error_code made;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), made);
  if (made) return path.parent_path().string() + ": cannot create: " + made.message();
  std::string text =
      "# The bridge settings of `ballmouse serve`; `ballmouse bridge set` changes them.\n";
  for (const auto& [key, value] : input::format_bridge_settings(settings))
    text += key + " " + value + "\n";
  return write_file_atomically(path, text);
}

}  // namespace ballmouse::serve
