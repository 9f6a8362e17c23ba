#include "firmware/app/status_pattern.h"

namespace ballmouse {

// Periods of powers of two, so that the main loop pays no 32-bit division for the LED.
bool status_led_lit(BridgeStatus status, uint32_t now_ms) {
  switch (status) {
    case BridgeStatus::searching:
      return (now_ms & 1023) < 100;
    case BridgeStatus::ready:
      return true;
    case BridgeStatus::error:
      return (now_ms & 255) < 128;
    case BridgeStatus::acknowledged:
      return (now_ms & 63) < 32;
    case BridgeStatus::suspended:
      break;
  }
  return false;
}

}  // namespace ballmouse
