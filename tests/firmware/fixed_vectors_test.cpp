// Reports checked against fixed bytes worked out by hand from the documents, not from
// protocol/'s mapping: one motion packet of each family, written byte for byte from
// docs/protocols.md, goes onto the line of an initialised device at rest, and the first reports
// 1 and 2 after it must be exactly the bytes docs/bridge.md gives for it with the default
// settings (spacemouse-pro; sensitivity 1.0, dead zone 4, identity map, section 6). Report 1 and
// 2 are laid out alike in both personalities (section 2).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/firmware/bridge_test.h"

namespace ballmouse::sim {
namespace {

struct FixedVector {
  const char* name;  // the test's
  const char* model;
  std::string packet;
  std::vector<std::uint8_t> translation;  // report 1, ID first
  std::vector<std::uint8_t> rotation;     // report 2
};

void PrintTo(const FixedVector& vector, std::ostream* out) {
  *out << vector.model;
}

// docs/protocols.md §3.2 and §3.4, by hand: six 10-bit two's-complement values, most significant
// bit first, then three zero bits, cut into nine 7-bit groups, each XORed with a letter of
// `SpaceWare` and sent with bit 7 set; the packet ends in the check byte.
std::string spaceorb_d_packet(const std::array<int, 6>& values) {
  std::uint64_t bits = 0;
  for (const int value : values)
    bits = bits << 10 | (static_cast<std::uint64_t>(value) & 0x3FF);
  bits <<= 3;
  std::string packet = {'D', static_cast<char>(0x80)};  // no button held (3.5)
  const char* key = "SpaceWare";
  for (int i = 0; i < 9; ++i) {
    const auto group = static_cast<std::uint8_t>(bits >> (56 - 7 * i) & 0x7F);
    packet += static_cast<char>(0x80 | (group ^ static_cast<std::uint8_t>(key[i])));
  }
  std::uint8_t check = 0;
  for (const char byte : packet)
    check ^= static_cast<std::uint8_t>(byte) & 0x7F;
  return packet + static_cast<char>(0x80 | check);
}

// Spaceball (§1.4): D, period 0x0010, Tx Ty Tz Rx Ry Rz = 4000 −2000 8000 800 −320 1600 as
// big-endian int16 (no byte needs an escape), CR. Canonical = wire (§5). Scaled half away from
// zero (docs/bridge.md §4.2): 4000·2867/2^16 = 174.99 → 175, −87.49 → −87, 349.98 → 350;
// 800·7/2^5 = 175, −70, 350. USB frame (§4.1): X = tx 175, Y = −tz −350, Z = −ty 87,
// Rx = rx 175, Ry = −rz −350, Rz = −ry 70.
//
// Magellan (§2.2, §2.4): d, then X Y Z A B C = 400 −200 80 160 −40 −400 as value + 32768 in four
// nibble characters of `0AB3D56GH9:K<MN?`, CR. Canonical [X, Y, −Z, A, B, −C] = 400 −200 −80 160
// −40 400; ·7/2^3 = 350 −175 −70 140 −35 350. USB: X 350, Y 70, Z 175, Rx 140, Ry −350, Rz 35.
//
// SpaceOrb (§3.4): X Y Z x y z = 508 −254 100 −508 200 −50, canonical as they are;
// ·353/2^9 = 350.2 → 350, −175.1 → −175, 68.9 → 69, −350, 137.9 → 138, −34.5 → −34.
// USB: X 350, Y −69, Z 175, Rx −350, Ry 34, Rz −138.
const FixedVector kVectors[] = {
    {"spaceball_3003",
     "3003",
     std::string("D\x00\x10\x0F\xA0\xF8\x30\x1F\x40\x03\x20\xFE\xC0\x06\x40\r", 16),
     {0x01, 0xAF, 0x00, 0xA2, 0xFE, 0x57, 0x00},
     {0x02, 0xAF, 0x00, 0xA2, 0xFE, 0x46, 0x00}},
    {"magellan",
     "magellan",
     "dHA90G?3HH050H0:0G?MHGNG0\r",
     {0x01, 0x5E, 0x01, 0x46, 0x00, 0xAF, 0x00},
     {0x02, 0x8C, 0x00, 0xA2, 0xFE, 0x23, 0x00}},
    {"spaceorb",
     "spaceorb",
     spaceorb_d_packet({508, -254, 100, -508, 200, -50}),
     {0x01, 0x5E, 0x01, 0xBB, 0xFF, 0xAF, 0x00},
     {0x02, 0xA2, 0xFE, 0x22, 0x00, 0x76, 0xFF}},
};

class FixedVectorTest : public BridgeTest, public testing::WithParamInterface<FixedVector> {};

TEST_P(FixedVectorTest, TheFirstReportsAreTheDocumentsBytes) {
  const FixedVector& vector = GetParam();
  bridge_.connect_device(vector.model);
  ASSERT_NO_FATAL_FAILURE(enumerate());
  ASSERT_TRUE(bridge_.wait_until_device_ready(ready_within(vector.model)));
  bridge_.run_for(milliseconds(500));
  bridge_.take_reports();

  bridge_.serial().send_noise(vector.packet);
  bridge_.run_for(milliseconds(100));
  std::vector<std::uint8_t> translation, rotation;
  for (const InputReport& report : bridge_.take_reports()) {
    if (report.bytes[0] == 1 && translation.empty()) translation = report.bytes;
    if (report.bytes[0] == 2 && rotation.empty()) rotation = report.bytes;
  }
  EXPECT_EQ(translation, vector.translation);
  EXPECT_EQ(rotation, vector.rotation);
}

std::string vector_name(const testing::TestParamInfo<FixedVector>& vector) {
  return vector.param.name;
}

INSTANTIATE_TEST_SUITE_P(OneModelAFamily, FixedVectorTest, testing::ValuesIn(kVectors),
                         vector_name);

}  // namespace
}  // namespace ballmouse::sim
