// The hidapi 0.13.1 API (Debian's <hidapi/hidapi.h>) on the simulated bridge, following the
// conventions of hidapi's Linux hidraw backend: report IDs in byte 0, feature reads that count
// the ID, -1 for a device that is gone, "Success" from hid_error() when nothing failed.
#include <hidapi/hidapi.h>

#include <cstdlib>
#include <cstring>
#include <cwchar>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "hidsim.h"
#include "simulation.h"

struct hid_device_ {
  ballmouse::hidsim::Handle handle;
  std::wstring last_error;
  hid_device_info* info = nullptr;
};

namespace ballmouse::hidsim {

namespace {

std::recursive_mutex& lock() {
  static std::recursive_mutex mutex;
  return mutex;
}

struct State {
  std::optional<Config> configured;
  std::unique_ptr<Simulation> simulation;
  std::wstring global_error;
};

State& state() {
  static State instance;
  return instance;
}

const hid_api_version kVersion = {HID_API_VERSION_MAJOR, HID_API_VERSION_MINOR,
                                  HID_API_VERSION_PATCH};

std::wstring widen(const std::string& utf8) {
  std::wstring text;
  for (std::size_t i = 0; i < utf8.size();) {
    const auto byte = static_cast<unsigned char>(utf8[i]);
    const int extra = byte < 0x80 ? 0 : byte < 0xE0 ? 1 : byte < 0xF0 ? 2 : 3;
    std::uint32_t code = extra == 0 ? byte : byte & (0x3F >> extra);
    for (int k = 1; k <= extra && i + static_cast<std::size_t>(k) < utf8.size(); ++k) {
      code = code << 6 | (static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]) & 0x3F);
    }
    text += static_cast<wchar_t>(code);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return text;
}

wchar_t* copy_wide(const std::string& utf8) {
  return wcsdup(widen(utf8).c_str());
}

void fail_global(const std::string& message) {
  state().global_error = widen(message);
}

int fail(hid_device* device, const std::string& message) {
  device->last_error = widen(message);
  return -1;
}

Simulation& running() {
  if (!state().simulation) throw std::logic_error("hidsim: hid_init() has not been called");
  return *state().simulation;
}

// The entries hidapi's hidraw backend makes for the bridge: one per collection usage.
hid_device_info* device_entries(Simulation& simulation, unsigned short vendor_id,
                                unsigned short product_id) {
  if (!simulation.present()) return nullptr;
  const sim::EnumeratedDevice& device = simulation.device();
  if ((vendor_id != 0 && vendor_id != device.device->vendor_id) ||
      (product_id != 0 && product_id != device.device->product_id)) {
    return nullptr;
  }
  hid_device_info* first = nullptr;
  hid_device_info** next = &first;
  for (const UsagePair& pair : simulation.usages()) {
    auto* info = static_cast<hid_device_info*>(std::calloc(1, sizeof(hid_device_info)));
    info->path = strdup(simulation.path().c_str());
    info->vendor_id = device.device->vendor_id;
    info->product_id = device.device->product_id;
    info->serial_number = copy_wide(device.serial_number);
    info->release_number = device.device->device_version;
    info->manufacturer_string = copy_wide(device.manufacturer);
    info->product_string = copy_wide(device.product);
    info->usage_page = pair.usage_page;
    info->usage = pair.usage;
    info->interface_number = static_cast<int>(sim::kBridgeInterface);
    info->bus_type = HID_API_BUS_USB;
    *next = info;
    next = &info->next;
  }
  return first;
}

void free_entries(hid_device_info* entries) {
  while (entries) {
    hid_device_info* next = entries->next;
    std::free(entries->path);
    std::free(entries->serial_number);
    std::free(entries->manufacturer_string);
    std::free(entries->product_string);
    std::free(entries);
    entries = next;
  }
}

int copy_string(const std::string& text, wchar_t* out, std::size_t max_length) {
  if (!out || max_length == 0) return -1;
  std::wcsncpy(out, widen(text).c_str(), max_length);
  out[max_length - 1] = L'\0';
  return 0;
}

// A control request on the open device; -1 with the reason in hid_error(device) on failure.
int control(hid_device* device, const sim::ControlResult& result, const char* what) {
  if (result.ok()) return 0;
  return fail(device, std::string(what) + ": " + sim::outcome_name(result.outcome));
}

}  // namespace

