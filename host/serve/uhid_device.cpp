#include "host/serve/uhid_device.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ballmouse::serve {

UhidDevice::~UhidDevice() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<UhidDevice> UhidDevice::open(const std::string& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd >= 0) return std::optional<UhidDevice>(std::in_place, fd);
  const int code = errno;
  error = "cannot open " + path + ": " + std::strerror(code);
  if (code == ENOENT || code == ENODEV || code == ENXIO) {
    error +=
        " (this kernel has no uhid: load the module with `modprobe uhid`, or build the kernel "
        "with CONFIG_UHID)";
  } else if (code == EACCES || code == EPERM) {
    error +=
        " (run as root, or install ballmouse's udev rule and systemd unit "
        "ballmouse-serve@.service, which give the service alone access to it)";
  }
  return std::nullopt;
}

bool UhidDevice::write_event(const std::vector<std::uint8_t>& event) {
  for (;;) {
    const ssize_t written = ::write(fd_, event.data(), event.size());
    if (written == static_cast<ssize_t>(event.size())) return true;
    if (written < 0 && errno == EINTR) continue;
    error_ = written < 0 ? std::strerror(errno) : "short write";
    return false;
  }
}

bool UhidDevice::create(const UhidIdentity& identity) {
  const std::optional<std::vector<std::uint8_t>> event = encode_create2(identity);
  if (!event) {
    error_ = "the device's name, serial number or descriptor is too long for uhid";
    return false;
  }
  return write_event(*event);
}

bool UhidDevice::destroy() {
  return write_event(encode_destroy());
}

bool UhidDevice::send_input(std::span<const std::uint8_t> report) {
  return write_event(encode_input2(report));
}

bool UhidDevice::reply_get_report(std::uint32_t id,
                                  std::optional<std::vector<std::uint8_t>> report) {
  if (!report) return write_event(encode_get_report_reply(id, EIO, {}));
  return write_event(encode_get_report_reply(id, 0, *report));
}

bool UhidDevice::reply_set_report(std::uint32_t id, bool accepted) {
  return write_event(encode_set_report_reply(id, accepted ? 0 : EIO));
}

std::optional<UhidRequest> UhidDevice::read_request() {
  buffer_.resize(uhid_event_size());
  for (;;) {
    const ssize_t got = ::read(fd_, buffer_.data(), buffer_.size());
    if (got > 0) {
      return decode_request(std::span(buffer_.data(), static_cast<std::size_t>(got)));
    }
    if (got < 0 && errno == EINTR) continue;
    error_ = got < 0 ? std::strerror(errno) : "/dev/uhid was closed";
    return std::nullopt;
  }
}

}  // namespace ballmouse::serve
