#include "spaceorb_commands.h"

#include "spaceorb_wire.h"

namespace ballmouse {

namespace {

// 3.6: the low 7 bits of the period go in the second data byte, the upper 4 in the first.
constexpr uint8_t kPeriodLowBits = 7;

size_t encode_bare(uint8_t header, uint8_t* out, size_t capacity) {
  if (capacity < 2) return 0;
  out[0] = header;
  out[1] = kSpaceOrbTerminator;
  return 2;
}

}  // namespace

size_t spaceorb_encode_period(uint16_t period_ms, uint8_t* out, size_t capacity) {
  if (period_ms > kSpaceOrbMaxPeriodMs || capacity < 4) return 0;
  out[0] = kSpaceOrbPeriodCommand;
  out[1] = spaceorb_data_byte(static_cast<uint8_t>(period_ms >> kPeriodLowBits));
  out[2] = spaceorb_data_byte(static_cast<uint8_t>(period_ms));
  out[3] = kSpaceOrbTerminator;
  return 4;
}

size_t spaceorb_encode_null_region(uint8_t value, uint8_t* out, size_t capacity) {
  if (value > kSpaceOrbMaxNullRegion || capacity < 3) return 0;
  out[0] = kSpaceOrbNullRegionCommand;
  out[1] = spaceorb_data_byte(value);
  out[2] = kSpaceOrbTerminator;
  return 3;
}

size_t spaceorb_encode_null_region_query(uint8_t* out, size_t capacity) {
  return encode_bare(kSpaceOrbNullRegionQuery, out, capacity);
}

size_t spaceorb_encode_ball_request(uint8_t* out, size_t capacity) {
  return encode_bare(kSpaceOrbBallRequest, out, capacity);
}

size_t spaceorb_encode_info_query(uint8_t* out, size_t capacity) {
  return encode_bare(kSpaceOrbInfoQuery, out, capacity);
}

size_t spaceorb_init_command(uint8_t index, uint8_t* out, size_t capacity) {
  switch (index) {
    case 0:
      return spaceorb_encode_info_query(out, capacity);
    case 1:
      return spaceorb_encode_period(kSpaceOrbDefaultPeriodMs, out, capacity);
    default:
      return 0;
  }
}

}  // namespace ballmouse
