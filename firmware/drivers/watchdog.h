// The watchdog: a 500 ms time-out that the main loop kicks on every pass. The loop wakes at
// least every millisecond and nothing in it waits on hardware, so only a hang lets it fire.
#pragma once

namespace ballmouse {

void watchdog_start();
void watchdog_kick();
// True when the watchdog caused the reset that started this run (read before main runs).
bool watchdog_caused_reset();

}  // namespace ballmouse
