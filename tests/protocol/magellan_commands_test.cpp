// Magellan host commands, byte for byte against docs/protocols.md §2.3, §2.7 and §8.4.
#include "protocol/magellan_commands.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "protocol/magellan_wire.h"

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

TEST(MagellanCommands, ModeAndItsQuery) {
  // 2.3: m3 = translation + rotation.
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_mode(kMagellanModeTranslation | kMagellanModeRotation, out,
                                          capacity);
            }),
            "m3\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) { return magellan_encode_mode(0, out, capacity); }),
            "m0\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_mode(kMagellanModeDominantAxis | kMagellanModeTranslation, out,
                                          capacity);
            }),
            "m6\r");
  EXPECT_EQ(encoded(magellan_encode_mode_query), "mQ\r");
}

TEST(MagellanCommands, ConfigNibblesAreNibbleCharacters) {
  // 2.3: c30 [VRPN], c3B extkey on [SND], c33 compress on.
  const auto config = [](std::uint8_t options) {
    return encoded([options](auto out, auto capacity) {
      return magellan_encode_config(3, options, out, capacity);
    });
  };
  EXPECT_EQ(config(0), "c30\r");
  EXPECT_EQ(config(kMagellanOptionExtkey), "c3B\r");
  EXPECT_EQ(config(kMagellanOptionExtkey | kMagellanOptionCompress), "c33\r");
  EXPECT_EQ(config(kMagellanOptionQuickTip), "c3D\r");
  EXPECT_EQ(encoded(magellan_encode_config_query), "cQ\r");
}

TEST(MagellanCommands, PeriodCodes) {
  // 2.3: pBB 60/60 ms, pAA 40/40 ms, p?B 320/60 ms.
  const auto period = [](std::uint8_t max_code, std::uint8_t min_code) {
    return encoded([=](auto out, auto capacity) {
      return magellan_encode_period(max_code, min_code, out, capacity);
    });
  };
  EXPECT_EQ(period(2, 2), "pBB\r");
  EXPECT_EQ(period(1, 1), "pAA\r");
  EXPECT_EQ(period(15, 2), "p?B\r");
  EXPECT_EQ(encoded(magellan_encode_period_query), "pQ\r");
  EXPECT_EQ(magellan_period_ms(2), 60);
  EXPECT_EQ(magellan_period_ms(15), 320);
}

TEST(MagellanCommands, SensitivityAndNullRadius) {
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_sensitivity(0, 0, out, capacity);
            }),
            "q00\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_sensitivity(7, 7, out, capacity);
            }),
            "qGG\r");
  EXPECT_EQ(encoded(magellan_encode_sensitivity_query), "qQ\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_null_radius(8, out, capacity);
            }),
            "nH\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_null_radius(13, out, capacity);
            }),
            "nM\r");
  EXPECT_EQ(encoded(magellan_encode_null_radius_query), "nQ\r");
}

TEST(MagellanCommands, BeepAndFlasher) {
  // 2.3: b< 500 ms, bH 32 ms, b9 64 ms (bit 3 on, bits 2-0 the duration).
  const auto beep = [](bool on, std::uint8_t duration) {
    return encoded(
        [=](auto out, auto capacity) { return magellan_encode_beep(on, duration, out, capacity); });
  };
  EXPECT_EQ(beep(true, 4), "b<\r");
  EXPECT_EQ(beep(true, 0), "bH\r");
  EXPECT_EQ(beep(true, 1), "b9\r");
  EXPECT_EQ(beep(false, 7), "bG\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_flasher(true, 2, out, capacity);
            }),
            "f:\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_flasher(false, 3, out, capacity);
            }),
            "f3\r");
}

TEST(MagellanCommands, Leds) {
  EXPECT_EQ(encoded([](auto out, auto capacity) { return magellan_encode_leds(0, out, capacity); }),
            "l000\r");
  EXPECT_EQ(encoded([](auto out, auto capacity) {
              return magellan_encode_leds(kMagellanLedRed | kMagellanLedLeftYellow, out, capacity);
            }),
            "l500\r");
  EXPECT_EQ(encoded(magellan_encode_leds_query), "lQ\r");
}

TEST(MagellanCommands, RezeroAndRequests) {
  EXPECT_EQ(encoded(magellan_encode_rezero), "z\r");
  EXPECT_EQ(encoded(magellan_encode_key_query), "kQ\r");
  EXPECT_EQ(encoded(magellan_encode_version_query), "vQ\r");
  EXPECT_EQ(encoded(magellan_encode_data_query), "dQ\r");
}

TEST(MagellanCommands, ProbeIsCarriageReturnThenVersionQuery) {
  // 8.4 step 2.
  EXPECT_EQ(encoded(magellan_encode_probe), "\rvQ\r");
  expect_exact_capacity(magellan_encode_probe, 4);
}

std::string init_sequence(bool compressed) {
  std::string sequence;
  for (std::uint8_t index = 0;; ++index) {
    const std::string command = encoded([=](auto out, auto capacity) {
      return magellan_init_command(compressed, index, out, capacity);
    });
    if (command.empty()) break;
    sequence += command;
  }
  return sequence;
}

TEST(MagellanCommands, InitIsTheRecommendedSequence) {
  // 2.7, with the extkey-on config nibble-coded as `c3B` (2 is `B`, 2.2).
  EXPECT_EQ(init_sequence(false), "\rvQ\rm3\rc3B\rpAA\rnH\rz\rkQ\r");
  EXPECT_EQ(init_sequence(true), "\rvQ\rm3\rc33\rpAA\rnH\rz\rkQ\r");
}

TEST(MagellanCommands, InitHasEightSteps) {
  std::array<std::uint8_t, 8> out{};
  EXPECT_EQ(magellan_init_command(false, 7, out.data(), out.size()), 3u);
  EXPECT_EQ(magellan_init_command(false, 8, out.data(), out.size()), 0u);
  EXPECT_EQ(magellan_init_command(false, 0, out.data(), 0), 0u);
}

TEST(MagellanCommands, TooSmallBufferGivesZero) {
  expect_exact_capacity(magellan_encode_rezero, 2);
  expect_exact_capacity(magellan_encode_version_query, 3);
  expect_exact_capacity(
      [](auto out, auto capacity) { return magellan_encode_period(1, 1, out, capacity); }, 4);
  expect_exact_capacity(
      [](auto out, auto capacity) { return magellan_encode_leds(0, out, capacity); }, 5);
}

}  // namespace
}  // namespace ballmouse
