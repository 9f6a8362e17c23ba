#include "firmware/drivers/bootloader.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>
#include <stdint.h>

#include "firmware/board.h"

namespace ballmouse {

void bootloader_enter() {
  cli();
  UDCON = 1 << DETACH;
  USBCON = 1 << FRZCLK;
  if (kBootloader.entry == BootloaderEntry::boot_key_then_watchdog) {
    *reinterpret_cast<volatile uint16_t*>(kBootloader.address) = kCaterinaBootKey;
    wdt_enable(WDTO_15MS);
    wdt_reset();  // the shorter time-out counts from here, not from the main loop's last kick
    for (;;) {
    }
  }
  // A jump skips the reset, so what the firmware set up goes back as a reset leaves it: the
  // bootloader assumes that, and our watchdog would reset the chip out of the bootloader.
  wdt_disable();
  TIMSK0 = 0;
  UCSR1B = 0;
  USBCON = 0;
  DDRB = DDRC = DDRD = DDRE = DDRF = 0;
  PORTB = PORTC = PORTD = PORTE = PORTF = 0;
  // Function pointers hold word addresses.
  reinterpret_cast<void (*)()>(kBootloader.address / 2)();
  for (;;) {
  }
}

}  // namespace ballmouse
