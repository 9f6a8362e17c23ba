// Device-to-host packets of the SpaceOrb 360 / SpaceBall Avenger (docs/protocols.md §3.3), as the
// device sends them: what the emulator transmits and what tests build their streams from.
//
// Each function writes one complete packet, header to check byte, into `out` and returns its
// length, or 0 when `capacity` is too small. Every field is a 7-bit value on the wire; bits
// above bit 6 of an argument are dropped.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"

namespace ballmouse {

// `D`: button status, then X, Y, Z, x, y, z (wire order), each clamped to -512..511 (3.4).
size_t spaceorb_encode_ball_packet(uint8_t buttons, const int16_t values[kAxisCount], uint8_t* out,
                                   size_t capacity);

// `K`: period = the time since the previous K in units of 10 ms; the reserved byte is zero.
size_t spaceorb_encode_key_packet(uint8_t period_10ms, uint8_t buttons, uint8_t* out,
                                  size_t capacity);

// `E`: flags bit 0 hardware fault, bit 1 EEPROM checksum, bit 2 brown-out; reserved byte zero.
size_t spaceorb_encode_error_packet(uint8_t flags, uint8_t* out, size_t capacity);

// `N`: the null region value, in answer to `n` and `N`.
size_t spaceorb_encode_null_region_packet(uint8_t value, uint8_t* out, size_t capacity);

// A text packet, `R` (reset banner) or `!` (information line): the header, then each of the
// `length` characters of `text` with bit 7 set, then the check byte.
size_t spaceorb_encode_text_packet(uint8_t header, const char* text, size_t length, uint8_t* out,
                                   size_t capacity);

}  // namespace ballmouse
