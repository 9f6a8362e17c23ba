// MagellanDecoder against hand-built byte strings from docs/protocols.md §2, §5, §6, §7 and §8.
#include "protocol/magellan_decoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/axis_map.h"

namespace ballmouse {
namespace {

using Axes = std::array<std::int16_t, kAxisCount>;

struct Decoded {
  Event event;
  std::string text;  // copied while the decoder's buffer still holds it
};

std::vector<Decoded> decode(MagellanDecoder& decoder, std::string_view bytes) {
  std::vector<Decoded> decoded;
  for (const char character : bytes) {
    EventBuffer out;
    decoder.feed(static_cast<std::uint8_t>(character), out);
    EXPECT_LE(out.count, kMaxEventsPerByte);
    for (std::uint8_t i = 0; i < out.count; ++i) {
      const Event& event = out.events[i];
      std::string text;
      if (event.text != nullptr)
        text.assign(reinterpret_cast<const char*>(event.text), event.text_length);
      decoded.push_back({event, text});
    }
  }
  return decoded;
}

std::vector<Decoded> decode(std::string_view bytes) {
  MagellanDecoder decoder;
  return decode(decoder, bytes);
}

Axes raw_of(const Event& event) {
  Axes axes;
  std::copy(std::begin(event.raw), std::end(event.raw), axes.begin());
  return axes;
}

Axes axes_of(const Event& event) {
  Axes axes;
  std::copy(std::begin(event.axes), std::end(event.axes), axes.begin());
  return axes;
}

// 2.4: the rest packet of the standard format.
constexpr std::string_view kStandardRest = "dH000H000H000H000H000H000\r";
// 2.4: X 100, Y -200, Z 300, A -1, B 32767, C -32768, each as value + 32768 in four nibble
// characters: 8064 H06D, 7F38 G?3H, 812C HAB<, 7FFF G???, FFFF ????, 0000 0000.
constexpr std::string_view kStandardValues = "dH06DG?3HHAB<G???????0000\r";

// 2.4: value + 2048 = 2048 = 32 * 64 + 0 gives E0 80 per axis; the checksum 6 * (E0 + 80) =
// 2112 = 33 * 64 + 0 is sent as A1 80.
const std::string kCompressedRest = "d\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xA1\x80\r";
// X 100 (2148 = 33, 36: A1 A4), Y -200 (1848 = 28, 56: DC 78), Z 300 (2348 = 36, 44: A4 6C),
// A -1 (2047 = 31, 63: 5F BF), B 2047 (4095 = 63, 63: BF BF), C -2048 (0 = 0, 0: 80 80);
// checksum 1861 = 29 * 64 + 5: 9D 85.
const std::string kCompressedValues = "d\xA1\xA4\xDC\x78\xA4\x6C\x5F\xBF\xBF\xBF\x80\x80\x9D\x85\r";

TEST(MagellanDecoder, StandardRestPacketIsOneAllZeroMotion) {
  const auto events = decode(kStandardRest);
  ASSERT_EQ(events.size(), 1u);
  const Event& motion = events[0].event;
  EXPECT_EQ(motion.type, EventType::motion);
  EXPECT_EQ(motion.header, 'd');
  EXPECT_EQ(raw_of(motion), Axes{});
  EXPECT_EQ(axes_of(motion), Axes{});
  EXPECT_FALSE(motion.has_period);
}

TEST(MagellanDecoder, StandardValuesAreSixteenBitsMinus32768) {
  const auto events = decode(kStandardValues);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(raw_of(events[0].event), (Axes{100, -200, 300, -1, 32767, -32768}));
}

TEST(MagellanDecoder, CanonicalFrameNegatesZAndCWithSaturation) {
  // 5: [X, Y, -Z, A, B, -C]; -(-32768) is 32767.
  const auto events = decode(kStandardValues);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(axes_of(events[0].event), (Axes{100, -200, -300, -1, 32767, 32767}));
}

TEST(MagellanDecoder, AxisMapIsConfigurable) {
  MagellanDecoder decoder;
  decoder.set_axis_map(kIdentityAxisMap);
  const auto events = decode(decoder, kStandardValues);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(axes_of(events[0].event), (Axes{100, -200, 300, -1, 32767, -32768}));
}

TEST(MagellanDecoder, StandardPacketWithInvalidNibbleIsOneErrorThenResynchronises) {
  // '1' (31) has the low nibble 1, but 1 is sent as 'A' (2.2).
  MagellanDecoder decoder;
  const auto events =
      decode(decoder, std::string("dH000H000H001H000H000H000\r") + std::string(kStandardRest));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.type, EventType::error);
  EXPECT_EQ(events[0].event.error, ErrorCode::bad_nibble);
  EXPECT_EQ(events[0].event.header, 'd');
  EXPECT_EQ(events[1].event.type, EventType::motion);
  EXPECT_EQ(decoder.stats().errors, 1u);
  EXPECT_EQ(decoder.stats().packets, 1u);
}

TEST(MagellanDecoder, CompressedRestPacketIsAllZeroMotion) {
  const auto events = decode(kCompressedRest);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event.type, EventType::motion);
  EXPECT_EQ(raw_of(events[0].event), Axes{});
}

