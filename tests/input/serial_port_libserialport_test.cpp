// SerialPort's libserialport path against the emulator's pty. A pty answers ENOTTY to the
// modem-line ioctls, so libserialport opens it only with libpty_ioctl_shim.so preloaded
// (docs/architecture.md §5.3), as ctest runs this program; without the shim the port takes the
// termios path (serial_port_test.cpp). The one test that preloads anything: it is no user-facing
// command. The line settings are libserialport's to make and are not checked here (on a pty,
// libserialport 0.1.1 leaves CRTSCTS clear for the Magellan's RTS/CTS; the termios path sets it).
#include <gtest/gtest.h>

#include <cstdlib>

#include "host/emulator/pty_link.h"
#include "host/input/serial_port.h"
#include "input/serial_port_checks.h"

namespace ballmouse::input {
namespace {

bool shim_loaded() {
  const char* preload = std::getenv("LD_PRELOAD");
  return preload != nullptr && std::string(preload).find("pty_ioctl_shim") != std::string::npos;
}

TEST(SerialPortWithModemLines, PtyOpensThroughLibserialport) {
  ASSERT_TRUE(shim_loaded()) << "run with LD_PRELOAD=<build>/tests/libpty_ioctl_shim.so";
  emulator::PtyLink pty;
  SerialPort port;
  ASSERT_TRUE(port.open(test::link_to(pty, "port-sp"))) << port.last_error();
  EXPECT_EQ(port.backend_name(), "libserialport");
  ASSERT_TRUE(port.set_line(LineSetting::magellan_8n2_rtscts)) << port.last_error();
  ASSERT_TRUE(port.set_line(LineSetting::spaceorb_8n1_powered)) << port.last_error();
  test::expect_bytes_both_ways(port, pty.master_fd());
}

}  // namespace
}  // namespace ballmouse::input
