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

// One field of a flash table, copied out. The one- and two-byte fields (flags, enums, pointers)
// take a single LPM load each rather than a call.
template <typename T>
inline T flash_read(const T* address) {
  T value;
#if defined(__AVR__)
  if (sizeof value == 1) {
    const uint8_t byte = pgm_read_byte(address);
    memcpy(&value, &byte, 1);
  } else if (sizeof value == 2) {
    const uint16_t word = pgm_read_word(address);
    memcpy(&value, &word, 2);
  } else {
    memcpy_P(&value, address, sizeof value);
  }
#else
  memcpy(&value, address, sizeof value);
#endif
  return value;
}

}  // namespace ballmouse
