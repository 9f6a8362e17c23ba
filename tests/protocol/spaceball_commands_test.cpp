// Every Spaceball command encoder, byte for byte against docs/protocols.md §1.5, §1.6 and §9.
#include "protocol/spaceball_commands.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace ballmouse {
namespace {

using Encoder = std::function<size_t(uint8_t*, size_t)>;

// The command as a string, or "<none>" when the encoder returns 0.
std::string encode(const Encoder& encoder) {
  uint8_t buffer[64];
  const size_t length = encoder(buffer, sizeof buffer);
  if (length == 0) return "<none>";
  return std::string(reinterpret_cast<const char*>(buffer), length);
}

std::string init_sequence(Model model) {
  std::string sequence;
  for (uint8_t index = 0;; ++index) {
    const std::string command = encode([&](uint8_t* out, size_t capacity) {
      return spaceball_init_command(model, index, out, capacity);
    });
    if (command == "<none>") return sequence;
    sequence += command;
  }
}

TEST(SpaceballCommands, ResetPerModel) {
  auto reset = [](Model model) {
    return encode(
        [model](uint8_t* out, size_t n) { return spaceball_encode_reset(model, out, n); });
  };
  EXPECT_EQ(reset(Model::unknown), "@RESET\r");
  EXPECT_EQ(reset(Model::sb1003), "@RESET\r");
  EXPECT_EQ(reset(Model::sb2003c), "@RESET\r");
  EXPECT_EQ(reset(Model::sb3003c), "@RESET\r");
  EXPECT_EQ(reset(Model::sb4000flx), "@\r");
  EXPECT_EQ(reset(Model::sb5000flxa), "@\r");
}

TEST(SpaceballCommands, ProbeResetIsWhatSpacenavdSends) {
  EXPECT_EQ(encode(spaceball_encode_probe_reset), "\r@RESET\r");
}

TEST(SpaceballCommands, BeepSequences) {
  auto beep = [](const char* sequence) {
    return encode(
        [sequence](uint8_t* out, size_t n) { return spaceball_encode_beep(sequence, out, n); });
  };
  EXPECT_EQ(beep("cCcC"), "BcCcC\r");  // [LIBSBALL]
  EXPECT_EQ(beep("cAc"), "BcAc\r");
  EXPECT_EQ(beep("@"), "B@\r");
  EXPECT_EQ(beep("a`A"), "Ba`A\r");
  EXPECT_EQ(beep(""), "B\r");                              // asks for the rest of the queue
  EXPECT_EQ(beep("cCcCcCcCcCcCcC"), "BcCcCcCcCcCcCcC\r");  // 15 characters before the CR
  EXPECT_EQ(beep("cCcCcCcCcCcCcCc"), "<none>");
  EXPECT_EQ(beep("cp"), "<none>");  // p is past the tones a–o
  EXPECT_EQ(beep("c\r"), "<none>");
}

TEST(SpaceballCommands, SingleBeepAndRezero) {
  EXPECT_EQ(encode(spaceball_encode_single_beep), "S\r");
  EXPECT_EQ(encode(spaceball_encode_rezero), "Z\r");
}

TEST(SpaceballCommands, PulseIsTwoSixBitCharactersPerValue) {
  auto pulse = [](uint16_t max_ms, uint16_t min_ms) {
    return encode(
        [=](uint8_t* out, size_t n) { return spaceball_encode_pulse(max_ms, min_ms, out, n); });
  };
  EXPECT_EQ(pulse(50, 50), "P@r@r\r");     // [LIBSBALL]
  EXPECT_EQ(pulse(1, 1), "P@A@A\r");       // [LINUX]
  EXPECT_EQ(pulse(1500, 40), "PW\\@h\r");  // the default after reset (1.5)
  EXPECT_EQ(pulse(4095, 0), "P??@@\r");    // 3F is sent as `?`, never DEL
  EXPECT_EQ(pulse(64, 63), "PA@@?\r");
  EXPECT_EQ(pulse(4096, 50), "<none>");
  EXPECT_EQ(pulse(50, 4096), "<none>");
}

TEST(SpaceballCommands, NullRegionHasThreeCharacters) {
  auto null_region = [](uint8_t region) {
    return encode(
        [=](uint8_t* out, size_t n) { return spaceball_encode_null_region(region, out, n); });
  };
  EXPECT_EQ(null_region(0x10), "NP!\r");
  EXPECT_EQ(null_region(0), "N@!\r");
  EXPECT_EQ(null_region(0x3F), "N?!\r");
  EXPECT_EQ(null_region(0x40), "<none>");
}

TEST(SpaceballCommands, FeelPerAxesAndCurve) {
  auto feel = [](SpaceballFeelAxes axes, uint8_t curve) {
    return encode(
        [=](uint8_t* out, size_t n) { return spaceball_encode_feel(axes, curve, out, n); });
  };
  EXPECT_EQ(feel(SpaceballFeelAxes::translation, kSpaceballFeelDefault), "FTp\r");  // [LIBSBALL]
  EXPECT_EQ(feel(SpaceballFeelAxes::rotation, kSpaceballFeelDefault), "FRp\r");
  EXPECT_EQ(feel(SpaceballFeelAxes::translation, kSpaceballFeelCubic), "FT?\r");   // [DOC-APPC]
  EXPECT_EQ(feel(SpaceballFeelAxes::translation, kSpaceballFeelLinear), "FT@\r");  // [LINUX]
  EXPECT_EQ(feel(SpaceballFeelAxes::both, 0x01), "FBA\r");
  EXPECT_EQ(feel(SpaceballFeelAxes::both, 0x40), "<none>");
}

TEST(SpaceballCommands, FourThousandSensitivity) {
  EXPECT_EQ(encode([](uint8_t* out, size_t n) {
              return spaceball_encode_sensitivity(SpaceballSensitivity::standard, out, n);
            }),
            "YS\r");
  EXPECT_EQ(encode([](uint8_t* out, size_t n) {
              return spaceball_encode_sensitivity(SpaceballSensitivity::cubic, out, n);
            }),
            "YC\r");
}

TEST(SpaceballCommands, BallModePerModel) {
  auto mode = [](Model model, bool enable) {
    return encode(
        [=](uint8_t* out, size_t n) { return spaceball_encode_ball_mode(model, enable, out, n); });
  };
  EXPECT_EQ(mode(Model::unknown, true), "MSSV\r");
  EXPECT_EQ(mode(Model::sb2003, true), "MSSV\r");
  EXPECT_EQ(mode(Model::sb3003c, true), "MSSV\r");
  EXPECT_EQ(mode(Model::sb4000flx, true), "M\r");
  EXPECT_EQ(mode(Model::sb5000flxa, true), "M\r");
  EXPECT_EQ(mode(Model::sb4000flx, false), "-\r");
  EXPECT_EQ(mode(Model::sb5000flxa, false), "-\r");
  EXPECT_EQ(mode(Model::sb3003c, false), "<none>");
}

TEST(SpaceballCommands, CommunicationsModes) {
  auto comm = [](SpaceballCommMode mode) {
    return encode(
        [=](uint8_t* out, size_t n) { return spaceball_encode_communications_mode(mode, out, n); });
  };
  EXPECT_EQ(comm(SpaceballCommMode::binary), "CB\r");
  EXPECT_EQ(comm(SpaceballCommMode::binary_crlf), "Cb\r");
  EXPECT_EQ(comm(SpaceballCommMode::printable), "CP\r");
  EXPECT_EQ(comm(SpaceballCommMode::printable_crlf), "Cp\r");
}

TEST(SpaceballCommands, Requests) {
  EXPECT_EQ(encode(spaceball_encode_request_buttons), "k\r");
  EXPECT_EQ(encode(spaceball_encode_request_motion), "d\r");
  EXPECT_EQ(encode(spaceball_encode_request_model), "hm\r");
  EXPECT_EQ(encode(spaceball_encode_request_help), "h\r");
  EXPECT_EQ(encode(spaceball_encode_request_version), "hv\r");
  EXPECT_EQ(encode(spaceball_encode_request_descriptor), "\"\r");
  EXPECT_EQ(encode(spaceball_encode_request_null_region), "n\r");
  EXPECT_EQ(encode(spaceball_encode_request_zero_data), "z\r");
}

TEST(SpaceballCommands, Echo) {
  auto echo = [](const char* text) {
    return encode([text](uint8_t* out, size_t n) { return spaceball_encode_echo(text, out, n); });
  };
  EXPECT_EQ(echo("test"), "%test\r");  // [DOC-SB4000]
  EXPECT_EQ(echo(""), "%\r");
  EXPECT_EQ(echo("0123456789abcd"), "%0123456789abcd\r");
  EXPECT_EQ(echo("0123456789abcde"), "<none>");
  EXPECT_EQ(echo("a\rb"), "<none>");
  EXPECT_EQ(echo("a\x11"), "<none>");
  EXPECT_EQ(echo("a\x13"), "<none>");
}

TEST(SpaceballCommands, RecommendedInitAfterTheReset) {
  EXPECT_EQ(init_sequence(Model::sb2003c), "CB\rP@r@r\rMSSV\rZ\rhm\rk\r");
  EXPECT_EQ(init_sequence(Model::sb3003c), "CB\rP@r@r\rMSSV\rZ\rhm\rk\r");
  EXPECT_EQ(init_sequence(Model::unknown), "CB\rP@r@r\rMSSV\rZ\rhm\rk\r");
  EXPECT_EQ(init_sequence(Model::sb4000flx), "\"\rYS\rM\rk\r");
  EXPECT_EQ(init_sequence(Model::sb5000flxa), "\"\rYS\rM\rk\r");
}

TEST(SpaceballCommands, TooSmallBufferGetsNothingAndIsNotOverrun) {
  uint8_t buffer[8] = {0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA};
  EXPECT_EQ(spaceball_encode_request_model(buffer, 2), 0u);
  EXPECT_EQ(spaceball_encode_probe_reset(buffer, 7), 0u);
  EXPECT_EQ(spaceball_encode_pulse(50, 50, buffer, 5), 0u);
  EXPECT_EQ(spaceball_init_command(Model::sb3003c, 1, buffer, 5), 0u);
  EXPECT_EQ(buffer[2], 0xAA);
  EXPECT_EQ(buffer[5], 0xAA);
  EXPECT_EQ(buffer[7], 0xAA);
  // Exactly big enough is enough.
  EXPECT_EQ(spaceball_encode_request_model(buffer, 3), 3u);
  EXPECT_EQ(spaceball_encode_probe_reset(buffer, 8), 8u);
}

}  // namespace
}  // namespace ballmouse
