// Magellan wire coding (docs/protocols.md §2): nibble characters, the compressed ("Turbo") byte
// coding, and the packet encoders that the emulator and the host commands build on. The decoder
// validates with the same functions, so both directions share one definition of every byte.
//
// Every encoder writes one complete packet, CR included, into out and returns its byte count, or
// 0 when capacity is too small (nothing useful is written then).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"

namespace ballmouse {

// Lengths before the CR, header included (2.4, 2.5).
constexpr uint8_t kMagellanStandardMotionLength = 1 + 24;
constexpr uint8_t kMagellanCompressedMotionLength = 1 + 12 + 2;
constexpr uint8_t kMagellanKeyPacketLength = 1 + 3;
constexpr uint8_t kMagellanErrorPacketLength = 1 + 3;

// Compressed values are 12 bits with an offset of 2048 (2.4).
constexpr int16_t kMagellanCompressedMin = -2048;
constexpr int16_t kMagellanCompressedMax = 2047;

// The mode nibble of `m` and the first nibble of `c` (2.3).
constexpr uint8_t kMagellanModeRotation = 1 << 0;
constexpr uint8_t kMagellanModeTranslation = 1 << 1;
constexpr uint8_t kMagellanModeDominantAxis = 1 << 2;
// The second nibble of `c` (2.3).
constexpr uint8_t kMagellanOptionCompress = 1 << 0;
constexpr uint8_t kMagellanOptionExtkey = 1 << 1;
constexpr uint8_t kMagellanOptionQuickTip = 1 << 2;

// The character that carries value & 0x0F (2.2).
uint8_t magellan_nibble_char(uint8_t value);
// True when c is the table character for c & 0x0F.
bool magellan_is_nibble_char(uint8_t c);
inline uint8_t magellan_nibble_value(uint8_t c) {
  return c & 0x0F;
}

// The compressed-format byte for value & 0x3F: six data bits plus two redundancy bits (2.4).
uint8_t magellan_compressed_byte(uint8_t value);

// The period a `p` nibble selects, in ms: (code + 1) * 20 (2.3), before the device's 40 ms floor.
inline uint16_t magellan_period_ms(uint8_t code) {
  return static_cast<uint16_t>(((code & 0x0F) + 1) * 20);
}

// header, one nibble character per entry of nibbles (low 4 bits used), CR. Host commands and
// device replies share this shape.
size_t magellan_encode_nibble_packet(uint8_t header, const uint8_t* nibbles, size_t count,
                                     uint8_t* out, size_t capacity);

// header, text, CR. Returns 0 as well when the text holds a byte that cannot travel inside a
// packet (CR, NUL, LF, XON, XOFF: 8.2).
size_t magellan_encode_text_packet(uint8_t header, const char* text, size_t length, uint8_t* out,
                                   size_t capacity);

// Standard `d`: six values in wire order X Y Z A B C, each sent as value + 32768 in four nibbles.
size_t magellan_encode_standard_motion(const int16_t values[kAxisCount], uint8_t* out,
                                       size_t capacity);
// Compressed `d`: values saturate to -2048..2047; two bytes per axis, then the checksum.
size_t magellan_encode_compressed_motion(const int16_t values[kAxisCount], uint8_t* out,
                                         size_t capacity);

// `k` with mask = n1 | n2 << 4 | n3 << 8 (2.5, 6).
size_t magellan_encode_keys(uint16_t mask, uint8_t* out, size_t capacity);

// `e1` naming the byte the device could not understand (2.3).
size_t magellan_encode_illegal_command(uint8_t byte, uint8_t* out, size_t capacity);

}  // namespace ballmouse