void configure(const Config& config) {
  std::lock_guard guard(lock());
  if (state().simulation) throw std::logic_error("hidsim::configure() after hid_init()");
  state().configured = config;
}

Config config_from_environment() {
  Config config;
  if (const char* elf = std::getenv("BALLMOUSE_SIM_ELF")) config.elf_path = elf;
  if (const char* model = std::getenv("BALLMOUSE_SIM_DEVICE")) {
    config.device_model = std::string(model) == "none" ? "" : model;
  }
  if (const char* path = std::getenv("BALLMOUSE_SIM_SCRIPT");
      path && !config.device_model.empty()) {
    const auto device = emulator::make_device(config.device_model);
    std::ifstream script(path);
    if (!device || !script) throw std::runtime_error(std::string("hidsim: cannot read ") + path);
    config.script = emulator::parse_script(script, device->family());
  }
  if (const char* warm_up = std::getenv("BALLMOUSE_SIM_WARM_UP_MS")) {
    config.warm_up = std::atoll(warm_up) * emulator::kMillisecond;
  }
  return config;
}

void advance(emulator::Micros duration) {
  std::lock_guard guard(lock());
  running().advance(static_cast<sim::Cycles>(duration) * sim::kCyclesPerMicrosecond);
}

void bus_reset() {
  std::lock_guard guard(lock());
  running().bus_reset();
}

void unplug() {
  std::lock_guard guard(lock());
  running().unplug();
}

void plug() {
  std::lock_guard guard(lock());
  running().plug();
}

void reset_bridge() {
  std::lock_guard guard(lock());
  running().reset_bridge();
}

std::optional<std::vector<std::uint8_t>> report_descriptor(std::string_view path) {
  std::lock_guard guard(lock());
  Simulation& simulation = running();
  if (!simulation.present() || path != simulation.path()) return std::nullopt;
  return simulation.device().report_descriptor;
}

void with_bridge(const std::function<void(sim::SimulatedBridge& bridge)>& inspect) {
  std::lock_guard guard(lock());
  inspect(running().bridge());
}

}  // namespace ballmouse::hidsim

using ballmouse::hidsim::lock;
using ballmouse::hidsim::state;

namespace {

// GET_REPORT of the type, with the ID from data[0] and wLength the buffer's length.
int read_report(hid_device* dev, ballmouse::sim::ReportType type, unsigned char* data,
                size_t length, const char* what) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) {
    return ballmouse::hidsim::fail(dev, "the device has been disconnected");
  }
  if (length < 1) return ballmouse::hidsim::fail(dev, "a report needs its ID byte");
  const ballmouse::sim::ControlResult result =
      state().simulation->bridge().get_report(type, data[0], length);
  if (ballmouse::hidsim::control(dev, result, what) != 0) return -1;
  const std::size_t copied = std::min(length, result.data.size());
  std::memcpy(data, result.data.data(), copied);
  return static_cast<int>(copied);
}

}  // namespace

