// The system clock and a free-running millisecond counter (Timer0), the bridge's only time base:
// the report period, the prober's and initializer's waits and the LED patterns all count in it.
// It does not depend on USB start-of-frame, which simavr never generates (docs/testing.md §5.6.2).
#pragma once

#include <stdint.h>

namespace ballmouse {

// Runs the CPU at the crystal's full 16 MHz (the Teensy 2.0 ships with the divide-by-8 fuse)
// and starts the 1 ms tick. Its interrupt also wakes the main loop from sleep every millisecond.
void clock_init();

// Milliseconds since clock_init(); wraps after 49 days, and every user compares differences.
uint32_t clock_ms();

}  // namespace ballmouse
