// What the SerialPort tests of both backends do with a pty: name it through a symlink, check the
// families' line settings as the tty reports them, and send bytes both ways between the port and
// the pty's master.
#pragma once

#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

#include "host/emulator/pty_link.h"
#include "host/input/serial_port.h"

namespace ballmouse::input::test {

// A symlink to the pty in the temporary folder, as `ballmouse emulate --link` makes one; the
// PtyLink removes it again.
inline std::string link_to(emulator::PtyLink& pty, const std::string& name) {
  const auto link = std::filesystem::temp_directory_path() /
                    ("ballmouse-" + name + "-" + std::to_string(getpid()));
  pty.link_at(link);
  return link.string();
}

struct ExpectedLine {
  LineSetting line;
  bool two_stop_bits;
  bool xon_xoff;
  bool rts_cts;
};

// docs/protocols.md §1.1, §2.1, §3.1; the SpaceOrb's last, so the port is left without flow
// control.
inline void expect_family_lines(SerialPort& port) {
  for (const ExpectedLine& expected :
       {ExpectedLine{LineSetting::spaceball_8n1_xonxoff, false, true, false},
        ExpectedLine{LineSetting::magellan_8n2_rtscts, true, false, true},
        ExpectedLine{LineSetting::spaceorb_8n1_powered, false, false, false}}) {
    ASSERT_TRUE(port.set_line(expected.line)) << port.last_error();
    termios settings{};
    ASSERT_EQ(tcgetattr(port.descriptor(), &settings), 0);
    EXPECT_EQ(cfgetospeed(&settings), speed_t{B9600});
    EXPECT_EQ(cfgetispeed(&settings), speed_t{B9600});
    EXPECT_EQ(settings.c_cflag & (CSIZE | PARENB), tcflag_t{CS8});
    EXPECT_EQ((settings.c_cflag & CSTOPB) != 0, expected.two_stop_bits);
    EXPECT_EQ((settings.c_iflag & IXON) != 0, expected.xon_xoff);
    EXPECT_EQ((settings.c_iflag & IXOFF) != 0, expected.xon_xoff);
    EXPECT_EQ((settings.c_cflag & CRTSCTS) != 0, expected.rts_cts);
    EXPECT_EQ(settings.c_lflag & (ICANON | ECHO | ISIG), tcflag_t{0});
  }
}

// Reads from `fd` until `length` bytes came or a second passed.
inline std::string read_from(int fd, std::size_t length,
                             const std::function<bool(std::string&)>& read_some) {
  std::string received;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (received.size() < length && std::chrono::steady_clock::now() < deadline) {
    pollfd readable{fd, POLLIN, 0};
    if (poll(&readable, 1, 100) > 0 && !read_some(received)) break;
  }
  return received;
}

inline void expect_bytes_both_ways(SerialPort& port, int master) {
  const std::string to_device = "to the device";
  ASSERT_TRUE(port.write(to_device)) << port.last_error();
  EXPECT_EQ(read_from(master, to_device.size(),
                      [master](std::string& out) {
                        char buffer[64];
                        const ssize_t count = read(master, buffer, sizeof buffer);
                        if (count > 0) out.append(buffer, static_cast<std::size_t>(count));
                        return count >= 0;
                      }),
            to_device);

  const std::string to_host = "to the host";
  ASSERT_EQ(write(master, to_host.data(), to_host.size()), static_cast<ssize_t>(to_host.size()));
  EXPECT_EQ(read_from(port.descriptor(), to_host.size(),
                      [&port](std::string& out) { return port.read_available(out); }),
            to_host);
  std::string nothing;
  EXPECT_TRUE(port.read_available(nothing)) << "nothing waiting is no error";
  EXPECT_EQ(nothing, "");
}

}  // namespace ballmouse::input::test
