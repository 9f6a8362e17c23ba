// A serial port through libserialport, with the line settings of the three families
// (serial-protocols.md 1.1, 2.1, 3.1). Failures return false and leave the reason, as the OS
// gave it, in last_error(); the serial source turns it into an error event naming the port.
#pragma once

#include <string>
#include <string_view>

#include "protocol/prober.h"

struct sp_port;

namespace ballmouse::input {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `name` (/dev/ttyUSB0, or a symlink to a port such as /dev/serial/by-id/...) for
  // reading and writing, at 9600 8N1 with no flow control until set_line() says otherwise.
  bool open(const std::string& name);
  void close();
  bool is_open() const { return port_ != nullptr; }

  // 9600 baud throughout (serial-protocols.md 8.4); the framing, flow control and the DTR/RTS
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

  sp_port* port_ = nullptr;
  std::string error_;
};

}  // namespace ballmouse::input
