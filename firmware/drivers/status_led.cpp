#include "firmware/drivers/status_led.h"

#include "firmware/board.h"
#include "firmware/drivers/gpio.h"

namespace ballmouse {

void status_led_init() {
  gpio_make_output(kStatusLedPin, false);
  for (uint8_t i = 0; i < kUnusedLeds.count; ++i)
    gpio_make_output(kUnusedLeds.pins[i], false);
}

void status_led_set(bool on) {
  gpio_write(kStatusLedPin, on);
}

}  // namespace ballmouse
