// The Spaceball wire coding, in one place for both directions: escapes and printable-mode
// characters (docs/protocols.md §1.2, §1.3), the button bit tables (1.7, 6) and big-endian
// values. The decoder reads packets with it; the emulator and the tests build packets with it.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace ballmouse {

constexpr uint8_t kSpaceballXon = 0x11;
constexpr uint8_t kSpaceballXoff = 0x13;
constexpr uint8_t kSpaceballCr = 0x0D;
constexpr uint8_t kSpaceballLf = 0x0A;
constexpr uint8_t kSpaceballEscape = '^';

// docs/protocols.md §8.2: decoded bytes, header included, terminator excluded.
constexpr uint8_t kSpaceballMaxPacketLength = 64;
// docs/protocols.md §1.4: decoded lengths, header included.
constexpr uint8_t kSpaceballMotionLength = 15;
constexpr uint8_t kSpaceballButtonLength = 3;
// docs/protocols.md §1.1: the most a command to the ball may hold before its CR.
constexpr uint8_t kSpaceballMaxCommandLength = 15;

// The communications modes of the `C` command (1.6): binary or printable coding, each with a
// CR or a CR LF terminator.
enum class SpaceballCommMode : uint8_t { binary, binary_crlf, printable, printable_crlf };

// Binary mode (1.2): XON, XOFF, CR and `^` never appear raw in a payload.
bool spaceball_needs_escape(uint8_t byte);
// The character sent after `^` for a byte that needs an escape.
uint8_t spaceball_escape_code(uint8_t byte);
// The data byte that `^` + code stands for. False for any code but Q, S, M and `^` (8.2).
bool spaceball_unescape(uint8_t code, uint8_t& byte);

// A 6-bit value as one character and back (1.3; also the `P` and `F` arguments of 1.6):
// 40|v, except 3F which is sent as `?` so that DEL never appears.
uint8_t spaceball_six_bit_char(uint8_t value);
uint8_t spaceball_six_bit_value(uint8_t character);
// Printable mode sends a payload unchanged up to the first byte this rejects.
bool spaceball_is_printable(uint8_t byte);

// Writes one device packet: the header byte, the payload coded for `mode`, and the terminator.
// Returns the byte count, or 0 when it does not fit in `capacity`.
size_t spaceball_encode_packet(uint8_t header, const uint8_t* payload, size_t length,
                               SpaceballCommMode mode, uint8_t* out, size_t capacity);

// `K` packet bytes b1, b2 (1.7) to the mask of section 6, and back (with the constant bit 6).
uint16_t spaceball_k_mask(uint8_t b1, uint8_t b2);
void spaceball_k_bytes(uint16_t mask, uint8_t& b1, uint8_t& b2);

// `.` packet bytes (1.7) to the mask of section 6, and back. The orientation bit is set for a
// right-handed ball; it is not a button.
uint16_t spaceball_dot_mask(uint8_t b1, uint8_t b2);
bool spaceball_dot_right_handed(uint8_t b1);
void spaceball_dot_bytes(uint16_t mask, bool right_handed, uint8_t& b1, uint8_t& b2);

// 16-bit two's complement, high byte first (1.2).
uint16_t spaceball_read_uint16(const uint8_t* bytes);
void spaceball_write_uint16(uint16_t value, uint8_t* bytes);

}  // namespace ballmouse
