// Writing a file so that a reader sees the old contents or the new, never half of them.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ballmouse {

/// A file written in parts beside `path` that takes its place only when committed. Until then
/// `path` keeps its old contents; dropped uncommitted, it leaves nothing behind.
class ReplacementFile {
 public:
  explicit ReplacementFile(std::filesystem::path path);
  ~ReplacementFile();
  ReplacementFile(const ReplacementFile&) = delete;
  ReplacementFile& operator=(const ReplacementFile&) = delete;

  /// @return false once anything failed; error() says what, naming the file, and that the old
  ///         one is kept
  bool write(std::string_view bytes);
  /// Flushes the file to disk and renames it over `path`.
  /// @return why it failed (naming the file, and saying that the old one is kept), or empty;
  ///         on failure `path` is untouched
  std::string commit();
  const std::string& error() const { return error_; }

 private:
  // Sets error(): what failed on which path, from errno, and that `path_` is as it was.
  void fail(const char* what, const std::filesystem::path& path);

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  std::string error_;
};

/// Writes `bytes` through a ReplacementFile.
///
/// @return why it failed (naming the path), or empty; on failure path is untouched
std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace ballmouse
