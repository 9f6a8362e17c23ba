#include "hid_hotplug.h"

#include <libusb.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace ballmouse::input {
namespace {

class LibusbHotplugSignal : public HidRescanSignal {
 public:
  explicit LibusbHotplugSignal(libusb_context* context) : context_(context) {}

  ~LibusbHotplugSignal() override {
    stop_ = true;
    libusb_interrupt_event_handler(context_);
    if (thread_.joinable()) thread_.join();
    if (registered_) libusb_hotplug_deregister_callback(context_, handle_);
    libusb_exit(context_);
  }
  LibusbHotplugSignal(const LibusbHotplugSignal&) = delete;
  LibusbHotplugSignal& operator=(const LibusbHotplugSignal&) = delete;

  bool start() {
    const int events = LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT;
    // Any VID: the bridge's generic ID is not 3Dconnexion's, and a rescan costs little.
    const int status = libusb_hotplug_register_callback(
        context_, static_cast<libusb_hotplug_event>(events), static_cast<libusb_hotplug_flag>(0),
        LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, on_hotplug,
        this, &handle_);
    if (status != LIBUSB_SUCCESS) return false;
    registered_ = true;
    thread_ = std::thread([this] { handle_events(); });
    return true;
  }

  bool wait_until(Clock::time_point deadline) override {
    std::unique_lock lock(mutex_);
    condition_.wait_until(lock, deadline, [this] { return changed_; });
    const bool changed = changed_;
    changed_ = false;
    return changed;
  }

 private:
  // Runs inside libusb's event handling: no libusb calls here, only the flag
  // (docs/hid-devices.md §8).
  static int LIBUSB_CALL on_hotplug(libusb_context*, libusb_device*, libusb_hotplug_event,
                                    void* user_data) {
    auto* self = static_cast<LibusbHotplugSignal*>(user_data);
    {
      std::lock_guard lock(self->mutex_);
      self->changed_ = true;
    }
    self->condition_.notify_all();
    return 0;  // stay registered
  }

  void handle_events() {
    while (!stop_) {
      // The destructor interrupts the wait; the timeout only bounds a missed interruption.
      timeval timeout{0, 200'000};
      libusb_handle_events_timeout_completed(context_, &timeout, nullptr);
    }
  }

  libusb_context* context_;
  libusb_hotplug_callback_handle handle_ = 0;
  bool registered_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable condition_;
  bool changed_ = false;
};

}  // namespace

std::unique_ptr<HidRescanSignal> make_usb_hotplug_signal() {
  libusb_context* context = nullptr;
  if (libusb_init(&context) != LIBUSB_SUCCESS) return nullptr;
  if (libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) == 0) {
    libusb_exit(context);
    return nullptr;
  }
  auto signal = std::make_unique<LibusbHotplugSignal>(context);
  if (!signal->start()) return nullptr;
  return signal;
}

}  // namespace ballmouse::input
