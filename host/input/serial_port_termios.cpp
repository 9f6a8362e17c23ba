// A tty through plain termios: what libserialport does not know or refuses (docs/architecture.md
// §5.2, §5.3), such as the pseudo-terminals of `ballmouse emulate`, socat and tty0tty. Such a tty
// may have no modem lines; setting DTR and RTS is then skipped.
#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "host/input/serial_backend.h"

namespace ballmouse::input::serial {

namespace {

static_assert(kBaudRate == 9600, "the termios speed below is B9600");

class TermiosBackend final : public Backend {
 public:
  explicit TermiosBackend(int fd) : fd_(fd) {}
  ~TermiosBackend() override {
    // Exclusive access is the tty's, not the descriptor's: give it up so that the port can be
    // opened again while another process (the emulator) still holds it.
    ::ioctl(fd_, TIOCNXCL);
    ::close(fd_);
  }
  TermiosBackend(const TermiosBackend&) = delete;
  TermiosBackend& operator=(const TermiosBackend&) = delete;

  std::string_view name() const override { return "termios"; }

  int set_line(const LineParameters& line) override {
    termios settings{};
    if (::tcgetattr(fd_, &settings) != 0) return errno;
    ::cfmakeraw(&settings);  // 8 data bits, no parity, no echo or translation
    settings.c_cflag |= CREAD | CLOCAL;
    settings.c_cflag &= ~(CSTOPB | CRTSCTS);
    settings.c_iflag &= ~(IXON | IXOFF | IXANY);
    if (line.stop_bits == 2) settings.c_cflag |= CSTOPB;
    if (line.flow == FlowControl::xon_xoff) settings.c_iflag |= IXON | IXOFF;
    if (line.flow == FlowControl::rts_cts) settings.c_cflag |= CRTSCTS;
    settings.c_cc[VMIN] = 0;
    settings.c_cc[VTIME] = 0;
    if (::cfsetispeed(&settings, B9600) != 0 || ::cfsetospeed(&settings, B9600) != 0) return errno;
    if (::tcsetattr(fd_, TCSANOW, &settings) != 0) return errno;

    int lines = (line.dtr ? TIOCM_DTR : 0) | (line.rts ? TIOCM_RTS : 0);
    if (lines != 0 && ::ioctl(fd_, TIOCMBIS, &lines) != 0 && errno != ENOTTY) return errno;
    return 0;
  }

  int write(std::string_view bytes) override {
    const auto deadline = std::chrono::steady_clock::now() + kWriteTimeout;
    while (!bytes.empty()) {
      const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
      if (written > 0) {
        bytes.remove_prefix(static_cast<std::size_t>(written));
        continue;
      }
      if (written < 0 && errno == EINTR) continue;
      if (written < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return errno;
      const auto left =
          std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return ETIMEDOUT;
      pollfd writable{fd_, POLLOUT, 0};
      if (::poll(&writable, 1, static_cast<int>(left.count())) < 0 && errno != EINTR) return errno;
    }
    return 0;
  }

  int read_available(std::string& out) override {
    char buffer[256];
    for (std::size_t taken = 0; taken < kReadRound;) {
      const ssize_t count = ::read(fd_, buffer, sizeof buffer);
      if (count > 0) {
        out.append(buffer, static_cast<std::size_t>(count));
        taken += static_cast<std::size_t>(count);
      } else if (count == 0 || errno == EAGAIN || errno == EWOULDBLOCK) {
        return 0;  // nothing more for now; a hang-up is the poll's to report
      } else if (errno != EINTR) {
        return errno;
      }
    }
    return 0;
  }

  int descriptor() const override { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::unique_ptr<Backend> open_termios(const std::string& name, int& code) {
  // Only a character device can be a tty; anything else is not opened at all.
  struct stat file {};
  if (::stat(name.c_str(), &file) != 0) {
    code = errno;
    return nullptr;
  }
  if (!S_ISCHR(file.st_mode)) {
    code = ENOTTY;
    return nullptr;
  }
  const int fd = ::open(name.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    code = errno;
    return nullptr;
  }
  if (!::isatty(fd) || ::ioctl(fd, TIOCEXCL) != 0) {
    code = errno;
    ::close(fd);
    return nullptr;
  }
  return std::make_unique<TermiosBackend>(fd);
}

}  // namespace ballmouse::input::serial