extern "C" {

int HID_API_EXPORT hid_init(void) {
  std::lock_guard guard(lock());
  if (state().simulation) return 0;
  try {
    const ballmouse::hidsim::Config config =
        state().configured ? *state().configured : ballmouse::hidsim::config_from_environment();
    state().simulation = std::make_unique<ballmouse::hidsim::Simulation>(config);
  } catch (const std::exception& error) {
    ballmouse::hidsim::fail_global(error.what());
    return -1;
  }
  state().global_error.clear();
  return 0;
}

int HID_API_EXPORT hid_exit(void) {
  std::lock_guard guard(lock());
  state().simulation.reset();
  state().configured.reset();
  state().global_error.clear();
  return 0;
}

struct hid_device_info HID_API_EXPORT* HID_API_CALL hid_enumerate(unsigned short vendor_id,
                                                                  unsigned short product_id) {
  std::lock_guard guard(lock());
  if (hid_init() != 0) return nullptr;
  return ballmouse::hidsim::device_entries(*state().simulation, vendor_id, product_id);
}

void HID_API_EXPORT HID_API_CALL hid_free_enumeration(struct hid_device_info* devs) {
  ballmouse::hidsim::free_entries(devs);
}

HID_API_EXPORT hid_device* HID_API_CALL hid_open_path(const char* path) {
  std::lock_guard guard(lock());
  if (hid_init() != 0) return nullptr;
  ballmouse::hidsim::Simulation& simulation = *state().simulation;
  if (!path || !simulation.present() || simulation.path() != path) {
    ballmouse::hidsim::fail_global(std::string("no such device: ") + (path ? path : "(null)"));
    return nullptr;
  }
  auto* device = new hid_device;
  device->info = ballmouse::hidsim::device_entries(simulation, 0, 0);
  if (device->info) {
    ballmouse::hidsim::free_entries(device->info->next);
    device->info->next = nullptr;
  }
  simulation.open(device->handle);
  state().global_error.clear();
  return device;
}

HID_API_EXPORT hid_device* HID_API_CALL hid_open(unsigned short vendor_id,
                                                 unsigned short product_id,
                                                 const wchar_t* serial_number) {
  std::lock_guard guard(lock());
  hid_device_info* entries = hid_enumerate(vendor_id, product_id);
  std::string path;
  for (const hid_device_info* entry = entries; entry && path.empty(); entry = entry->next) {
    if (!serial_number || std::wcscmp(serial_number, entry->serial_number) == 0) {
      path = entry->path;
    }
  }
  hid_free_enumeration(entries);
  if (path.empty()) {
    ballmouse::hidsim::fail_global("no matching device");
    return nullptr;
  }
  return hid_open_path(path.c_str());
}

void HID_API_EXPORT HID_API_CALL hid_close(hid_device* dev) {
  if (!dev) return;
  std::lock_guard guard(lock());
  if (state().simulation) state().simulation->close(dev->handle);
  ballmouse::hidsim::free_entries(dev->info);
  delete dev;
}

int HID_API_EXPORT HID_API_CALL hid_read_timeout(hid_device* dev, unsigned char* data,
                                                 size_t length, int milliseconds) {
  std::lock_guard guard(lock());
  if (!state().simulation) return ballmouse::hidsim::fail(dev, "hid_init() has not been called");
  bool gone = false;
  const auto report = state().simulation->read(dev->handle, milliseconds, &gone);
  if (gone) return ballmouse::hidsim::fail(dev, "the device has been disconnected");
  dev->last_error.clear();
  if (!report) return 0;
  const std::size_t copied = std::min(length, report->size());
  std::memcpy(data, report->data(), copied);
  return static_cast<int>(copied);
}

int HID_API_EXPORT HID_API_CALL hid_read(hid_device* dev, unsigned char* data, size_t length) {
  return hid_read_timeout(dev, data, length, dev->handle.nonblocking ? 0 : -1);
}

int HID_API_EXPORT HID_API_CALL hid_set_nonblocking(hid_device* dev, int nonblock) {
  std::lock_guard guard(lock());
  dev->handle.nonblocking = nonblock != 0;
  return 0;
}

int HID_API_EXPORT HID_API_CALL hid_write(hid_device* dev, const unsigned char* data,
                                          size_t length) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) {
    return ballmouse::hidsim::fail(dev, "the device has been disconnected");
  }
  if (length < 1) return ballmouse::hidsim::fail(dev, "hid_write needs the report ID byte");
  ballmouse::sim::SimulatedBridge& bridge = state().simulation->bridge();
  const std::vector<std::uint8_t> report(data, data + length);
  // hid_write uses the first interrupt OUT endpoint if there is one, else SET_REPORT(Output).
  const auto& config = *state().simulation->device().configuration;
  for (const auto& interface : config.interfaces) {
    for (const auto& endpoint : interface.endpoints) {
      if (!(endpoint.address & 0x80) && (endpoint.attributes & 0x03) == 0x03) {
        const ballmouse::sim::Outcome outcome =
            bridge.usb().interrupt_write(endpoint.address, report);
        if (outcome != ballmouse::sim::Outcome::ok) {
          return ballmouse::hidsim::fail(
              dev, std::string("interrupt OUT: ") + ballmouse::sim::outcome_name(outcome));
        }
        return static_cast<int>(length);
      }
    }
  }
  if (ballmouse::hidsim::control(dev, bridge.set_report(ballmouse::sim::ReportType::output, report),
                                 "SET_REPORT(output)") != 0) {
    return -1;
  }
  return static_cast<int>(length);
}

