#include "spaceball_wire.h"

namespace ballmouse {

namespace {

// docs/protocols.md §1.2: each escaped byte and the character that follows the `^`.
struct Escape {
  uint8_t byte;
  uint8_t code;
};
const Escape kEscapes[] = {
    {kSpaceballXon, 'Q'}, {kSpaceballXoff, 'S'}, {kSpaceballCr, 'M'}, {kSpaceballEscape, '^'}};

// A button's place in a two-byte button packet: which byte and which bit.
constexpr uint8_t kFirstByte = 0x10;
constexpr uint8_t kSecondByte = 0x20;
constexpr uint8_t b1(uint8_t bit) {
  return static_cast<uint8_t>(kFirstByte | bit);
}
constexpr uint8_t b2(uint8_t bit) {
  return static_cast<uint8_t>(kSecondByte | bit);
}
constexpr int kButtonCount = 12;

// docs/protocols.md §6, `K` table: entry i is the bit of mask bit i.
const uint8_t kKButtons[kButtonCount] = {b2(0), b2(1), b2(2), b2(3), b1(0), b1(1),
                                         b1(2), b1(4), b1(3), b2(5), b2(4), b1(5)};
// docs/protocols.md §6, `.` table.
const uint8_t kDotButtons[kButtonCount] = {b2(0), b2(1), b2(2), b2(3), b2(4), b2(5),
                                           b2(7), b1(0), b1(1), b1(2), b1(3), b1(4)};

// docs/protocols.md §1.7: bit 6 of both bytes is always 1.
constexpr uint8_t kConstantBit = 0x40;
constexpr uint8_t kRightHandedBit = 0x20;  // `.` b1 bit 5

uint16_t mask_from_bytes(const uint8_t* table, uint8_t first, uint8_t second) {
  uint16_t mask = 0;
  for (int i = 0; i < kButtonCount; ++i) {
    const uint8_t byte = (table[i] & kFirstByte) ? first : second;
    if (byte & (1u << (table[i] & 0x07))) mask = static_cast<uint16_t>(mask | (1u << i));
  }
  return mask;
}

void bytes_from_mask(const uint8_t* table, uint16_t mask, uint8_t& first, uint8_t& second) {
  first = kConstantBit;
  second = kConstantBit;
  for (int i = 0; i < kButtonCount; ++i) {
    if (!(mask & (1u << i))) continue;
    uint8_t& byte = (table[i] & kFirstByte) ? first : second;
    byte = static_cast<uint8_t>(byte | (1u << (table[i] & 0x07)));
  }
}

bool ends_with_lf(SpaceballCommMode mode) {
  return mode == SpaceballCommMode::binary_crlf || mode == SpaceballCommMode::printable_crlf;
}

bool is_printable_mode(SpaceballCommMode mode) {
  return mode == SpaceballCommMode::printable || mode == SpaceballCommMode::printable_crlf;
}

// Bounded writer: remembers when the output no longer fits.
struct Writer {
  uint8_t* out;
  size_t capacity;
  size_t length;

