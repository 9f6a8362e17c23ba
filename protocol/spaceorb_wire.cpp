#include "spaceorb_wire.h"

namespace ballmouse {

namespace {

// 3.4 step 2: D1..D9 are XORed, in order, with these characters.
const uint8_t kSpaceWareKey[kSpaceOrbBallDataLength] = {'S', 'p', 'a', 'c', 'e',
                                                        'W', 'a', 'r', 'e'};

// 3.4 step 3: the 63 payload bits (7 per data byte) hold six 10-bit values, then 3 pad bits.
constexpr uint8_t kBitsPerDataByte = 7;
constexpr uint8_t kBitsPerValue = 10;
constexpr uint16_t kValueMask = 0x3FF;
constexpr uint16_t kValueSignBit = 0x200;
constexpr int16_t kValueModulus = 1024;

struct FixedLength {
  uint8_t header;
  uint8_t length;
};

const FixedLength kFixedLengths[] = {
    {kSpaceOrbBallHeader, kSpaceOrbBallPacketLength},
    {kSpaceOrbKeyHeader, kSpaceOrbKeyPacketLength},
    {kSpaceOrbErrorHeader, kSpaceOrbErrorPacketLength},
    {kSpaceOrbNullRegionHeader, kSpaceOrbNullRegionPacketLength},
};

uint8_t xor_of(const uint8_t* bytes, size_t length) {
  uint8_t sum = 0;
  for (size_t i = 0; i < length; ++i)
    sum = static_cast<uint8_t>(sum ^ bytes[i]);
  return static_cast<uint8_t>(sum & kSpaceOrbPayloadMask);
}

// Bit `index` of the payload bit stream, counted from the most significant bit of D1.
uint8_t stream_bit(const uint8_t plain[kSpaceOrbBallDataLength], uint8_t index) {
  const uint8_t shift = static_cast<uint8_t>(kBitsPerDataByte - 1 - index % kBitsPerDataByte);
  return static_cast<uint8_t>((plain[index / kBitsPerDataByte] >> shift) & 1);
}

void set_stream_bit(uint8_t plain[kSpaceOrbBallDataLength], uint8_t index) {
  const uint8_t shift = static_cast<uint8_t>(kBitsPerDataByte - 1 - index % kBitsPerDataByte);
  plain[index / kBitsPerDataByte] =
      static_cast<uint8_t>(plain[index / kBitsPerDataByte] | 1 << shift);
}

int16_t clamp_value(int16_t value) {
  if (value < kSpaceOrbMinValue) return kSpaceOrbMinValue;
  if (value > kSpaceOrbMaxValue) return kSpaceOrbMaxValue;
  return value;
}

}  // namespace

uint8_t spaceorb_packet_length(uint8_t header) {
  for (const FixedLength& entry : kFixedLengths) {
    if (entry.header == header) return entry.length;
  }
  return 0;
}

uint8_t spaceorb_check_byte(const uint8_t* bytes, size_t length) {
  return spaceorb_data_byte(xor_of(bytes, length));
}

bool spaceorb_check_holds(const uint8_t* packet, size_t length) {
  return xor_of(packet, length) == 0;
}

void spaceorb_unpack_ball(const uint8_t data[kSpaceOrbBallDataLength], int16_t values[kAxisCount]) {
  uint8_t plain[kSpaceOrbBallDataLength];
  for (uint8_t i = 0; i < kSpaceOrbBallDataLength; ++i) {
    plain[i] = static_cast<uint8_t>((data[i] ^ kSpaceWareKey[i]) & kSpaceOrbPayloadMask);
  }
  for (uint8_t axis = 0; axis < kAxisCount; ++axis) {
    uint16_t bits = 0;
    for (uint8_t bit = 0; bit < kBitsPerValue; ++bit) {
      const uint8_t index = static_cast<uint8_t>(axis * kBitsPerValue + bit);
      bits = static_cast<uint16_t>(bits << 1 | stream_bit(plain, index));
    }
    // 3.4 step 4: two's complement with the sign in bit 9.
    values[axis] = (bits & kValueSignBit) != 0 ? static_cast<int16_t>(bits - kValueModulus)
                                               : static_cast<int16_t>(bits);
  }
}

void spaceorb_pack_ball(const int16_t values[kAxisCount], uint8_t data[kSpaceOrbBallDataLength]) {
  uint8_t plain[kSpaceOrbBallDataLength] = {};
  for (uint8_t axis = 0; axis < kAxisCount; ++axis) {
    const uint16_t bits = static_cast<uint16_t>(clamp_value(values[axis])) & kValueMask;
    for (uint8_t bit = 0; bit < kBitsPerValue; ++bit) {
      if ((bits >> (kBitsPerValue - 1 - bit) & 1) != 0) {
        set_stream_bit(plain, static_cast<uint8_t>(axis * kBitsPerValue + bit));
      }
    }
  }
  for (uint8_t i = 0; i < kSpaceOrbBallDataLength; ++i) {
    data[i] = spaceorb_data_byte(static_cast<uint8_t>(plain[i] ^ kSpaceWareKey[i]));
  }
}

}  // namespace ballmouse
