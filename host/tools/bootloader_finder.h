// Finds a board's bootloader on USB through sysfs: the USB device with one of the
// bootloader's VID:PIDs, and for Caterina the serial port its CDC interface got. The roots are
// BALLMOUSE_SYSFS_ROOT (default /sys) and BALLMOUSE_DEV_ROOT (default /dev), so that tests can
// stand a bootloader up where the system has none.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "bridge_boards.h"

namespace ballmouse {

struct WaitingBootloader {
  std::string usb_device;  // the sysfs name, "1-2"
  std::string port;        // Caterina's serial port; empty for the others
};

std::optional<WaitingBootloader> find_waiting_bootloader(const BridgeBoard& board);
// Polls find_waiting_bootloader until it finds one or `timeout` has passed.
std::optional<WaitingBootloader> wait_for_bootloader(const BridgeBoard& board,
                                                     std::chrono::milliseconds timeout);

}  // namespace ballmouse
