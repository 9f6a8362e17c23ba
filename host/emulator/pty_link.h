// A pseudo-terminal made with openpty() (not socat: serial programs lose their first bytes
// through a socat pair, docs/architecture.md §5.4), with an optional symlink to its slave side.
#pragma once

#include <filesystem>
#include <string>

namespace ballmouse::emulator {

class PtyLink {
 public:
  // Throws std::system_error when no pty can be had.
  PtyLink();
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  int master_fd() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }

  // Makes `link` a symlink to the slave, replacing an existing symlink (never a regular file);
  // the symlink is removed again when the PtyLink goes away. Throws std::system_error.
  void link_at(const std::filesystem::path& link);

 private:
  int master_ = -1;
  // Held open so the master never reads EIO while no serial program has the port open.
  int slave_ = -1;
  std::string slave_path_;
  std::filesystem::path link_;
};

}  // namespace ballmouse::emulator
