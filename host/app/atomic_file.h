// Writing a whole file so that a reader sees the old contents or the new, never half of them.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ballmouse::app {

/// Writes a temporary file beside path, flushes it to disk and renames it over path.
///
/// @return why it failed (naming the path), or empty; on failure path is untouched
std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace ballmouse::app
