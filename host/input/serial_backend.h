// Internal to host/input: the two ways SerialPort (serial_port.h) drives a port. libserialport
// for the serial ports it knows (serial_port.cpp), plain termios for any other tty and for those
// libserialport refuses because a modem-line ioctl answers ENOTTY (serial_port_termios.cpp).
// Both read the families' line settings from one table, line_parameters().
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "protocol/prober.h"

namespace ballmouse::input::serial {

// 9600 baud throughout (docs/protocols.md §8.4).
constexpr int kBaudRate = 9600;
// How long a write may wait for the driver to take its bytes.
constexpr std::chrono::milliseconds kWriteTimeout{100};
// The most one read_available() takes: a device that sends faster than the session decodes
// (a flood of garbage on a pty) then waits in the driver's buffer instead of growing ours.
constexpr std::size_t kReadRound = 4096;

enum class FlowControl : std::uint8_t { none, xon_xoff, rts_cts };

// One family's framing and control lines (docs/protocols.md §1.1, §2.1, §3.1); 8 data bits and
// no parity for all. A line that is not asserted here is left as the driver has it (RTS under
// RTS/CTS flow control is the driver's to drive).
struct LineParameters {
  LineSetting line;
  std::uint8_t stop_bits;
  FlowControl flow;
  bool rts;  // assert RTS
  bool dtr;  // assert DTR
};

const LineParameters& line_parameters(LineSetting line);

// An open port. Each operation returns 0 or the errno that stopped it; the port stays open
// until the backend is destroyed.
class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view name() const = 0;
  virtual int set_line(const LineParameters& line) = 0;
  // All of `bytes`, or ETIMEDOUT when the driver did not take them within kWriteTimeout.
  virtual int write(std::string_view bytes) = 0;
  // Appends what is waiting, up to kReadRound bytes, without blocking.
  virtual int read_available(std::string& out) = 0;
  virtual int descriptor() const = 0;
};

// Opens the tty `name` through termios, or returns nullptr with the errno in `code` (ENOTTY for
// a file that is no tty).
std::unique_ptr<Backend> open_termios(const std::string& name, int& code);

}  // namespace ballmouse::input::serial
