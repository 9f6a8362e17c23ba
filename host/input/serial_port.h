// A serial port, with the line settings of the three families (docs/protocols.md §1.1, §2.1,
// 3.1). Real ports go through libserialport; any other tty, and one that libserialport refuses
// because a modem-line ioctl answers ENOTTY (a pseudo-terminal from `ballmouse emulate`, socat or
// tty0tty; some USB-serial drivers: docs/architecture.md §5.3), through plain termios, with the
// same settings and no modem lines where it has none. Failures return false and leave the reason,
// as the OS gave it, in last_error(); the serial source turns it into an error event naming the
// port.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "protocol/prober.h"

namespace ballmouse::input {

namespace serial {
class Backend;
}

class SerialPort {
 public:
  SerialPort();
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `name` (/dev/ttyUSB0, a symlink to a port such as /dev/serial/by-id/..., or any other
  // tty such as a pty) for reading and writing, at 9600 8N1 with no flow control until
  // set_line() says otherwise.
  bool open(const std::string& name);
  void close();
  bool is_open() const { return backend_ != nullptr; }
  // "libserialport" or "termios": the way open() chose; empty while closed.
  std::string_view backend_name() const;

  // 9600 baud throughout (docs/protocols.md §8.4); the framing, flow control and the DTR/RTS
  // levels are the family's.
  bool set_line(LineSetting line);

  // Writes all of `bytes`, waiting at most 100 ms for the driver to take them.
  bool write(std::string_view bytes);
  // Appends whatever is waiting, without blocking. 0 bytes is not an error.
  bool read_available(std::string& out);

  // The file descriptor to poll for input; -1 while closed.
  int descriptor() const;

  const std::string& last_error() const { return error_; }

 private:
  bool fail(std::string what);

  std::unique_ptr<serial::Backend> backend_;
  std::string error_;
};

}  // namespace ballmouse::input
