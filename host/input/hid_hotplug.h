// When to look for HID devices again (docs/hid-devices.md §8). hidapi 0.13 has no hot-plug, so
// libusb's hot-plug callbacks serve as the signal to re-enumerate through hidapi; the device itself
// is never opened through libusb, which would detach its HID driver.
#pragma once

#include <memory>

#include "source.h"

namespace ballmouse::input {

class HidRescanSignal {
 public:
  virtual ~HidRescanSignal() = default;

  // Waits until a change is signalled or `deadline` passes. Returns true, and clears the
  // signal, when one was signalled.
  virtual bool wait_until(Clock::time_point deadline) = 0;
};

// Signalled whenever a USB device arrives or leaves. Its callbacks run on a thread of its own
// that handles libusb events and only raises the flag. nullptr where libusb has no hot-plug
// (Windows) or cannot start (no USB at all): re-enumerate on a timer then.
std::unique_ptr<HidRescanSignal> make_usb_hotplug_signal();

}  // namespace ballmouse::input