TEST(MagellanDecoder, CompressedValuesAreTwelveBitsMinus2048) {
  const auto events = decode(kCompressedValues);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(raw_of(events[0].event), (Axes{100, -200, 300, -1, 2047, -2048}));
  EXPECT_EQ(axes_of(events[0].event), (Axes{100, -200, -300, -1, 2047, 2048}));
}

TEST(MagellanDecoder, CompressedChecksumMismatchIsOneError) {
  std::string packet = kCompressedValues;
  packet[14] = '\x86';
  MagellanDecoder decoder;
  const auto events = decode(decoder, packet + kCompressedRest);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.type, EventType::error);
  EXPECT_EQ(events[0].event.error, ErrorCode::bad_checksum);
  EXPECT_EQ(events[1].event.type, EventType::motion);
  EXPECT_EQ(decoder.stats().errors, 1u);
}

TEST(MagellanDecoder, CompressedChecksumCountsAllEightBits) {
  // A checksum over the 6-bit values only (6 * 32 = 192 = 3 * 64 + 0: 83 80) must not match.
  const auto events = decode("d\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\x83\x80\r");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event.error, ErrorCode::bad_checksum);
}

TEST(MagellanDecoder, CompressedPacketIsValidatedByChecksumOnly) {
  // The first byte 20 carries the value 32 like E0 but with other redundancy bits; with the
  // checksum of the bytes as sent (2112 - E0 + 20 = 1920 = 30 * 64 + 0: 9E 80) it is accepted.
  const auto events = decode("d\x20\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\x9E\x80\r");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event.type, EventType::motion);
  EXPECT_EQ(raw_of(events[0].event), Axes{});
}

TEST(MagellanDecoder, DataPacketOfAnyOtherLengthIsAnError) {
  for (const std::string_view packet :
       {"d\r", "dH000\r", "dH000H000H000H000H000H0000\r", "dH000H000H000H000H000H00\r"}) {
    const auto events = decode(packet);
    ASSERT_EQ(events.size(), 1u) << packet;
    EXPECT_EQ(events[0].event.type, EventType::error) << packet;
    EXPECT_EQ(events[0].event.error, ErrorCode::bad_length) << packet;
  }
}

TEST(MagellanDecoder, LostCarriageReturnCostsOnePacket) {
  // Two rest packets run together (50 bytes), then a good one.
  MagellanDecoder decoder;
  const std::string joined = std::string(kStandardRest.substr(0, 25)) + std::string(kStandardRest);
  const auto events = decode(decoder, joined + std::string(kStandardValues));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(raw_of(events[1].event), (Axes{100, -200, 300, -1, 32767, -32768}));
}

