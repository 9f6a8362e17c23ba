// The CPU's idle sleep: the clock stops for the CPU only, so the timer, the USART and the USB
// controller run on and their interrupts wake it.
#pragma once

namespace ballmouse {

// Sleeps until the next interrupt unless `work_waiting` says something already waits. The check
// runs with interrupts off, and `sei` lets exactly one more instruction (the `sleep`) run before
// an interrupt is taken, so none can slip in between the check and the sleep.
void sleep_unless(bool (*work_waiting)());

}  // namespace ballmouse