int HID_API_EXPORT HID_API_CALL hid_send_feature_report(hid_device* dev, const unsigned char* data,
                                                        size_t length) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) {
    return ballmouse::hidsim::fail(dev, "the device has been disconnected");
  }
  if (length < 1) return ballmouse::hidsim::fail(dev, "a feature report needs its ID byte");
  const std::vector<std::uint8_t> report(data, data + length);
  if (ballmouse::hidsim::control(
          dev, state().simulation->bridge().set_report(ballmouse::sim::ReportType::feature, report),
          "SET_REPORT(feature)") != 0) {
    return -1;
  }
  return static_cast<int>(length);
}

int HID_API_EXPORT HID_API_CALL hid_get_feature_report(hid_device* dev, unsigned char* data,
                                                       size_t length) {
  return read_report(dev, ballmouse::sim::ReportType::feature, data, length, "GET_REPORT(feature)");
}

int HID_API_EXPORT HID_API_CALL hid_get_input_report(hid_device* dev, unsigned char* data,
                                                     size_t length) {
  return read_report(dev, ballmouse::sim::ReportType::input, data, length, "GET_REPORT(input)");
}

int HID_API_EXPORT_CALL hid_get_manufacturer_string(hid_device* dev, wchar_t* string,
                                                    size_t maxlen) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) return -1;
  return ballmouse::hidsim::copy_string(state().simulation->device().manufacturer, string, maxlen);
}

int HID_API_EXPORT_CALL hid_get_product_string(hid_device* dev, wchar_t* string, size_t maxlen) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) return -1;
  return ballmouse::hidsim::copy_string(state().simulation->device().product, string, maxlen);
}

int HID_API_EXPORT_CALL hid_get_serial_number_string(hid_device* dev, wchar_t* string,
                                                     size_t maxlen) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) return -1;
  return ballmouse::hidsim::copy_string(state().simulation->device().serial_number, string, maxlen);
}

int HID_API_EXPORT_CALL hid_get_indexed_string(hid_device* dev, int string_index, wchar_t* string,
                                               size_t maxlen) {
  std::lock_guard guard(lock());
  if (!state().simulation || !state().simulation->alive(dev->handle)) {
    return ballmouse::hidsim::fail(dev, "the device has been disconnected");
  }
  const ballmouse::sim::ControlResult result =
      state().simulation->bridge().usb().control_read(ballmouse::sim::get_descriptor(
          ballmouse::sim::kStringDescriptor, static_cast<std::uint8_t>(string_index), 255,
          ballmouse::sim::kEnglishUs));
  if (ballmouse::hidsim::control(dev, result, "GET_DESCRIPTOR(string)") != 0) return -1;
  std::vector<std::string> problems;
  const auto text = ballmouse::sim::parse_string_descriptor(result.data, problems);
  if (!text) return ballmouse::hidsim::fail(dev, problems.front());
  return ballmouse::hidsim::copy_string(*text, string, maxlen);
}

struct hid_device_info HID_API_EXPORT* HID_API_CALL hid_get_device_info(hid_device* dev) {
  std::lock_guard guard(lock());
  return dev->info;
}

HID_API_EXPORT const wchar_t* HID_API_CALL hid_error(hid_device* dev) {
  std::lock_guard guard(lock());
  const std::wstring& error = dev ? dev->last_error : state().global_error;
  return error.empty() ? L"Success" : error.c_str();
}

HID_API_EXPORT const struct hid_api_version* HID_API_CALL hid_version(void) {
  return &ballmouse::hidsim::kVersion;
}

HID_API_EXPORT const char* HID_API_CALL hid_version_str(void) {
  return HID_API_VERSION_STR;
}

}  // extern "C"
