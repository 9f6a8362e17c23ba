#include "firmware/drivers/sleep.h"

#include <avr/interrupt.h>
#include <avr/io.h>

namespace ballmouse {

void sleep_unless(bool (*work_waiting)()) {
  cli();
  if (work_waiting()) {
    sei();
    // simavr 1.6 takes a pending interrupt one instruction late after `sei`; without this the
    // loop's next `cli` would come first (docs/testing.md §5.6.10). One cycle on silicon.
    __asm__ __volatile__("nop");
    return;
  }
  SMCR = 1 << SE;  // idle mode (SM bits 0), sleep enabled
  sei();
  __asm__ __volatile__("sleep");
  SMCR = 0;
}

}  // namespace ballmouse
