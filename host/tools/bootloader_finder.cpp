#include "bootloader_finder.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

namespace ballmouse {
namespace {

namespace fs = std::filesystem;

constexpr std::chrono::milliseconds kPollPeriod{100};

fs::path root(const char* variable, const char* fallback) {
  const char* value = std::getenv(variable);
  return value && *value ? fs::path(value) : fs::path(fallback);
}

// A sysfs attribute holding a 4-digit hex number ("2341\n"); nothing when absent or malformed.
std::optional<std::uint16_t> hex_attribute(const fs::path& file) {
  std::ifstream in(file);
  std::string text;
  if (!(in >> text) || text.size() != 4) return std::nullopt;
  char* end = nullptr;
  const unsigned long value = std::strtoul(text.c_str(), &end, 16);
  if (*end != '\0') return std::nullopt;
  return static_cast<std::uint16_t>(value);
}

bool is_bootloader(const fs::path& device, const BridgeBoard& board) {
  const auto vendor = hex_attribute(device / "idVendor");
  const auto product = hex_attribute(device / "idProduct");
  if (!vendor || !product) return false;
  for (const UsbIds& ids : board.bootloader_ids) {
    if (ids.vendor == *vendor && ids.product == *product) return true;
  }
  return false;
}

// The tty an interface of the device was given ("<device>/1-2:1.0/tty/ttyACM0").
std::optional<std::string> serial_port(const fs::path& device) {
  std::error_code error;
  for (const fs::directory_entry& interface : fs::directory_iterator(device, error)) {
    const fs::path tty = interface.path() / "tty";
    if (!fs::is_directory(tty, error)) continue;
    for (const fs::directory_entry& port : fs::directory_iterator(tty, error)) {
      return (root("BALLMOUSE_DEV_ROOT", "/dev") / port.path().filename()).string();
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<WaitingBootloader> find_waiting_bootloader(const BridgeBoard& board) {
  std::error_code error;
  const fs::path devices = root("BALLMOUSE_SYSFS_ROOT", "/sys") / "bus" / "usb" / "devices";
  for (const fs::directory_entry& device : fs::directory_iterator(devices, error)) {
    if (!is_bootloader(device.path(), board)) continue;
    WaitingBootloader found{device.path().filename().string(), {}};
    if (board.bootloader != Bootloader::caterina) return found;
    // The serial port comes a moment after the device, once cdc_acm has bound.
    if (const auto port = serial_port(device.path())) {
      found.port = *port;
      return found;
    }
  }
  return std::nullopt;
}

std::optional<WaitingBootloader> wait_for_bootloader(const BridgeBoard& board,
                                                     std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto found = find_waiting_bootloader(board)) return found;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(kPollPeriod);
  }
}

}  // namespace ballmouse