TEST(MagellanDecoder, FlowControlAndFillerBytesAreDiscardedAnywhere) {
  // 8.2: NUL, LF, XON, XOFF, inside a packet and between packets.
  const std::string packet = std::string("\n\0", 2) +
                             "dH0\x11"
                             "00H000H000\x13H000H000H0\n00\r\n";
  const auto events = decode(packet + kCompressedRest.substr(0, 5) + std::string("\0\x11", 2) +
                             kCompressedRest.substr(5));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.type, EventType::motion);
  EXPECT_EQ(events[1].event.type, EventType::motion);
}

TEST(MagellanDecoder, KeyPacketMaskIsN1OrN2ShiftedFourOrN3ShiftedEight) {
  struct Case {
    std::string_view packet;
    std::uint16_t mask;
  };
  // 2.5, 6: n1 keys 1-4, n2 keys 5-8, n3 `*`, `+`, `-`, QuickTip.
  for (const Case& c : {Case{"k000\r", 0x000}, Case{"kA00\r", 0x001}, Case{"k0A0\r", 0x010},
                        Case{"k00A\r", 0x100}, Case{"k00B\r", 0x200}, Case{"k00D\r", 0x400},
                        Case{"k00H\r", 0x800}, Case{"kHA?\r", 0xF18}, Case{"k???\r", 0xFFF}}) {
    const auto events = decode(c.packet);
    ASSERT_EQ(events.size(), 1u) << c.packet;
    EXPECT_EQ(events[0].event.type, EventType::buttons) << c.packet;
    EXPECT_EQ(events[0].event.mask, c.mask) << c.packet;
  }
}

TEST(MagellanDecoder, EveryKeyPacketGivesAnEventEvenWithoutChange) {
  const auto events = decode("k000\rk000\r");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].event.type, EventType::buttons);
}

TEST(MagellanDecoder, MalformedKeyPacketsAreErrors) {
  struct Case {
    std::string_view packet;
    ErrorCode error;
  };
  for (const Case& c :
       {Case{"k\r", ErrorCode::bad_length}, Case{"k00\r", ErrorCode::bad_length},
        Case{"k0000\r", ErrorCode::bad_length}, Case{"k012\r", ErrorCode::bad_nibble},
        Case{"k0 0\r", ErrorCode::bad_nibble}}) {
    MagellanDecoder decoder;
    const auto events = decode(decoder, c.packet);
    ASSERT_EQ(events.size(), 1u) << c.packet;
    EXPECT_EQ(events[0].event.type, EventType::error) << c.packet;
    EXPECT_EQ(events[0].event.error, c.error) << c.packet;
    EXPECT_EQ(decoder.stats().errors, 1u) << c.packet;
    EXPECT_FALSE(decoder.completed_signature()) << c.packet;
  }
}

TEST(MagellanDecoder, VersionTextsIdentifyModelAndFirmware) {
  struct Case {
    std::string_view packet;
    Model model;
    std::string_view firmware;
  };
  // 2.6 and 7: the known texts, in any case.
  for (const Case& c : {
           Case{"v  MAGELLAN  Version 5.79  by LOGITECH INC. 10/10/97\r", Model::magellan, "5.79"},
           Case{"v MAGELLAN Version 5.49 by LOGITECH INC. 10/22/96\r", Model::magellan, "5.49"},
           Case{"vMAGELLAN Version 6.70 3Dconnexion GmbH 05/11/02\r", Model::magellan, "6.70"},
           Case{"v SPACEBALL Version 8.20 3Dconn\r", Model::spaceball5000, "8.20"},
           Case{"v spaceball version 8.20\r", Model::spaceball5000, "8.20"},
           Case{"v CadMan Version 1.10\r", Model::cadman, "1.10"},
           Case{"v magellan\r", Model::magellan, ""},
       }) {
    MagellanDecoder decoder;
    const auto events = decode(decoder, c.packet);
    ASSERT_EQ(events.size(), 1u) << c.packet;
    const Event& device = events[0].event;
    EXPECT_EQ(device.type, EventType::device) << c.packet;
    EXPECT_EQ(device.device.family, Family::magellan) << c.packet;
    EXPECT_EQ(device.device.model, c.model) << c.packet;
    EXPECT_EQ(std::string_view(device.device.firmware), c.firmware) << c.packet;
    EXPECT_EQ(events[0].text, c.packet.substr(1, c.packet.size() - 2)) << c.packet;
    EXPECT_TRUE(decoder.completed_signature()) << c.packet;
    EXPECT_EQ(decoder.device().model, c.model) << c.packet;
  }
}

