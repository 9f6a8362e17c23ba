#include "host/app/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ballmouse::app {
namespace {

std::string system_error(const std::string& what, const std::filesystem::path& path) {
  return "cannot " + what + " '" + path.string() + "': " + std::strerror(errno);
}

std::string write_and_flush(int fd, const std::filesystem::path& path, std::string_view bytes) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return system_error("write", path);
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) return system_error("flush", path);
  return {};
}

}  // namespace

std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::path temporary = path;
  temporary.replace_filename("." + path.filename().string() + ".writing-" +
                             std::to_string(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return system_error("create", temporary);
  std::string error = write_and_flush(fd, temporary, bytes);
  if (::close(fd) != 0 && error.empty()) error = system_error("close", temporary);
  if (error.empty() && ::rename(temporary.c_str(), path.c_str()) != 0)
    error = system_error("replace", path);
  if (!error.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  }
  return error;
}

}  // namespace ballmouse::app