  void put(uint8_t byte) {
    if (length < capacity) out[length] = byte;
    ++length;
  }
  size_t finish() const { return length <= capacity ? length : 0; }
};

void put_binary(Writer& writer, const uint8_t* payload, size_t length) {
  for (size_t i = 0; i < length; ++i) {
    if (spaceball_needs_escape(payload[i])) {
      writer.put(kSpaceballEscape);
      writer.put(spaceball_escape_code(payload[i]));
    } else {
      writer.put(payload[i]);
    }
  }
}

// docs/protocols.md §1.3: unchanged up to the first unprintable byte or `^`; from there a `^`
// and the rest as one bit stream, most significant bit first, 6 bits a character, zero padded.
void put_printable(Writer& writer, const uint8_t* payload, size_t length) {
  size_t i = 0;
  while (i < length && spaceball_is_printable(payload[i]) && payload[i] != kSpaceballEscape) {
    writer.put(payload[i++]);
  }
  if (i == length) return;
  writer.put(kSpaceballEscape);
  uint16_t bits = 0;
  uint8_t bit_count = 0;
  for (; i < length; ++i) {
    bits = static_cast<uint16_t>((bits << 8) | payload[i]);
    bit_count = static_cast<uint8_t>(bit_count + 8);
    while (bit_count >= 6) {
      bit_count = static_cast<uint8_t>(bit_count - 6);
      writer.put(spaceball_six_bit_char(static_cast<uint8_t>(bits >> bit_count)));
    }
    bits = static_cast<uint16_t>(bits & ((1u << bit_count) - 1));
  }
  if (bit_count > 0) {
    writer.put(spaceball_six_bit_char(static_cast<uint8_t>(bits << (6 - bit_count))));
  }
}

}  // namespace

bool spaceball_needs_escape(uint8_t byte) {
  for (const Escape& escape : kEscapes) {
    if (escape.byte == byte) return true;
  }
  return false;
}

uint8_t spaceball_escape_code(uint8_t byte) {
  for (const Escape& escape : kEscapes) {
    if (escape.byte == byte) return escape.code;
  }
  return byte;
}

bool spaceball_unescape(uint8_t code, uint8_t& byte) {
  for (const Escape& escape : kEscapes) {
    if (escape.code == code) {
      byte = escape.byte;
      return true;
    }
  }
  return false;
}

uint8_t spaceball_six_bit_char(uint8_t value) {
  const uint8_t six_bits = value & 0x3F;
  return six_bits == 0x3F ? uint8_t{'?'} : static_cast<uint8_t>(0x40 | six_bits);
}

uint8_t spaceball_six_bit_value(uint8_t character) {
  return character == '?' ? uint8_t{0x3F} : static_cast<uint8_t>(character & 0x3F);
}

bool spaceball_is_printable(uint8_t byte) {
  return byte >= 0x20 && byte <= 0x7E;
}

size_t spaceball_encode_packet(uint8_t header, const uint8_t* payload, size_t length,
                               SpaceballCommMode mode, uint8_t* out, size_t capacity) {
  Writer writer{out, capacity, 0};
  writer.put(header);
  if (is_printable_mode(mode)) {
    put_printable(writer, payload, length);
  } else {
    put_binary(writer, payload, length);
  }
  writer.put(kSpaceballCr);
  if (ends_with_lf(mode)) writer.put(kSpaceballLf);
  return writer.finish();
}

uint16_t spaceball_k_mask(uint8_t b1_byte, uint8_t b2_byte) {
  return mask_from_bytes(kKButtons, b1_byte, b2_byte);
}

void spaceball_k_bytes(uint16_t mask, uint8_t& b1_byte, uint8_t& b2_byte) {
  bytes_from_mask(kKButtons, mask, b1_byte, b2_byte);
}

uint16_t spaceball_dot_mask(uint8_t b1_byte, uint8_t b2_byte) {
  return mask_from_bytes(kDotButtons, b1_byte, b2_byte);
}

bool spaceball_dot_right_handed(uint8_t b1_byte) {
  return (b1_byte & kRightHandedBit) != 0;
}

void spaceball_dot_bytes(uint16_t mask, bool right_handed, uint8_t& b1_byte, uint8_t& b2_byte) {
  bytes_from_mask(kDotButtons, mask, b1_byte, b2_byte);
  if (right_handed) b1_byte = static_cast<uint8_t>(b1_byte | kRightHandedBit);
}

uint16_t spaceball_read_uint16(const uint8_t* bytes) {
  return static_cast<uint16_t>((bytes[0] << 8) | bytes[1]);
}

void spaceball_write_uint16(uint16_t value, uint8_t* bytes) {
  bytes[0] = static_cast<uint8_t>(value >> 8);
  bytes[1] = static_cast<uint8_t>(value);
}

}  // namespace ballmouse
