#include "magellan_wire.h"

namespace ballmouse {

namespace {

// docs/protocols.md §2.2: the low nibble carries the value, the high nibble gives even parity.
const uint8_t kNibbleChars[16] = {'0', 'A', 'B', '3', 'D', '5', '6', 'G',
                                  'H', '9', ':', 'K', '<', 'M', 'N', '?'};

bool has_even_parity(uint8_t value) {
  bool even = true;
  for (; value != 0; value = static_cast<uint8_t>(value >> 1)) {
    if (value & 1) even = !even;
  }
  return even;
}

bool is_flow_or_filler(uint8_t byte) {
  return byte == '\r' || byte == 0x00 || byte == '\n' || byte == 0x11 || byte == 0x13;
}

size_t finish_packet(uint8_t* out, size_t length) {
  out[length] = '\r';
  return length + 1;
}

}  // namespace

uint8_t magellan_nibble_char(uint8_t value) {
  return kNibbleChars[value & 0x0F];
}

bool magellan_is_nibble_char(uint8_t c) {
  return kNibbleChars[c & 0x0F] == c;
}

uint8_t magellan_compressed_byte(uint8_t value) {
  value &= 0x3F;
  // docs/protocols.md §2.4: bits 7-6 are 10 for an even number of 1 bits and 01 for an odd
  // number, except for three values. Computed rather than tabled to keep 64 bytes out of AVR RAM;
  // the tests check every entry against the document's table.
  switch (value) {
    case 28:
      return 0xDC;
    case 32:
      return 0xE0;
    case 62:
      return 0x3E;
    default:
      return static_cast<uint8_t>((has_even_parity(value) ? 0x80 : 0x40) | value);
  }
}

size_t magellan_encode_nibble_packet(uint8_t header, const uint8_t* nibbles, size_t count,
                                     uint8_t* out, size_t capacity) {
  if (capacity < count + 2) return 0;
  out[0] = header;
  for (size_t i = 0; i < count; ++i)
    out[1 + i] = magellan_nibble_char(nibbles[i]);
  return finish_packet(out, 1 + count);
}

size_t magellan_encode_text_packet(uint8_t header, const char* text, size_t length, uint8_t* out,
                                   size_t capacity) {
  if (capacity < length + 2) return 0;
  out[0] = header;
  for (size_t i = 0; i < length; ++i) {
    const uint8_t byte = static_cast<uint8_t>(text[i]);
    if (is_flow_or_filler(byte)) return 0;
    out[1 + i] = byte;
  }
  return finish_packet(out, 1 + length);
}

size_t magellan_encode_standard_motion(const int16_t values[kAxisCount], uint8_t* out,
                                       size_t capacity) {
  // docs/protocols.md §2.4: value = n3*4096 + n2*256 + n1*16 + n0 - 32768, high nibble first.
  uint8_t nibbles[kMagellanStandardMotionLength - 1];
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const uint16_t offset = static_cast<uint16_t>(values[axis] + 32768);
    for (int i = 0; i < 4; ++i)
      nibbles[axis * 4 + i] = static_cast<uint8_t>(offset >> (12 - 4 * i));
  }
  return magellan_encode_nibble_packet('d', nibbles, sizeof nibbles, out, capacity);
}

size_t magellan_encode_compressed_motion(const int16_t values[kAxisCount], uint8_t* out,
                                         size_t capacity) {
  if (capacity < kMagellanCompressedMotionLength + 1) return 0;
  out[0] = 'd';
  // docs/protocols.md §2.4: value + 2048 as two 6-bit halves, high first; the checksum is the
  // plain sum of the 12 data bytes as sent, all 8 bits, itself sent as two 6-bit halves.
  uint16_t checksum = 0;
  for (int axis = 0; axis < kAxisCount; ++axis) {
    int16_t value = values[axis];
    if (value < kMagellanCompressedMin) value = kMagellanCompressedMin;
    if (value > kMagellanCompressedMax) value = kMagellanCompressedMax;
    const uint16_t offset = static_cast<uint16_t>(value + 2048);
    const uint8_t high = magellan_compressed_byte(static_cast<uint8_t>(offset >> 6));
    const uint8_t low = magellan_compressed_byte(static_cast<uint8_t>(offset));
    out[1 + 2 * axis] = high;
    out[2 + 2 * axis] = low;
    checksum = static_cast<uint16_t>(checksum + high + low);
  }
  out[13] = magellan_compressed_byte(static_cast<uint8_t>(checksum >> 6));
  out[14] = magellan_compressed_byte(static_cast<uint8_t>(checksum));
  return finish_packet(out, kMagellanCompressedMotionLength);
}

size_t magellan_encode_keys(uint16_t mask, uint8_t* out, size_t capacity) {
  const uint8_t nibbles[3] = {static_cast<uint8_t>(mask), static_cast<uint8_t>(mask >> 4),
                              static_cast<uint8_t>(mask >> 8)};
  return magellan_encode_nibble_packet('k', nibbles, sizeof nibbles, out, capacity);
}

size_t magellan_encode_illegal_command(uint8_t byte, uint8_t* out, size_t capacity) {
  const uint8_t nibbles[3] = {1, static_cast<uint8_t>(byte >> 4), byte};
  return magellan_encode_nibble_packet('e', nibbles, sizeof nibbles, out, capacity);
}

}  // namespace ballmouse
