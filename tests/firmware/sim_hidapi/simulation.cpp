#include "simulation.h"

#include <algorithm>
#include <stdexcept>

namespace ballmouse::hidsim {

namespace {

// How long plug() and reset_bridge() wait for the bridge to be enumerated again.
constexpr sim::Cycles kReappearWithin = sim::milliseconds(3000);

std::string joined(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& problem : problems)
    text += (text.empty() ? "" : "; ") + problem;
  return text;
}

}  // namespace

Simulation::Simulation(const Config& config)
    : bridge_(config.elf_path.empty() ? sim::bridge_elf_path() : config.elf_path) {
  if (!config.eeprom.empty()) bridge_.board().set_eeprom(config.eeprom);
  if (!config.device_model.empty()) {
    bridge_.connect_device(config.device_model);
    bridge_.serial().play(config.script);
  }
  device_ = bridge_.enumerate();
  if (!device_.ok()) {
    throw std::runtime_error("the simulated bridge did not enumerate: " + joined(device_.problems));
  }
  enumerated_ = true;
  generation_ = 0;
  attaches_seen_ = bridge_.usb().attach_count();
  detaches_seen_ = bridge_.usb().detach_count();
  poll_if_open();
  advance(static_cast<sim::Cycles>(config.warm_up) * sim::kCyclesPerMicrosecond);
}

void Simulation::open(Handle& handle) {
  handle.generation = generation_;
  handles_.push_back(&handle);
  poll_if_open();
}

void Simulation::close(Handle& handle) {
  handles_.erase(std::remove(handles_.begin(), handles_.end(), &handle), handles_.end());
  poll_if_open();
}

// usbhid submits its interrupt URB when the first reader opens the device and kills it when
// the last one closes.
void Simulation::poll_if_open() {
  sim::UsbHost& usb = bridge_.usb();
  const bool wanted = present() && std::any_of(handles_.begin(), handles_.end(),
                                               [this](const Handle* h) { return alive(*h); });
  if (wanted && !usb.polling()) usb.start_polling(device_.in_endpoint);
  if (!wanted && usb.polling()) usb.stop_polling();
}

void Simulation::advance(sim::Cycles duration) {
  const sim::Cycles end = bridge_.board().now() + duration;
  while (plugged_ && bridge_.board().now() < end)
    frame();
}

void Simulation::frame() {
  if (!plugged_) return;
  bridge_.run_for(sim::UsbHost::kFrame);
  follow_attachment();
  deliver_reports();
}

void Simulation::follow_attachment() {
  sim::UsbHost& usb = bridge_.usb();
  if (usb.detach_count() != detaches_seen_) {
    detaches_seen_ = usb.detach_count();
    enumerated_ = false;
  }
  if (enumerated_ || !usb.attached() || usb.attach_count() == attaches_seen_) return;
  attaches_seen_ = usb.attach_count();
  device_ = bridge_.enumerate();
  enumerated_ = device_.ok();
  if (enumerated_) ++generation_;
  poll_if_open();
}

void Simulation::deliver_reports() {
  for (const sim::InputReport& report : bridge_.take_reports()) {
    for (Handle* handle : handles_) {
      if (alive(*handle) && handle->queue.size() < kQueueLimit) {
        handle->queue.push_back(report.bytes);
      }
    }
  }
}

std::optional<std::vector<std::uint8_t>> Simulation::read(Handle& handle, int timeout_ms,
                                                          bool* gone) {
  *gone = false;
  const int frames = timeout_ms < 0 ? kBlockingReadLimitMs : std::max(timeout_ms, 1);
  for (int i = 0;; ++i) {
    if (!alive(handle)) {
      *gone = true;
      return std::nullopt;
    }
    if (!handle.queue.empty()) {
      std::vector<std::uint8_t> report = std::move(handle.queue.front());
      handle.queue.pop_front();
      return report;
    }
    if (i == frames) return std::nullopt;
    frame();
  }
}

void Simulation::bus_reset() {
  if (!plugged_) return;
  device_ = bridge_.enumerate();
  enumerated_ = device_.ok();
  poll_if_open();
}

void Simulation::unplug() {
  plugged_ = false;
  enumerated_ = false;
  poll_if_open();
}

void Simulation::plug() {
  if (plugged_) return;
  plugged_ = true;
  reset_bridge();
}

void Simulation::reset_bridge() {
  if (!plugged_) return;
  bridge_.board().power_cycle();
  const sim::Cycles deadline = bridge_.board().now() + kReappearWithin;
  while (!present() && bridge_.board().now() < deadline)
    frame();
}

}  // namespace ballmouse::hidsim
