// A virtual HID device through /dev/uhid: the file opened, the device created with an identity
// (uhid_events.h), reports written, the kernel's requests read. Closing the file destroys the
// device. Failures say what happened and what to do, in words a user acts on.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "host/serve/uhid_events.h"

namespace ballmouse::serve {

class UhidDevice {
 public:
  // Takes an open descriptor (tests pass one end of a socketpair).
  explicit UhidDevice(int fd) : fd_(fd) {}
  ~UhidDevice();
  UhidDevice(const UhidDevice&) = delete;
  UhidDevice& operator=(const UhidDevice&) = delete;

  // Opens `path` (/dev/uhid) for reading and writing, or nothing with the reason in `error`.
  static std::optional<UhidDevice> open(const std::string& path, std::string& error);
  UhidDevice(UhidDevice&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  UhidDevice& operator=(UhidDevice&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }

  int descriptor() const { return fd_; }

  // Each writes one event; false with the OS reason in error().
  bool create(const UhidIdentity& identity);
  bool destroy();
  bool send_input(std::span<const std::uint8_t> report);
  bool reply_get_report(std::uint32_t id, std::optional<std::vector<std::uint8_t>> report);
  bool reply_set_report(std::uint32_t id, bool accepted);

  // Reads one request (blocks unless the descriptor has polled readable); nothing on failure.
  std::optional<UhidRequest> read_request();

  const std::string& error() const { return error_; }

 private:
  bool write_event(const std::vector<std::uint8_t>& event);

  int fd_ = -1;
  std::string error_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace ballmouse::serve