TEST(MagellanDecoder, VersionTextNamingNoModelIsAMagellanButNoSignature) {
  MagellanDecoder decoder;
  const auto events = decode(decoder, "v\xB3\xAA#garbled\r");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event.type, EventType::device);
  EXPECT_EQ(events[0].event.device.model, Model::magellan);
  EXPECT_EQ(events[0].event.device.firmware[0], '\0');
  EXPECT_FALSE(decoder.completed_signature());
}

TEST(MagellanDecoder, EveryVersionPacketGivesADeviceEventWithEveryKnownField) {
  MagellanDecoder decoder;
  const auto events = decode(decoder, "v SPACEBALL Version 8.20 3Dconn\rv SPACEBALL\r");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].event.type, EventType::device);
  EXPECT_EQ(events[1].event.device.model, Model::spaceball5000);
  EXPECT_EQ(std::string_view(events[1].event.device.firmware), "8.20");
}

TEST(MagellanDecoder, DeviceErrors) {
  // 2.3: e1 names the illegal byte by its nibbles ('x' = 78: G H); e2 is a framing error.
  MagellanDecoder decoder;
  const auto events = decode(decoder, "eAGH\reB00\r");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.type, EventType::error);
  EXPECT_EQ(events[0].event.error, ErrorCode::illegal_command);
  EXPECT_EQ(events[0].event.error_bits, 0x78);
  EXPECT_EQ(events[0].event.header, 'e');
  EXPECT_EQ(events[0].text, "AGH");
  EXPECT_EQ(events[1].event.error, ErrorCode::framing_error);
  EXPECT_EQ(decoder.stats().errors, 2u);
  EXPECT_FALSE(decoder.completed_signature());
}

TEST(MagellanDecoder, MalformedDeviceErrorPacketsAreErrors) {
  EXPECT_EQ(decode("eA\r").at(0).event.error, ErrorCode::bad_length);
  EXPECT_EQ(decode("eAGHH\r").at(0).event.error, ErrorCode::bad_length);
  EXPECT_EQ(decode("eAG1\r").at(0).event.error, ErrorCode::bad_nibble);
  EXPECT_EQ(decode("e1GH\r").at(0).event.error, ErrorCode::bad_nibble);
}

TEST(MagellanDecoder, CommandEchoesAreEchoEventsWithTheirText) {
  struct Case {
    std::string_view packet;
    char header;
    std::string_view text;
  };
  for (const Case& c : {Case{"m3\r", 'm', "3"}, Case{"c3B\r", 'c', "3B"}, Case{"z\r", 'z', ""},
                        Case{"pAA\r", 'p', "AA"}, Case{"qGG\r", 'q', "GG"}, Case{"nH\r", 'n', "H"},
                        Case{"b\r", 'b', ""}, Case{"f\r", 'f', ""}, Case{"l000\r", 'l', "000"}}) {
    MagellanDecoder decoder;
    const auto events = decode(decoder, c.packet);
    ASSERT_EQ(events.size(), 1u) << c.packet;
    EXPECT_EQ(events[0].event.type, EventType::echo) << c.packet;
    EXPECT_EQ(events[0].event.header, c.header) << c.packet;
    EXPECT_EQ(events[0].text, c.text) << c.packet;
    EXPECT_FALSE(decoder.completed_signature()) << c.packet;
  }
}

