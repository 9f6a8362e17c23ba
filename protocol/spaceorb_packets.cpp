#include "spaceorb_packets.h"

#include "spaceorb_wire.h"

namespace ballmouse {

namespace {

// Appends the check byte (3.2) after the `length` bytes already in `out`.
size_t close_packet(uint8_t* out, size_t length) {
  out[length] = spaceorb_check_byte(out, length);
  return length + 1;
}

}  // namespace

size_t spaceorb_encode_ball_packet(uint8_t buttons, const int16_t values[kAxisCount], uint8_t* out,
                                   size_t capacity) {
  if (capacity < kSpaceOrbBallPacketLength) return 0;
  out[0] = kSpaceOrbBallHeader;
  out[1] = spaceorb_data_byte(buttons);
  spaceorb_pack_ball(values, out + 2);
  return close_packet(out, 2 + kSpaceOrbBallDataLength);
}

size_t spaceorb_encode_key_packet(uint8_t period_10ms, uint8_t buttons, uint8_t* out,
                                  size_t capacity) {
  if (capacity < kSpaceOrbKeyPacketLength) return 0;
  out[0] = kSpaceOrbKeyHeader;
  out[1] = spaceorb_data_byte(period_10ms);
  out[2] = spaceorb_data_byte(buttons);
  out[3] = spaceorb_data_byte(0);
  return close_packet(out, 4);
}

size_t spaceorb_encode_error_packet(uint8_t flags, uint8_t* out, size_t capacity) {
  if (capacity < kSpaceOrbErrorPacketLength) return 0;
  out[0] = kSpaceOrbErrorHeader;
  out[1] = spaceorb_data_byte(flags);
  out[2] = spaceorb_data_byte(0);
  return close_packet(out, 3);
}

size_t spaceorb_encode_null_region_packet(uint8_t value, uint8_t* out, size_t capacity) {
  if (capacity < kSpaceOrbNullRegionPacketLength) return 0;
  out[0] = kSpaceOrbNullRegionHeader;
  out[1] = spaceorb_data_byte(value);
  return close_packet(out, 2);
}

size_t spaceorb_encode_text_packet(uint8_t header, const char* text, size_t length, uint8_t* out,
                                   size_t capacity) {
  if (capacity < length + kSpaceOrbMinTextPacketLength) return 0;
  out[0] = header;
  for (size_t i = 0; i < length; ++i)
    out[1 + i] = spaceorb_data_byte(static_cast<uint8_t>(text[i]));
  return close_packet(out, 1 + length);
}

}  // namespace ballmouse
