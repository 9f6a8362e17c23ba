// Reads the report descriptor of a Linux hidraw node without hidapi, which has no call for it
// before 0.14 (docs/hid-devices.md §6.2, §7): first the sysfs copy under the node's device
// directory (readable by anyone, and the kernel's copy after its fix-ups), then the HIDIOCGRDESC
// ioctl on the node. Elsewhere, and for paths that are no hidraw nodes, there is nothing to read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ballmouse::input {

// `sysfs_root` is "/sys" outside tests.
std::optional<std::vector<std::uint8_t>> read_hidraw_descriptor(
    const std::string& device_path, const std::filesystem::path& sysfs_root = "/sys");

}  // namespace ballmouse::input
