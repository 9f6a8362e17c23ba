// The power-up chord that restores the default settings (docs/bridge.md §9): two or more
// buttons held in the first button state the device reports after power-up, within 5 s of the
// device's first initialisation, and still held 2 s later. The board has no buttons of its own,
// so the chord is played on the serial device.
#pragma once

#include <stdint.h>

namespace ballmouse {

class DefaultsChord {
 public:
  // The device has been initialised: the window for the chord opens (the first time only).
  void on_device_ready(uint32_t now_ms);
  void on_device_lost();
  // Every button state the device reports, as the number of distinct buttons held.
  void on_buttons(uint8_t buttons_held, uint32_t now_ms);
  // True once, when the chord has been held long enough.
  bool completed(uint32_t now_ms);

  static constexpr uint8_t kButtonsHeld = 2;
  static constexpr uint32_t kWindowMs = 5000;
  static constexpr uint32_t kHoldMs = 2000;

 private:
  enum class State : uint8_t { armed, holding, done };

  State state_ = State::armed;
  bool window_open_ = false;
  uint32_t window_start_ms_ = 0;
  uint32_t holding_since_ms_ = 0;
};

}  // namespace ballmouse
