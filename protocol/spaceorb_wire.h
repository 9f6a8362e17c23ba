// The SpaceOrb 360 / SpaceBall Avenger wire coding (docs/protocols.md §3.2 to §3.4): header and
// data bytes, packet lengths, the XOR check and the `SpaceWare`-coded ball data. One place for
// these facts, shared by the decoder, the host command encoders and the device packet encoders.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"

namespace ballmouse {

// 3.2: a header byte has bit 7 clear; every data byte and the check byte have it set.
constexpr uint8_t kSpaceOrbDataBit = 0x80;
constexpr uint8_t kSpaceOrbPayloadMask = 0x7F;
// 3.2, 8.2: a CR is a terminator packet with no content.
constexpr uint8_t kSpaceOrbTerminator = '\r';

// Device packet headers (3.3).
constexpr uint8_t kSpaceOrbBallHeader = 'D';
constexpr uint8_t kSpaceOrbKeyHeader = 'K';
constexpr uint8_t kSpaceOrbErrorHeader = 'E';
constexpr uint8_t kSpaceOrbNullRegionHeader = 'N';
constexpr uint8_t kSpaceOrbResetHeader = 'R';
constexpr uint8_t kSpaceOrbInfoHeader = '!';

// Packet lengths, header and check byte included (3.3).
constexpr uint8_t kSpaceOrbBallPacketLength = 12;       // D, status, D1..D9, check
constexpr uint8_t kSpaceOrbKeyPacketLength = 5;         // K, period, status, reserved, check
constexpr uint8_t kSpaceOrbErrorPacketLength = 4;       // E, flags, reserved, check
constexpr uint8_t kSpaceOrbNullRegionPacketLength = 3;  // N, value, check
// R and ! run to the next header; the shortest is a header and its check byte.
constexpr uint8_t kSpaceOrbMinTextPacketLength = 2;
// 8.2: the longest packet the decoder accepts, header included, for every family.
constexpr uint8_t kSpaceOrbMaxPacketLength = 64;

constexpr uint8_t kSpaceOrbBallDataLength = 9;  // D1..D9 (3.4)

// 3.4: each ball value is 10-bit two's complement.
constexpr int16_t kSpaceOrbMinValue = -512;
constexpr int16_t kSpaceOrbMaxValue = 511;

// The length of a fixed-length packet (D, K, E, N), or 0 for one that runs to the next header.
uint8_t spaceorb_packet_length(uint8_t header);

// A data byte carrying the 7-bit value `value` (bits above 6 are dropped).
inline uint8_t spaceorb_data_byte(uint8_t value) {
  return static_cast<uint8_t>((value & kSpaceOrbPayloadMask) | kSpaceOrbDataBit);
}

// The check byte for a packet whose header and data are bytes[0..length): the byte that makes
// the XOR of all of them, bit 7 cleared, zero (3.2).
uint8_t spaceorb_check_byte(const uint8_t* bytes, size_t length);

// True when the XOR of the whole packet, header and check byte included, bit 7 cleared, is 0.
bool spaceorb_check_holds(const uint8_t* packet, size_t length);

// Reads X, Y, Z, x, y, z (wire order) from D1..D9: bit 7 cleared, XORed with `SpaceWare`, then
// six 10-bit values, most significant bit first, exactly as 3.4 lays them out.
void spaceorb_unpack_ball(const uint8_t data[kSpaceOrbBallDataLength], int16_t values[kAxisCount]);

// The reverse: values are clamped to -512..511; the data bytes come out with bit 7 set.
void spaceorb_pack_ball(const int16_t values[kAxisCount], uint8_t data[kSpaceOrbBallDataLength]);

}  // namespace ballmouse