TEST(MagellanDecoder, EmptyAndUnknownPacketsAreIgnored) {
  MagellanDecoder decoder;
  EXPECT_TRUE(decode(decoder, "\r\r\rx12\r?\rD12\r").empty());
  EXPECT_EQ(decoder.stats().errors, 0u);
}

TEST(MagellanDecoder, OverLongPacketIsOneErrorAndTheRestIsDiscarded) {
  MagellanDecoder decoder;
  const std::string too_long = "v" + std::string(70, 'A') + "\r";
  const auto events = decode(decoder, too_long + std::string(kStandardRest));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.type, EventType::error);
  EXPECT_EQ(events[0].event.error, ErrorCode::packet_too_long);
  EXPECT_LE(events[0].event.text_length, 63);
  EXPECT_EQ(events[1].event.type, EventType::motion);
  EXPECT_EQ(decoder.stats().errors, 1u);
  EXPECT_EQ(decoder.stats().discarded_bytes, 71u - 64u);
}

TEST(MagellanDecoder, PacketOfExactlySixtyFourBytesIsAccepted) {
  const std::string longest = "v MAGELLAN" + std::string(64 - 10, 'x') + "\r";
  const auto events = decode(longest);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event.type, EventType::device);
  EXPECT_EQ(events[0].event.text_length, 63);
}

TEST(MagellanDecoder, SignatureIsReportedOnlyByTheByteCompletingIt) {
  MagellanDecoder decoder;
  EventBuffer out;
  for (const char c : kStandardRest.substr(0, 25)) {
    decoder.feed(static_cast<std::uint8_t>(c), out);
    EXPECT_FALSE(decoder.completed_signature());
  }
  decoder.feed('\r', out);
  EXPECT_TRUE(decoder.completed_signature());
  decoder.feed('k', out);
  EXPECT_FALSE(decoder.completed_signature());
  for (const char c : std::string_view("000\r"))
    decoder.feed(static_cast<std::uint8_t>(c), out);
  EXPECT_TRUE(decoder.completed_signature());
  decoder.finish(out);
  EXPECT_FALSE(decoder.completed_signature());
}

TEST(MagellanDecoder, CompressedMotionIsASignature) {
  MagellanDecoder decoder;
  decode(decoder, kCompressedRest);
  EXPECT_TRUE(decoder.completed_signature());
}

TEST(MagellanDecoder, FinishLeavesAPartialPacketUndecoded) {
  MagellanDecoder decoder;
  decode(decoder, kStandardRest.substr(0, 25));
  EventBuffer out;
  decoder.finish(out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(decoder.stats().packets, 0u);
}

TEST(MagellanDecoder, ResetForgetsThePartialPacketTheDeviceAndTheStats) {
  MagellanDecoder decoder;
  decode(decoder, "v SPACEBALL Version 8.20\reA\rdH000H000H000");
  decoder.reset();
  EXPECT_EQ(decoder.device().family, Family::magellan);
  EXPECT_EQ(decoder.device().model, Model::unknown);
  EXPECT_EQ(decoder.device().firmware[0], '\0');
  EXPECT_EQ(decoder.stats().packets, 0u);
  EXPECT_EQ(decoder.stats().errors, 0u);
  // The rest of the cut packet now starts with 'H', an unknown header.
  EXPECT_TRUE(decode(decoder, "H000H000H000\r").empty());
  EXPECT_EQ(decode(decoder, kStandardRest).size(), 1u);
}

TEST(MagellanDecoder, PowerOnStateKnowsOnlyTheFamily) {
  const MagellanDecoder decoder;
  EXPECT_EQ(decoder.device().family, Family::magellan);
  EXPECT_EQ(decoder.device().model, Model::unknown);
  EXPECT_EQ(decoder.device().lefty, Lefty::unknown);
  EXPECT_FALSE(decoder.completed_signature());
}

}  // namespace
}  // namespace ballmouse
