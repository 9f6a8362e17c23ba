#include "hid_descriptor_reader.h"

#include <fstream>
#include <iterator>

#if defined(__linux__)
#include <fcntl.h>
#include <linux/hidraw.h>
#include <sys/ioctl.h>
#include <unistd.h>
#endif

namespace ballmouse::input {
namespace {

std::optional<std::vector<std::uint8_t>> read_sysfs_descriptor(
    const std::filesystem::path& sysfs_root, const std::string& node) {
  std::ifstream file(sysfs_root / "class" / "hidraw" / node / "device" / "report_descriptor",
                     std::ios::binary);
  if (!file) return std::nullopt;
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(file),
                                  std::istreambuf_iterator<char>()};
  if (file.bad() || bytes.empty()) return std::nullopt;
  return bytes;
}

#if defined(__linux__)
std::optional<std::vector<std::uint8_t>> read_ioctl_descriptor(const std::string& device_path) {
  const int fd = ::open(device_path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::vector<std::uint8_t>> bytes;
  int size = 0;
  hidraw_report_descriptor descriptor{};
  if (::ioctl(fd, HIDIOCGRDESCSIZE, &size) == 0 && size > 0 && size <= HID_MAX_DESCRIPTOR_SIZE) {
    descriptor.size = static_cast<__u32>(size);
    if (::ioctl(fd, HIDIOCGRDESC, &descriptor) == 0) {
      bytes.emplace(descriptor.value, descriptor.value + descriptor.size);
    }
  }
  ::close(fd);
  return bytes;
}
#endif

}  // namespace

std::optional<std::vector<std::uint8_t>> read_hidraw_descriptor(
    const std::string& device_path, const std::filesystem::path& sysfs_root) {
  const std::string node = std::filesystem::path(device_path).filename().string();
  if (!node.starts_with("hidraw")) return std::nullopt;
  if (auto bytes = read_sysfs_descriptor(sysfs_root, node)) return bytes;
#if defined(__linux__)
  return read_ioctl_descriptor(device_path);
#else
  return std::nullopt;
#endif
}

}  // namespace ballmouse::input
