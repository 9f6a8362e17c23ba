// Reports checked against fixed bytes worked out by hand from the documents, not from
// protocol/'s mapping: one motion packet and one button packet of each family, written byte for
// byte from docs/protocols.md, go onto the line of an initialised device at rest, in each
// personality, and the first reports after them must be exactly the bytes docs/bridge.md gives
// for them with the default settings otherwise (sensitivity 1.0, dead zone 4, identity map,
// section 6). Reports 1 and 2 are laid out alike in both personalities (section 2); report 3 is
// 7 bytes in spacemouse-pro, 3 in generic.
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
  std::string motion;
  std::vector<std::uint8_t> translation;  // report 1, ID first
  std::vector<std::uint8_t> rotation;     // report 2
  std::string button_1;                   // a packet with only serial button 1 held
};

// docs/bridge.md §4.3: serial button 1 is usage 13 in spacemouse-pro (bit 12 of the bitmap),
// usage 1 in generic (bit 0).
const std::vector<std::uint8_t> kButton1Pro = {0x03, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00};
const std::vector<std::uint8_t> kButton1Generic = {0x03, 0x01, 0x00};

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

// §3.2, §3.3: K, period 100 (in 10 ms), status with button A (bit 0, §6), reserved, check.
std::string spaceorb_k_packet_button_a() {
  const std::uint8_t check = ('K' ^ 100 ^ 0x01 ^ 0x00) & 0x7F;
  return {'K', static_cast<char>(0x80 | 100), static_cast<char>(0x81), static_cast<char>(0x80),
          static_cast<char>(0x80 | check)};
}

// Spaceball (§1.4): D, period 0x0010, Tx Ty Tz Rx Ry Rz = 4000 −2000 8000 800 −320 1600 as
// big-endian int16 (no byte needs an escape), CR. Canonical = wire (§5). Scaled half away from
// zero (docs/bridge.md §4.2): 4000·2867/2^16 = 174.99 → 175, −87.49 → −87, 349.98 → 350;
// 800·7/2^5 = 175, −70, 350. USB frame (§4.1): X = tx 175, Y = −tz −350, Z = −ty 87,
// Rx = rx 175, Ry = −rz −350, Rz = −ry 70. Button 1 (§1.7, §6): K, b1 40, b2 41 (B1), CR.
//
// Magellan (§2.2, §2.4): d, then X Y Z A B C = 400 −200 80 160 −40 −400 as value + 32768 in four
// nibble characters of `0AB3D56GH9:K<MN?`, CR. Canonical [X, Y, −Z, A, B, −C] = 400 −200 −80 160
// −40 400; ·7/2^3 = 350 −175 −70 140 −35 350. USB: X 350, Y 70, Z 175, Rx 140, Ry −350, Rz 35.
// Key 1 (§2.5, §6): k, n1 = 1 (`A`), n2 = n3 = 0, CR.
//
// SpaceOrb (§3.4): X Y Z x y z = 508 −254 100 −508 200 −50, canonical as they are;
// ·353/2^9 = 350.2 → 350, −175.1 → −175, 68.9 → 69, −350, 137.9 → 138, −34.5 → −34.
// USB: X 350, Y −69, Z 175, Rx −350, Ry 34, Rz −138. Button A: spaceorb_k_packet_button_a().
const FixedVector kVectors[] = {
    {"spaceball_3003",
     "3003",
     std::string("D\x00\x10\x0F\xA0\xF8\x30\x1F\x40\x03\x20\xFE\xC0\x06\x40\r", 16),
     {0x01, 0xAF, 0x00, 0xA2, 0xFE, 0x57, 0x00},
     {0x02, 0xAF, 0x00, 0xA2, 0xFE, 0x46, 0x00},
     "K@A\r"},
    {"magellan",
     "magellan",
     "dHA90G?3HH050H0:0G?MHGNG0\r",
     {0x01, 0x5E, 0x01, 0x46, 0x00, 0xAF, 0x00},
     {0x02, 0x8C, 0x00, 0xA2, 0xFE, 0x23, 0x00},
     "kA00\r"},
    {"spaceorb",
     "spaceorb",
     spaceorb_d_packet({508, -254, 100, -508, 200, -50}),
     {0x01, 0x5E, 0x01, 0xBB, 0xFF, 0xAF, 0x00},
     {0x02, 0xA2, 0xFE, 0x22, 0x00, 0x76, 0xFF},
     spaceorb_k_packet_button_a()},
};

struct Case {
  FixedVector vector;
  Personality personality;
};

void PrintTo(const Case& test_case, std::ostream* out) {
  *out << test_case.vector.model;
}

std::vector<Case> every_case() {
  std::vector<Case> cases;
  for (const FixedVector& vector : kVectors) {
    for (const Personality personality : {Personality::spacemouse_pro, Personality::generic})
      cases.push_back({vector, personality});
  }
  return cases;
}

class FixedVectorTest : public BridgeTest, public testing::WithParamInterface<Case> {
 protected:
  // The first report of each ID that `bytes` on the line bring.
  std::vector<std::vector<std::uint8_t>> first_reports_after(const std::string& bytes) {
    bridge_.take_reports();
    bridge_.serial().send_noise(bytes);
    bridge_.run_for(milliseconds(100));
    std::vector<std::vector<std::uint8_t>> first(4);
    for (const InputReport& report : bridge_.take_reports()) {
      if (report.bytes[0] < first.size() && first[report.bytes[0]].empty())
        first[report.bytes[0]] = report.bytes;
    }
    return first;
  }
};

TEST_P(FixedVectorTest, TheFirstReportsAreTheDocumentsBytes) {
  const FixedVector& vector = GetParam().vector;
  BridgeSettings settings = default_bridge_settings();
  settings.personality = GetParam().personality;
  bridge_.connect_device(vector.model);
  ASSERT_NO_FATAL_FAILURE(enumerate());
  ASSERT_TRUE(bridge_.wait_until_device_ready(ready_within(vector.model)));
  if (settings.personality != default_bridge_settings().personality) {
    ASSERT_TRUE(bridge_.write_settings(settings).ok());
    const auto device = bridge_.wait_for_reenumeration(milliseconds(1000));
    ASSERT_TRUE(device.has_value() && device->ok()) << "the personality switch did not enumerate";
  }
  bridge_.run_for(milliseconds(500));

  const auto motion = first_reports_after(vector.motion);
  EXPECT_EQ(motion[1], vector.translation);
  EXPECT_EQ(motion[2], vector.rotation);
  const auto buttons = first_reports_after(vector.button_1);
  EXPECT_EQ(buttons[3],
            settings.personality == Personality::generic ? kButton1Generic : kButton1Pro);
}

std::string case_name(const testing::TestParamInfo<Case>& test_case) {
  return std::string(test_case.param.vector.name) +
         (test_case.param.personality == Personality::generic ? "_generic" : "_spacemouse_pro");
}

INSTANTIATE_TEST_SUITE_P(EveryFamilyAndPersonality, FixedVectorTest,
                         testing::ValuesIn(every_case()), case_name);

}  // namespace
}  // namespace ballmouse::sim
