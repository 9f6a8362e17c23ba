#include "firmware/drivers/watchdog.h"

#include <avr/io.h>
#include <avr/wdt.h>
#include <stdint.h>

namespace ballmouse {
namespace {

uint8_t reset_flags __attribute__((section(".noinit")));

// After a watchdog reset the watchdog stays on at its shortest time-out (datasheet 8.9.2), which
// would fire again before the C runtime had cleared RAM. So it is turned off first thing, in
// .init3, and the reset cause kept for watchdog_caused_reset().
__attribute__((naked, used, section(".init3"))) void stop_watchdog_at_reset() {
  reset_flags = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

}  // namespace

void watchdog_start() {
  wdt_enable(WDTO_500MS);
}

void watchdog_kick() {
  wdt_reset();
}

bool watchdog_caused_reset() {
  return (reset_flags & 1 << WDRF) != 0;
}

}  // namespace ballmouse
