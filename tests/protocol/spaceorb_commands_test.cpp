// The SpaceOrb host commands (docs/protocols.md §3.6, §9) and the device packet encoders the
// emulator uses (3.2-3.4), byte for byte.
#include "protocol/spaceorb_commands.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "protocol/spaceorb_packets.h"

namespace ballmouse {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <typename Encode>
Bytes encoded(Encode encode, std::size_t capacity = 80) {
  std::vector<std::uint8_t> out(capacity);
  out.resize(encode(out.data(), out.size()));
  return out;
}

TEST(SpaceOrbCommands, PeriodIsElevenBitsSplitFourAndSeven) {
  // 3.6: `1000 pppp` `1ppp pppp`; 33 ms is the power-up default.
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_period(33, out, n); }),
            (Bytes{'P', 0x80, 0xA1, '\r'}));
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_period(0x5A5, out, n); }),
            (Bytes{'P', 0x8B, 0xA5, '\r'}));
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_period(2047, out, n); }),
            (Bytes{'P', 0x8F, 0xFF, '\r'}));
}

TEST(SpaceOrbCommands, PeriodZeroStopsSensing) {
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_period(0, out, n); }),
            (Bytes{'P', 0x80, 0x80, '\r'}));
}

TEST(SpaceOrbCommands, PeriodAboveElevenBitsIsRefused) {
  EXPECT_TRUE(
      encoded([](auto out, auto n) { return spaceorb_encode_period(2048, out, n); }).empty());
}

TEST(SpaceOrbCommands, NullRegionIsOneSevenBitDataByte) {
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_null_region(0x20, out, n); }),
            (Bytes{'N', 0xA0, '\r'}));
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_null_region(0, out, n); }),
            (Bytes{'N', 0x80, '\r'}));
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_null_region(127, out, n); }),
            (Bytes{'N', 0xFF, '\r'}));
  EXPECT_TRUE(
      encoded([](auto out, auto n) { return spaceorb_encode_null_region(128, out, n); }).empty());
}

TEST(SpaceOrbCommands, QueriesAreAHeaderAndCarriageReturn) {
  EXPECT_EQ(encoded(spaceorb_encode_null_region_query), (Bytes{'n', '\r'}));
  EXPECT_EQ(encoded(spaceorb_encode_ball_request), (Bytes{'d', '\r'}));
  EXPECT_EQ(encoded(spaceorb_encode_info_query), (Bytes{'?', '\r'}));
}

TEST(SpaceOrbCommands, TooSmallABufferGivesNothing) {
  std::array<std::uint8_t, 8> out{};
  EXPECT_EQ(spaceorb_encode_period(33, out.data(), 3), 0u);
  EXPECT_EQ(spaceorb_encode_null_region(1, out.data(), 2), 0u);
  EXPECT_EQ(spaceorb_encode_null_region_query(out.data(), 1), 0u);
  EXPECT_EQ(spaceorb_encode_ball_request(out.data(), 1), 0u);
  EXPECT_EQ(spaceorb_encode_info_query(out.data(), 0), 0u);
  EXPECT_EQ(spaceorb_init_command(0, out.data(), 1), 0u);
  EXPECT_EQ(out, (std::array<std::uint8_t, 8>{}));
}

TEST(SpaceOrbCommands, InitIdentifiesThenRestoresTheDefaultPeriod) {
  std::vector<Bytes> sequence;
  for (std::uint8_t index = 0;; ++index) {
    const Bytes command =
        encoded([index](auto out, auto n) { return spaceorb_init_command(index, out, n); });
    if (command.empty()) break;
    sequence.push_back(command);
  }
  EXPECT_EQ(sequence, (std::vector<Bytes>{{'?', '\r'}, {'P', 0x80, 0xA1, '\r'}}));
}

TEST(SpaceOrbPackets, BallPacketCodesTheValuesWithSpaceWare) {
  // Worked by hand from 3.4 (see spaceorb_decoder_test.cpp): X -512, Y 511, Z 3, x -1, y 1, z 341.
  const std::int16_t values[kAxisCount] = {-512, 511, 3, -1, 1, 341};
  EXPECT_EQ(
      encoded([&](auto out, auto n) { return spaceorb_encode_ball_packet(0x05, values, out, n); }),
      (Bytes{0x44, 0x85, 0x93, 0xF7, 0x9F, 0xE3, 0x9A, 0xAB, 0xE1, 0xA7, 0xCD, 0xE3}));
}

TEST(SpaceOrbPackets, RestBallPacketIsTheKeyItself) {
  const std::int16_t zero[kAxisCount] = {};
  EXPECT_EQ(encoded([&](auto out, auto n) { return spaceorb_encode_ball_packet(0, zero, out, n); }),
            (Bytes{0x44, 0x80, 'S' | 0x80, 'p' | 0x80, 'a' | 0x80, 'c' | 0x80, 'e' | 0x80,
                   'W' | 0x80, 'a' | 0x80, 'r' | 0x80, 'e' | 0x80, 0xA1}));
}

TEST(SpaceOrbPackets, BallValuesOutsideTenBitsAreClamped) {
  const std::int16_t wide[kAxisCount] = {-32768, 32767, 3, -1, 1, 341};
  const std::int16_t clamped[kAxisCount] = {-512, 511, 3, -1, 1, 341};
  EXPECT_EQ(
      encoded([&](auto out, auto n) { return spaceorb_encode_ball_packet(0, wide, out, n); }),
      encoded([&](auto out, auto n) { return spaceorb_encode_ball_packet(0, clamped, out, n); }));
}

TEST(SpaceOrbPackets, KeyErrorAndNullRegionPackets) {
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_key_packet(100, 0x41, out, n); }),
            (Bytes{0x4B, 0xE4, 0xC1, 0x80, 0xEE}));
  EXPECT_EQ(encoded([](auto out, auto n) { return spaceorb_encode_error_packet(0x05, out, n); }),
            (Bytes{0x45, 0x85, 0x80, 0xC0}));
  EXPECT_EQ(
      encoded([](auto out, auto n) { return spaceorb_encode_null_region_packet(0x20, out, n); }),
      (Bytes{0x4E, 0xA0, 0xEE}));
}

TEST(SpaceOrbPackets, TextPacketSetsBitSevenAndEndsWithTheCheck) {
  constexpr std::string_view text = "2 8bit";
  // 3.2: check = ('!' ^ '2' ^ ' ' ^ '8' ^ 'b' ^ 'i' ^ 't') = 74, so the check byte is F4.
  EXPECT_EQ(encoded([&](auto out, auto n) {
              return spaceorb_encode_text_packet('!', text.data(), text.size(), out, n);
            }),
            (Bytes{'!', 0xB2, 0xA0, 0xB8, 0xE2, 0xE9, 0xF4, 0xF4}));
}

TEST(SpaceOrbPackets, TooSmallABufferGivesNothing) {
  std::array<std::uint8_t, 16> out{};
  const std::int16_t zero[kAxisCount] = {};
  EXPECT_EQ(spaceorb_encode_ball_packet(0, zero, out.data(), 11), 0u);
  EXPECT_EQ(spaceorb_encode_key_packet(0, 0, out.data(), 4), 0u);
  EXPECT_EQ(spaceorb_encode_error_packet(0, out.data(), 3), 0u);
  EXPECT_EQ(spaceorb_encode_null_region_packet(0, out.data(), 2), 0u);
  EXPECT_EQ(spaceorb_encode_text_packet('R', "abc", 3, out.data(), 4), 0u);
  EXPECT_EQ(out, (std::array<std::uint8_t, 16>{}));
}

}  // namespace
}  // namespace ballmouse
