#include "open_source.h"

#include <stdexcept>

#include "host/input/hid_hidapi_backend.h"
#include "host/input/hid_hotplug.h"
#include "host/input/hid_source.h"
#include "host/input/replay_source.h"
#include "host/input/spacenav_source.h"

namespace ballmouse::input {

namespace {

std::unique_ptr<Source> open_hid(std::unique_ptr<HidBackend> backend, const std::string& path) {
  HidSourceOptions options;
  options.path = path;
  return std::make_unique<HidSource>(std::move(backend), make_usb_hotplug_signal(), options);
}

int sources_named(const SourceChoice& choice) {
  return !choice.hid_path.empty() + !choice.serial_port.empty() + choice.spacenav +
         !choice.replay_file.empty();
}

}  // namespace

bool names_a_source(const SourceChoice& choice) {
  return sources_named(choice) > 0;
}

std::unique_ptr<Source> open_source(const SourceChoice& choice) {
  if (sources_named(choice) > 1) {
    throw std::invalid_argument("name one source: --hid, --serial, --spacenav or --replay");
  }
  if (!choice.replay_file.empty()) return std::make_unique<ReplaySource>(choice.replay_file);
  if (!choice.serial_port.empty()) {
    return std::make_unique<SerialSource>(choice.serial_port, choice.serial);
  }
  if (choice.spacenav) return std::make_unique<SpacenavSource>();
  auto backend = make_hidapi_backend();
  if (!choice.hid_path.empty()) return open_hid(std::move(backend), choice.hid_path);
  if (!select_6dof_devices(backend->enumerate()).empty()) return open_hid(std::move(backend), {});
  return std::make_unique<SpacenavSource>();
}

}  // namespace ballmouse::input
