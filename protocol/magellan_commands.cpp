#include "magellan_commands.h"

#include "magellan_wire.h"

namespace ballmouse {

namespace {

size_t encode_one(uint8_t header, uint8_t value, uint8_t* out, size_t capacity) {
  return magellan_encode_nibble_packet(header, &value, 1, out, capacity);
}

size_t encode_two(uint8_t header, uint8_t first, uint8_t second, uint8_t* out, size_t capacity) {
  const uint8_t nibbles[2] = {first, second};
  return magellan_encode_nibble_packet(header, nibbles, 2, out, capacity);
}

// docs/protocols.md §2.2: `Q` after a command letter means "query".
size_t encode_query(uint8_t header, uint8_t* out, size_t capacity) {
  const char query = 'Q';
  return magellan_encode_text_packet(header, &query, 1, out, capacity);
}

// docs/protocols.md §2.7: a lone CR ends whatever half-sent command the device still holds.
size_t encode_clear(uint8_t* out, size_t capacity) {
  if (capacity < 1) return 0;
  out[0] = '\r';
  return 1;
}

// docs/protocols.md §2.3: bit 3 switches the beep on (or all LEDs), bits 2-0 the duration.
uint8_t duration_setting(bool flag, uint8_t duration_index) {
  return static_cast<uint8_t>((flag ? 0x08 : 0x00) | (duration_index & 0x07));
}

}  // namespace

size_t magellan_encode_mode(uint8_t mode, uint8_t* out, size_t capacity) {
  return encode_one('m', mode, out, capacity);
}

size_t magellan_encode_config(uint8_t mode, uint8_t options, uint8_t* out, size_t capacity) {
  return encode_two('c', mode, options, out, capacity);
}

size_t magellan_encode_period(uint8_t max_code, uint8_t min_code, uint8_t* out, size_t capacity) {
  return encode_two('p', max_code, min_code, out, capacity);
}

size_t magellan_encode_sensitivity(uint8_t translation, uint8_t rotation, uint8_t* out,
                                   size_t capacity) {
  return encode_two('q', translation, rotation, out, capacity);
}

size_t magellan_encode_null_radius(uint8_t radius, uint8_t* out, size_t capacity) {
  return encode_one('n', radius, out, capacity);
}

size_t magellan_encode_rezero(uint8_t* out, size_t capacity) {
  return magellan_encode_nibble_packet('z', nullptr, 0, out, capacity);
}

size_t magellan_encode_beep(bool on, uint8_t duration_index, uint8_t* out, size_t capacity) {
  return encode_one('b', duration_setting(on, duration_index), out, capacity);
}

size_t magellan_encode_flasher(bool all_leds, uint8_t duration_index, uint8_t* out,
                               size_t capacity) {
  return encode_one('f', duration_setting(all_leds, duration_index), out, capacity);
}

size_t magellan_encode_leds(uint8_t leds, uint8_t* out, size_t capacity) {
  const uint8_t nibbles[3] = {leds, 0, 0};
  return magellan_encode_nibble_packet('l', nibbles, 3, out, capacity);
}

size_t magellan_encode_mode_query(uint8_t* out, size_t capacity) {
  return encode_query('m', out, capacity);
}

size_t magellan_encode_config_query(uint8_t* out, size_t capacity) {
  return encode_query('c', out, capacity);
}

size_t magellan_encode_period_query(uint8_t* out, size_t capacity) {
  return encode_query('p', out, capacity);
}

size_t magellan_encode_sensitivity_query(uint8_t* out, size_t capacity) {
  return encode_query('q', out, capacity);
}

size_t magellan_encode_null_radius_query(uint8_t* out, size_t capacity) {
  return encode_query('n', out, capacity);
}

size_t magellan_encode_leds_query(uint8_t* out, size_t capacity) {
  return encode_query('l', out, capacity);
}

size_t magellan_encode_key_query(uint8_t* out, size_t capacity) {
  return encode_query('k', out, capacity);
}

size_t magellan_encode_version_query(uint8_t* out, size_t capacity) {
  return encode_query('v', out, capacity);
}

size_t magellan_encode_data_query(uint8_t* out, size_t capacity) {
  return encode_query('d', out, capacity);
}

size_t magellan_init_command(bool compressed, uint8_t index, uint8_t* out, size_t capacity) {
  const uint8_t mode = kMagellanModeTranslation | kMagellanModeRotation;
  // 2.7 writes the uncompressed step as `c32`, but 2 is the nibble character `B` (2.2), as in
  // spacenavd's `c3B`; the compressed step `c33` is already nibble-coded.
  const uint8_t options =
      static_cast<uint8_t>(kMagellanOptionExtkey | (compressed ? kMagellanOptionCompress : 0));
  switch (index) {
    case 0:
      return encode_clear(out, capacity);
    case 1:
      return magellan_encode_version_query(out, capacity);
    case 2:
      return magellan_encode_mode(mode, out, capacity);
    case 3:
      return magellan_encode_config(mode, options, out, capacity);
    case 4:
      return magellan_encode_period(1, 1, out, capacity);  // pAA: 40 ms / 40 ms
    case 5:
      return magellan_encode_null_radius(8, out, capacity);
    case 6:
      return magellan_encode_rezero(out, capacity);
    case 7:
      return magellan_encode_key_query(out, capacity);
    default:
      return 0;
  }
}

size_t magellan_encode_probe(uint8_t* out, size_t capacity) {
  if (encode_clear(out, capacity) == 0) return 0;
  const size_t query_length = magellan_encode_version_query(out + 1, capacity - 1);
  return query_length == 0 ? 0 : 1 + query_length;
}

}  // namespace ballmouse
