#include "firmware/drivers/clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/power.h>

namespace ballmouse {
namespace {

volatile uint32_t milliseconds;

// 16 MHz / 64 = 250 kHz; compare match every 250 counts is 1 kHz.
constexpr uint8_t kTicksPerMillisecond = 250;

}  // namespace

void clock_init() {
  clock_prescale_set(clock_div_1);
  TCCR0A = 1 << WGM01;  // CTC on OCR0A
  OCR0A = kTicksPerMillisecond - 1;
  TIMSK0 = 1 << OCIE0A;
  TCCR0B = 1 << CS01 | 1 << CS00;  // clk/64
}

uint32_t clock_ms() {
  // The four bytes are read one at a time; reading until two reads agree gives a value the
  // interrupt did not tear, without turning interrupts off.
  uint32_t first;
  uint32_t second;
  do {
    first = milliseconds;
    second = milliseconds;
  } while (first != second);
  return first;
}

}  // namespace ballmouse

ISR(TIMER0_COMPA_vect) {
  ballmouse::milliseconds = ballmouse::milliseconds + 1;
}
