#include "firmware/app/defaults_chord.h"

namespace ballmouse {

void DefaultsChord::on_device_ready(uint32_t now_ms) {
  if (window_open_) return;
  window_open_ = true;
  window_start_ms_ = now_ms;
}

void DefaultsChord::on_device_lost() {
  if (state_ == State::holding) state_ = State::done;
}

void DefaultsChord::on_buttons(uint8_t buttons_held, uint32_t now_ms) {
  switch (state_) {
    case State::armed: {
      // Only the first report after power-up counts, and only inside the window.
      const bool in_window = !window_open_ || now_ms - window_start_ms_ <= kWindowMs;
      if (buttons_held >= kButtonsHeld && in_window) {
        state_ = State::holding;
        holding_since_ms_ = now_ms;
      } else {
        state_ = State::done;
      }
      break;
    }
    case State::holding:
      if (buttons_held < kButtonsHeld) state_ = State::done;
      break;
    case State::done:
      break;
  }
}

bool DefaultsChord::completed(uint32_t now_ms) {
  if (state_ == State::armed && window_open_ && now_ms - window_start_ms_ > kWindowMs) {
    state_ = State::done;
  }
  if (state_ != State::holding || now_ms - holding_since_ms_ < kHoldMs) return false;
  state_ = State::done;
  return true;
}

}  // namespace ballmouse
