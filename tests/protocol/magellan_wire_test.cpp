// Magellan wire coding and device packet encoders, byte for byte against
// docs/protocols.md §2.2 to §2.5.
#include "protocol/magellan_wire.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace ballmouse {
namespace {

using Encoder = std::function<std::size_t(std::uint8_t*, std::size_t)>;

std::string encoded(const Encoder& encode) {
  std::array<std::uint8_t, 80> out{};
  const std::size_t length = encode(out.data(), out.size());
  return std::string(reinterpret_cast<const char*>(out.data()), length);
}

// The encoder fits exactly its own length and refuses one byte less.
void expect_exact_capacity(const Encoder& encode, std::size_t length) {
  std::array<std::uint8_t, 80> out{};
  EXPECT_EQ(encode(out.data(), length), length);
  EXPECT_EQ(encode(out.data(), length - 1), 0u);
}

TEST(MagellanWire, NibbleCharactersAreTheTable) {
  // 2.2.
  const std::string table = "0AB3D56GH9:K<MN?";
  for (std::uint8_t value = 0; value < 16; ++value) {
    EXPECT_EQ(magellan_nibble_char(value), static_cast<std::uint8_t>(table[value])) << int{value};
  }
}

TEST(MagellanWire, OnlyTableCharactersAreNibbleCharacters) {
  const std::string table = "0AB3D56GH9:K<MN?";
  for (int c = 0; c < 256; ++c) {
    const bool in_table = c != 0 && table.find(static_cast<char>(c)) != std::string::npos;
    EXPECT_EQ(magellan_is_nibble_char(static_cast<std::uint8_t>(c)), in_table) << c;
  }
}

TEST(MagellanWire, CompressedBytesAreTheTable) {
  // 2.4, the Turbo table of [DOC-MAG], row by row.
  constexpr std::uint8_t kTable[64] = {
      0x80, 0x41, 0x42, 0x83, 0x44, 0x85, 0x86, 0x47, 0x48, 0x89, 0x8A, 0x4B, 0x8C,
      0x4D, 0x4E, 0x8F, 0x50, 0x91, 0x92, 0x53, 0x94, 0x55, 0x56, 0x97, 0x98, 0x59,
      0x5A, 0x9B, 0xDC, 0x9D, 0x9E, 0x5F, 0xE0, 0xA1, 0xA2, 0x63, 0xA4, 0x65, 0x66,
      0xA7, 0xA8, 0x69, 0x6A, 0xAB, 0x6C, 0xAD, 0xAE, 0x6F, 0xB0, 0x71, 0x72, 0xB3,
      0x74, 0xB5, 0xB6, 0x77, 0x78, 0xB9, 0xBA, 0x7B, 0xBC, 0x7D, 0x3E, 0xBF};
  for (std::uint8_t value = 0; value < 64; ++value) {
    EXPECT_EQ(magellan_compressed_byte(value), kTable[value]) << int{value};
  }
}

TEST(MagellanWire, StandardMotionPacket) {
  // 2.4: the rest packet, and value + 32768 in four nibbles, high first.
  const std::int16_t rest[kAxisCount] = {};
  EXPECT_EQ(encoded([&](auto out, auto capacity) {
              return magellan_encode_standard_motion(rest, out, capacity);
            }),
            "dH000H000H000H000H000H000\r");
  const std::int16_t values[kAxisCount] = {100, -200, 300, -1, 32767, -32768};
  EXPECT_EQ(encoded([&](auto out, auto capacity) {
              return magellan_encode_standard_motion(values, out, capacity);
            }),
            "dH06DG?3HHAB<G???????0000\r");
  expect_exact_capacity(
      [&](auto out, auto capacity) { return magellan_encode_standard_motion(rest, out, capacity); },
      26);
}

TEST(MagellanWire, CompressedMotionPacket) {
  // 2.4: see magellan_decoder_test.cpp for the arithmetic of these bytes.
  const std::int16_t rest[kAxisCount] = {};
  EXPECT_EQ(encoded([&](auto out, auto capacity) {
              return magellan_encode_compressed_motion(rest, out, capacity);
            }),
            "d\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xA1\x80\r");
  const std::int16_t values[kAxisCount] = {100, -200, 300, -1, 2047, -2048};
  EXPECT_EQ(encoded([&](auto out, auto capacity) {
              return magellan_encode_compressed_motion(values, out, capacity);
            }),
            "d\xA1\xA4\xDC\x78\xA4\x6C\x5F\xBF\xBF\xBF\x80\x80\x9D\x85\r");
  expect_exact_capacity(
      [&](auto out, auto capacity) {
        return magellan_encode_compressed_motion(rest, out, capacity);
      },
      16);
}

TEST(MagellanWire, CompressedMotionSaturatesToTwelveBits) {
  const std::int16_t beyond[kAxisCount] = {100, -200, 300, -1, 32767, -32768};
  const std::int16_t limits[kAxisCount] = {100, -200, 300, -1, 2047, -2048};
  EXPECT_EQ(encoded([&](auto out, auto capacity) {
              return magellan_encode_compressed_motion(beyond, out, capacity);
            }),
            encoded([&](auto out, auto capacity) {
              return magellan_encode_compressed_motion(limits, out, capacity);
            }));
}

TEST(MagellanWire, KeyPacket) {
  // 2.5: n1 | n2 << 4 | n3 << 8, n1 first.
  EXPECT_EQ(encoded([](auto out, auto capacity) { return magellan_encode_keys(0, out, capacity); }),
            "k000\r");
  EXPECT_EQ(
      encoded([](auto out, auto capacity) { return magellan_encode_keys(0xF18, out, capacity); }),
      "kHA?\r");
}

TEST(MagellanWire, IllegalCommandError) {
  // 2.3: e1, then the byte's high and low nibbles ('x' = 78).
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_illegal_command('x', out, capacity);
            }),
            "eAGH\r");
}

TEST(MagellanWire, TextPacketRefusesBytesThatCannotTravel) {
  const auto text = [](std::string_view body) {
    return encoded([body](auto out, auto capacity) {
      return magellan_encode_text_packet('v', body.data(), body.size(), out, capacity);
    });
  };
  EXPECT_EQ(text(" MAGELLAN"), "v MAGELLAN\r");
  EXPECT_EQ(text("a\rb"), "");
  EXPECT_EQ(text("a\nb"), "");
  EXPECT_EQ(text(std::string_view("a\0b", 3)), "");
  EXPECT_EQ(text("a\x11"), "");
  EXPECT_EQ(text("a\x13"), "");
}

}  // namespace
}  // namespace ballmouse
