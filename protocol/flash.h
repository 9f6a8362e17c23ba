// Constant tables the firmware keeps in flash, not in the MCU's 2.5 KiB of RAM. On the AVR a
// pointer into such a table is a program-memory address, read with LPM (avr-libc's pgm_read_byte
// and memcpy_P); elsewhere the tables are ordinary constant arrays.
//
// Freestanding C++14: shared by the bridge firmware and the host.
#pragma once

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
#define BALLMOUSE_FLASH __attribute__((__progmem__))
#else
#define BALLMOUSE_FLASH
#endif

namespace ballmouse {

inline void flash_copy(void* to, const void* from, size_t length) {
#if defined(__AVR__)
  memcpy_P(to, from, length);
#else
  memcpy(to, from, length);
#endif
}

inline uint8_t flash_byte(const uint8_t* address) {
#if defined(__AVR__)
  return pgm_read_byte(address);
#else
  return *address;
#endif
}

}  // namespace ballmouse
