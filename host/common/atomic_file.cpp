#include "host/common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ballmouse {
namespace {

std::string system_error(const std::string& what, const std::filesystem::path& path) {
  return "cannot " + what + " '" + path.string() + "': " + std::strerror(errno);
}

// The end of a failure's message: the user must know that the file they had is still there.
std::string what_is_left(const std::filesystem::path& path) {
  std::error_code ignored;
  return std::filesystem::exists(path, ignored)
             ? "; the old '" + path.filename().string() + "' is kept as it was"
             : "; nothing was written";
}

}  // namespace

ReplacementFile::ReplacementFile(std::filesystem::path path) : path_(std::move(path)) {
  temporary_ = path_;
  temporary_.replace_filename("." + path_.filename().string() + ".writing-" +
                              std::to_string(::getpid()));
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("create", temporary_);
}

ReplacementFile::~ReplacementFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void ReplacementFile::fail(const char* what, const std::filesystem::path& path) {
  error_ = system_error(what, path);  // before anything else can change errno
  error_ += what_is_left(path_);
}

bool ReplacementFile::write(std::string_view bytes) {
  while (error_.empty() && !bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write", temporary_);
    if (n > 0) bytes.remove_prefix(static_cast<size_t>(n));
  }
  return error_.empty();
}

std::string ReplacementFile::commit() {
  if (fd_ < 0) return error_;
  if (error_.empty() && ::fsync(fd_) != 0) fail("flush", temporary_);
  const int closed = ::close(fd_);
  fd_ = -1;
  if (error_.empty() && closed != 0) fail("close", temporary_);
  if (error_.empty() && ::rename(temporary_.c_str(), path_.c_str()) != 0) fail("replace", path_);
  if (!error_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
  return error_;
}

std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  ReplacementFile file(path);
  file.write(bytes);
  return file.commit();
}

}  // namespace ballmouse
