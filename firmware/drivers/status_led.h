// The board's status LED (board.h). The patterns are the application's (app/status_pattern.h).
#pragma once

namespace ballmouse {

// The status LED off, and the LEDs the bootloader uses held off.
void status_led_init();
void status_led_set(bool on);

}  // namespace ballmouse
