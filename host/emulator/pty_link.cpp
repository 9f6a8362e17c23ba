#include "pty_link.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace ballmouse::emulator {

namespace {

std::system_error os_error(const std::string& what) {
  return std::system_error(errno, std::generic_category(), what);
}

}  // namespace

PtyLink::PtyLink() {
  char name[256] = {};
  if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0) throw os_error("openpty");
  slave_path_ = name;
  // Raw from the start: with the default ECHO the slave would send the host's own bytes back
  // to the device before the serial program has set its line up.
  termios settings{};
  tcgetattr(slave_, &settings);
  cfmakeraw(&settings);
  cfsetspeed(&settings, B9600);
  tcsetattr(slave_, TCSANOW, &settings);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
}

PtyLink::~PtyLink() {
  if (!link_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(link_, ignored);
  }
  close(slave_);
  close(master_);
}

void PtyLink::link_at(const std::filesystem::path& link) {
  std::error_code error;
  const auto status = std::filesystem::symlink_status(link, error);
  if (std::filesystem::exists(status)) {
    if (!std::filesystem::is_symlink(status)) {
      throw std::system_error(std::make_error_code(std::errc::file_exists),
                              link.string() + " exists and is not a symlink");
    }
    std::filesystem::remove(link);
  }
  std::filesystem::create_symlink(slave_path_, link);
  link_ = link;
}

}  // namespace ballmouse::emulator
