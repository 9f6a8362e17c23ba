// What the board LED shows (docs/bridge.md §8), as a function of the bridge's
// state and the time.
#pragma once

#include <stdint.h>

namespace ballmouse {

enum class BridgeStatus : uint8_t {
  searching,     // no device, or one being initialised: 100 ms on every 1.024 s
  ready,         // on
  error,         // blink, 256 ms period
  acknowledged,  // the defaults were restored: flicker, 64 ms period
  suspended,     // off
};

bool status_led_lit(BridgeStatus status, uint32_t now_ms);

}  // namespace ballmouse
