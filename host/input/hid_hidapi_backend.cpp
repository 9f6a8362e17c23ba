#include "hid_hidapi_backend.h"

#include <hidapi/hidapi.h>
#include <unistd.h>

#include <cerrno>
#include <cwchar>

#include "hid_descriptor_reader.h"

namespace ballmouse::input {
namespace {

// hidapi 0.14 added hid_get_report_descriptor (docs/hid-devices.md §6.2).
#if defined(HID_API_VERSION) && HID_API_VERSION >= HID_API_MAKE_VERSION(0, 14, 0)
#define BALLMOUSE_HIDAPI_HAS_REPORT_DESCRIPTOR 1
#else
#define BALLMOUSE_HIDAPI_HAS_REPORT_DESCRIPTOR 0
#endif

// hidapi's strings are wide; ours are UTF-8.
std::string utf8(const wchar_t* text) {
  std::string out;
  if (text == nullptr) return out;
  for (; *text != L'\0'; ++text) {
    const auto code = static_cast<std::uint32_t>(*text);
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | code >> 6);
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | code >> 12);
      out += static_cast<char>(0x80 | (code >> 6 & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | code >> 18);
      out += static_cast<char>(0x80 | (code >> 12 & 0x3F));
      out += static_cast<char>(0x80 | (code >> 6 & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }
  return out;
}

class HidapiDevice : public HidDevice {
 public:
  explicit HidapiDevice(hid_device* device) : device_(device) {}
  ~HidapiDevice() override { hid_close(device_); }
  HidapiDevice(const HidapiDevice&) = delete;
  HidapiDevice& operator=(const HidapiDevice&) = delete;

  int read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    errno = 0;
    const int length = hid_read_timeout(device_, buffer.data(), buffer.size(), timeout_ms);
    // A signal (Ctrl-C on `ballmouse monitor`) interrupts the wait; the device is still there.
    if (length < 0 && errno == EINTR) return 0;
    return length;
  }
  int get_feature_report(std::span<std::uint8_t> report) override {
    return hid_get_feature_report(device_, report.data(), report.size());
  }
  int send_feature_report(std::span<const std::uint8_t> report) override {
    return hid_send_feature_report(device_, report.data(), report.size());
  }

 private:
  hid_device* device_;
};

constexpr const char* kPermissionDenied =
    "permission denied: install the udev rule (70-ballmouse.rules, see README \"Permissions\")";

// hidapi says only that the open failed; the node itself says why (docs/hid-devices.md §9).
HidOpenResult open_failure(const std::string& path) {
  HidOpenResult result;
  if (!path.empty() && path.front() == '/' && ::access(path.c_str(), R_OK | W_OK) != 0) {
    if (errno == EACCES || errno == EPERM) {
      result.error = HidOpenError::permission_denied;
      result.message = kPermissionDenied;
      return result;
    }
    if (errno == ENOENT) {
      result.error = HidOpenError::not_found;
      result.message = path + " is not there";
      return result;
    }
  }
  result.error = HidOpenError::failed;
  result.message = "cannot open " + path;
  const std::string reason = utf8(hid_error(nullptr));
  if (!reason.empty()) result.message += ": " + reason;
  return result;
}

class HidapiBackend : public HidBackend {
 public:
  explicit HidapiBackend(HidDescriptorReader read_descriptor)
      : read_descriptor_(std::move(read_descriptor)), initialised_(hid_init() == 0) {}
  ~HidapiBackend() override {
    if (initialised_) hid_exit();
  }
  HidapiBackend(const HidapiBackend&) = delete;
  HidapiBackend& operator=(const HidapiBackend&) = delete;

  std::vector<HidDeviceEntry> enumerate() override {
    std::vector<HidDeviceEntry> entries;
    if (!initialised_) return entries;
    hid_device_info* list = hid_enumerate(0, 0);
    for (const hid_device_info* info = list; info != nullptr; info = info->next) {
      HidDeviceEntry entry;
      entry.path = info->path != nullptr ? info->path : "";
      entry.vendor_id = info->vendor_id;
      entry.product_id = info->product_id;
      entry.release = info->release_number;
      entry.usage_page = info->usage_page;
      entry.usage = info->usage;
      entry.interface_number = info->interface_number;
      entry.manufacturer = utf8(info->manufacturer_string);
      entry.product = utf8(info->product_string);
      entry.serial_number = utf8(info->serial_number);
      entries.push_back(std::move(entry));
    }
    hid_free_enumeration(list);
    return entries;
  }

  HidOpenResult open(const std::string& path) override {
    if (!initialised_) return HidOpenResult{nullptr, HidOpenError::failed, "hid_init failed"};
    hid_device* device = hid_open_path(path.c_str());
    if (device == nullptr) return open_failure(path);
    return HidOpenResult{std::make_unique<HidapiDevice>(device), HidOpenError::none, {}};
  }

  std::optional<std::vector<std::uint8_t>> report_descriptor(const HidDeviceEntry& entry) override {
    std::optional<std::vector<std::uint8_t>> bytes =
        read_descriptor_ ? read_descriptor_(entry) : read_hidraw_descriptor(entry.path);
#if BALLMOUSE_HIDAPI_HAS_REPORT_DESCRIPTOR
    if (!bytes && initialised_) {
      if (hid_device* device = hid_open_path(entry.path.c_str())) {
        std::vector<std::uint8_t> buffer(HID_API_MAX_REPORT_DESCRIPTOR_SIZE);
        const int length = hid_get_report_descriptor(device, buffer.data(), buffer.size());
        hid_close(device);
        if (length > 0) {
          buffer.resize(static_cast<std::size_t>(length));
          bytes = std::move(buffer);
        }
      }
    }
#endif
    return bytes;
  }

 private:
  HidDescriptorReader read_descriptor_;
  bool initialised_;
};

}  // namespace

std::unique_ptr<HidBackend> make_hidapi_backend(HidDescriptorReader read_descriptor) {
  return std::make_unique<HidapiBackend>(std::move(read_descriptor));
}

}  // namespace ballmouse::input
