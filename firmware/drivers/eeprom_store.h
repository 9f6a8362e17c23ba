// The EEPROM, read at once and written in the background: a byte takes 3.4 ms to program
// (datasheet 5.3), so a blocking write of the 18-byte settings record would hold up the serial
// side and the USB reports for 60 ms. eeprom_store_task() starts one byte whenever the EEPROM
// is ready, skipping bytes that already hold the right value.
#pragma once

#include <stdint.h>

namespace ballmouse {

constexpr uint8_t kEepromStoreCapacity = 24;

void eeprom_store_read(uint16_t address, uint8_t* bytes, uint8_t length);
// Queues a write of `length` bytes (at most kEepromStoreCapacity), replacing any write not yet
// finished; false if the length is too large.
bool eeprom_store_write(uint16_t address, const uint8_t* bytes, uint8_t length);
void eeprom_store_task();

}  // namespace ballmouse
