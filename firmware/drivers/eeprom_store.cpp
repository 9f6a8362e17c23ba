#include "firmware/drivers/eeprom_store.h"

#include <avr/eeprom.h>

namespace ballmouse {
namespace {

struct PendingWrite {
  uint16_t address;
  uint8_t bytes[kEepromStoreCapacity];
  uint8_t length;
  uint8_t next;  // index of the next byte to program
};

PendingWrite pending;

uint8_t* eeprom_pointer(uint16_t address) {
  return reinterpret_cast<uint8_t*>(address);
}

}  // namespace

void eeprom_store_read(uint16_t address, uint8_t* bytes, uint8_t length) {
  eeprom_read_block(bytes, eeprom_pointer(address), length);
}

bool eeprom_store_write(uint16_t address, const uint8_t* bytes, uint8_t length) {
  if (length > kEepromStoreCapacity) return false;
  pending.address = address;
  for (uint8_t i = 0; i < length; ++i)
    pending.bytes[i] = bytes[i];
  pending.length = length;
  pending.next = 0;
  return true;
}

void eeprom_store_task() {
  if (pending.next >= pending.length || !eeprom_is_ready()) return;
  // eeprom_update_byte compares first and programs only a byte that differs; with the EEPROM
  // ready it returns as soon as the programming has started.
  eeprom_update_byte(eeprom_pointer(static_cast<uint16_t>(pending.address + pending.next)),
                     pending.bytes[pending.next]);
  ++pending.next;
}

}  // namespace ballmouse
