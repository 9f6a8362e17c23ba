// Test-only LD_PRELOAD library: a pseudo-terminal has no modem lines, so libserialport's
// sp_open() fails on its TIOCMGET (docs/architecture.md §5.3). Where the real ioctl() says ENOTTY
// to one of the four modem-line requests, this answers from a fake set of lines (CTS, DSR and CD
// asserted), so the real libserialport path runs against the emulator's pty.
#include <dlfcn.h>
#include <sys/ioctl.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>

namespace {

using IoctlFunction = int (*)(int, unsigned long, ...);

std::atomic<int> modem_lines{TIOCM_CTS | TIOCM_DSR | TIOCM_CAR};

IoctlFunction real_ioctl() {
  static const auto function = reinterpret_cast<IoctlFunction>(dlsym(RTLD_NEXT, "ioctl"));
  return function;
}

bool emulate(unsigned long request, int* lines) {
  switch (request) {
    case TIOCMGET:
      *lines = modem_lines;
      return true;
    case TIOCMSET:
      modem_lines = *lines;
      return true;
    case TIOCMBIS:
      modem_lines |= *lines;
      return true;
    case TIOCMBIC:
      modem_lines &= ~*lines;
      return true;
    default:
      return false;
  }
}

}  // namespace

extern "C" int ioctl(int fd, unsigned long request, ...) noexcept {
  va_list arguments;
  va_start(arguments, request);
  void* argument = va_arg(arguments, void*);
  va_end(arguments);
  const int result = real_ioctl()(fd, request, argument);
  if (result == -1 && errno == ENOTTY && emulate(request, static_cast<int*>(argument))) return 0;
  return result;
}
