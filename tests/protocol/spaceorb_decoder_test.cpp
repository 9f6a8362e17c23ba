// SpaceOrbDecoder against hand-built byte strings from docs/protocols.md §3, §5, §6, §7 and §8.
// The D packets below were worked out by hand from the bit layout of 3.4: the values' bits laid
// end to end, 7 per byte, XORed with "SpaceWare", bit 7 set, then the check byte of 3.2.
#include "protocol/spaceorb_decoder.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace ballmouse {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Axes = std::array<std::int16_t, kAxisCount>;

// All six values 0, buttons released.
const Bytes kRestBall = {0x44, 0x80, 0xD3, 0xF0, 0xE1, 0xE3, 0xE5, 0xD7, 0xE1, 0xF2, 0xE5, 0xA1};
// X -512, Y 511, Z 3, x -1, y 1, z 341: both extremes, and the low bits of Z and y set.
const Bytes kMixedBall = {0x44, 0x80, 0x93, 0xF7, 0x9F, 0xE3, 0x9A, 0xAB, 0xE1, 0xA7, 0xCD, 0xE6};
const Axes kMixedValues = {-512, 511, 3, -1, 1, 341};
// The same values with buttons A and C held (status 85).
const Bytes kMixedBallButtonsAC = {0x44, 0x85, 0x93, 0xF7, 0x9F, 0xE3,
                                   0x9A, 0xAB, 0xE1, 0xA7, 0xCD, 0xE3};
// K: period 100 (1 s), status C1 = button A and the rezero button, reserved 80.
const Bytes kKeysARezero = {0x4B, 0xE4, 0xC1, 0x80, 0xEE};
const Bytes kKeysReleased = {0x4B, 0xE4, 0x80, 0x80, 0xAF};
// E: flags 85 = hardware fault and brown-out.
const Bytes kErrorHardwareBrownOut = {0x45, 0x85, 0x80, 0xC0};
// N: null region 20.
const Bytes kNullRegion20 = {0x4E, 0xA0, 0xEE};

constexpr std::string_view kBannerText = " Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996";

// 3.2: appends the check byte that makes the 7-bit XOR of the packet zero.
Bytes checked(Bytes packet) {
  std::uint8_t sum = 0;
  for (const std::uint8_t byte : packet)
    sum ^= byte & 0x7F;
  packet.push_back(static_cast<std::uint8_t>(0x80 | sum));
  return packet;
}

// 3.3: R and ! packets carry their text with bit 7 set.
Bytes text_packet(char header, std::string_view text) {
  Bytes packet{static_cast<std::uint8_t>(header)};
  for (const char c : text)
    packet.push_back(static_cast<std::uint8_t>(0x80 | c));
  return checked(packet);
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes all;
  for (const Bytes& part : parts)
    all.insert(all.end(), part.begin(), part.end());
  return all;
}

// An event with its text copied out, since Event::text dangles after the next call.
struct Decoded {
  Event event;
  std::string text;
  std::size_t byte_index;  // which input byte produced it
};

class Feeder {
 public:
  std::vector<Decoded> feed(const Bytes& bytes) {
    std::vector<Decoded> decoded;
    for (const std::uint8_t byte : bytes) {
      EventBuffer out;
      decoder.feed(byte, out);
      collect(out, decoded);
      ++bytes_fed_;
    }
    return decoded;
  }

  std::vector<Decoded> finish() {
    std::vector<Decoded> decoded;
    EventBuffer out;
    decoder.finish(out);
    collect(out, decoded);
    return decoded;
  }

  SpaceOrbDecoder decoder;

 private:
  void collect(const EventBuffer& out, std::vector<Decoded>& decoded) const {
    for (std::uint8_t i = 0; i < out.count; ++i) {
      const Event& event = out.events[i];
      std::string text;
      if (event.text != nullptr)
        text.assign(reinterpret_cast<const char*>(event.text), event.text_length);
      decoded.push_back({event, text, bytes_fed_});
    }
  }

  std::size_t bytes_fed_ = 0;
};

Axes axes_of(const Event& event) {
  Axes axes;
  for (int i = 0; i < kAxisCount; ++i)
    axes[i] = event.axes[i];
  return axes;
}

Axes raw_of(const Event& event) {
  Axes raw;
  for (int i = 0; i < kAxisCount; ++i)
    raw[i] = event.raw[i];
  return raw;
}

std::vector<EventType> types_of(const std::vector<Decoded>& decoded) {
  std::vector<EventType> types;
  for (const Decoded& d : decoded)
    types.push_back(d.event.type);
  return types;
}

TEST(SpaceOrbDecoder, StartsAsASpaceOrbOfUnknownModel) {
  const SpaceOrbDecoder decoder;
  EXPECT_EQ(decoder.device().family, Family::spaceorb);
  EXPECT_EQ(decoder.device().model, Model::unknown);
  EXPECT_STREQ(decoder.device().firmware, "");
  EXPECT_FALSE(decoder.completed_signature());
}

TEST(SpaceOrbDecoder, RestBallPacketIsZeroMotion) {
  Feeder feeder;
  const auto decoded = feeder.feed(kRestBall);
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(raw_of(decoded[0].event), Axes{});
  EXPECT_EQ(axes_of(decoded[0].event), Axes{});
  EXPECT_FALSE(decoded[0].event.has_period);
  EXPECT_EQ(decoded[0].event.header, 'D');
  EXPECT_EQ(feeder.decoder.stats().packets, 1u);
  EXPECT_EQ(feeder.decoder.stats().errors, 0u);
}

TEST(SpaceOrbDecoder, BallPacketFollowsTheDocumentBitLayout) {
  Feeder feeder;
  const auto decoded = feeder.feed(kMixedBall);
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(raw_of(decoded[0].event), kMixedValues);
  // 5: SpaceOrb wire order X Y Z x y z is already canonical.
  EXPECT_EQ(axes_of(decoded[0].event), kMixedValues);
}

TEST(SpaceOrbDecoder, EachAxisHasItsOwnBits) {
  // Value 1 on one axis: its least significant bit is the only 1 in the 63-bit stream. Z's lies
  // in D5 and y's in D8 (3.4; Linux spaceorb.c reads them from D3 and D6 instead).
  const std::array<Bytes, kAxisCount> packets = {{
      {0x44, 0x80, 0xD3, 0xE0, 0xE1, 0xE3, 0xE5, 0xD7, 0xE1, 0xF2, 0xE5, 0xB1},
      {0x44, 0x80, 0xD3, 0xF0, 0xE3, 0xE3, 0xE5, 0xD7, 0xE1, 0xF2, 0xE5, 0xA3},
      {0x44, 0x80, 0xD3, 0xF0, 0xE1, 0xE3, 0xC5, 0xD7, 0xE1, 0xF2, 0xE5, 0x81},
      {0x44, 0x80, 0xD3, 0xF0, 0xE1, 0xE3, 0xE5, 0xD3, 0xE1, 0xF2, 0xE5, 0xA5},
      {0x44, 0x80, 0xD3, 0xF0, 0xE1, 0xE3, 0xE5, 0xD7, 0xE1, 0xB2, 0xE5, 0xE1},
      {0x44, 0x80, 0xD3, 0xF0, 0xE1, 0xE3, 0xE5, 0xD7, 0xE1, 0xF2, 0xED, 0xA9},
  }};
  for (int axis = 0; axis < kAxisCount; ++axis) {
    Feeder feeder;
    const auto decoded = feeder.feed(packets[axis]);
    ASSERT_EQ(decoded.size(), 1u) << "axis " << axis;
    Axes expected{};
    expected[axis] = 1;
    EXPECT_EQ(raw_of(decoded[0].event), expected) << "axis " << axis;
  }
}

TEST(SpaceOrbDecoder, BallPacketIsDecodedOnItsLastByte) {
  Feeder feeder;
  const auto decoded = feeder.feed(kMixedBall);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].byte_index, kMixedBall.size() - 1);
}

TEST(SpaceOrbDecoder, ChangedButtonsInABallPacketFollowTheMotion) {
  Feeder feeder;
  const auto decoded = feeder.feed(kMixedBallButtonsAC);
  ASSERT_EQ(types_of(decoded), (std::vector<EventType>{EventType::motion, EventType::buttons}));
  EXPECT_EQ(raw_of(decoded[0].event), kMixedValues);
  EXPECT_EQ(decoded[1].event.mask, 0x05);  // 6: bit 0 = A, bit 2 = C
}

TEST(SpaceOrbDecoder, UnchangedButtonStatusGivesNoButtonsEvent) {
  Feeder feeder;
  feeder.feed(kMixedBallButtonsAC);
  EXPECT_EQ(types_of(feeder.feed(kMixedBallButtonsAC)), std::vector<EventType>{EventType::motion});
  const auto released = feeder.feed(kMixedBall);
  ASSERT_EQ(types_of(released), (std::vector<EventType>{EventType::motion, EventType::buttons}));
  EXPECT_EQ(released[1].event.mask, 0);
}

TEST(SpaceOrbDecoder, KeyPacketReportsButtonChangesOnly) {
  Feeder feeder;
  const auto pressed = feeder.feed(kKeysARezero);
  ASSERT_EQ(types_of(pressed), std::vector<EventType>{EventType::buttons});
  EXPECT_EQ(pressed[0].event.mask, 0x41);  // button A and the rezero button (bit 6)
  EXPECT_EQ(pressed[0].byte_index, kKeysARezero.size() - 1);

  EXPECT_TRUE(feeder.feed(kKeysARezero).empty());

  const auto released = feeder.feed(kKeysReleased);
  ASSERT_EQ(types_of(released), std::vector<EventType>{EventType::buttons});
  EXPECT_EQ(released[0].event.mask, 0);
  EXPECT_EQ(feeder.decoder.stats().packets, 3u);
}

TEST(SpaceOrbDecoder, IdleKeyPacketGivesNoEvent) {
  Feeder feeder;
  EXPECT_TRUE(feeder.feed(kKeysReleased).empty());
  EXPECT_TRUE(feeder.decoder.completed_signature());
  EXPECT_EQ(feeder.decoder.stats().packets, 1u);
}

TEST(SpaceOrbDecoder, ErrorPacketReportsTheDeviceFlags) {
  Feeder feeder;
  const auto decoded = feeder.feed(kErrorHardwareBrownOut);
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::device_error);
  EXPECT_EQ(decoded[0].event.error_bits, 0x05);
  EXPECT_EQ(decoded[0].event.header, 'E');
  EXPECT_EQ(feeder.decoder.stats().errors, 1u);
}

TEST(SpaceOrbDecoder, NullRegionPacketIsAnEchoCarryingTheValue) {
  Feeder feeder;
  const auto decoded = feeder.feed(kNullRegion20);
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(decoded[0].event.header, 'N');
  EXPECT_EQ(decoded[0].text, std::string(1, '\x20'));
}

TEST(SpaceOrbDecoder, ResetBannerGivesResetThenDeviceAtTheNextHeader) {
  Feeder feeder;
  const Bytes banner = text_packet('R', kBannerText);
  EXPECT_TRUE(feeder.feed(banner).empty());  // a banner runs to the next header

  const auto decoded = feeder.feed(kKeysReleased);
  ASSERT_EQ(types_of(decoded), (std::vector<EventType>{EventType::reset, EventType::device}));
  EXPECT_EQ(decoded[0].byte_index, banner.size());
  EXPECT_EQ(decoded[0].event.device.family, Family::spaceorb);
  const Event& device = decoded[1].event;
  EXPECT_EQ(device.device.family, Family::spaceorb);
  EXPECT_EQ(device.device.model, Model::spaceorb360);
  EXPECT_STREQ(device.device.firmware, "4.34");
  EXPECT_EQ(device.header, 'R');
  // 8.2: bit 7 cleared, leading spaces removed, check byte not part of the text.
  EXPECT_EQ(decoded[1].text, "Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996");
  EXPECT_EQ(feeder.decoder.device().model, Model::spaceorb360);
}

TEST(SpaceOrbDecoder, ResetBannerIsASignatureOnTheByteThatEndsIt) {
  Feeder feeder;
  feeder.feed(text_packet('R', kBannerText));
  EXPECT_FALSE(feeder.decoder.completed_signature());
  feeder.feed({'\r'});
  EXPECT_TRUE(feeder.decoder.completed_signature());
  feeder.feed({0xD3});
  EXPECT_FALSE(feeder.decoder.completed_signature());
}

TEST(SpaceOrbDecoder, CarriageReturnEndsAPacketAndCarriesNothing) {
  Feeder feeder;
  const auto decoded = feeder.feed(concat({text_packet('R', kBannerText), {'\r'}}));
  EXPECT_EQ(types_of(decoded), (std::vector<EventType>{EventType::reset, EventType::device}));
  // After the terminator, data bytes have no header to belong to.
  EXPECT_TRUE(feeder.feed({0xC1, 0xC2}).empty());
  EXPECT_EQ(feeder.decoder.stats().discarded_bytes, 2u);
  EXPECT_EQ(feeder.decoder.stats().errors, 0u);
  EXPECT_TRUE(feeder.finish().empty());
}

TEST(SpaceOrbDecoder, EndOfInputEndsAPendingBanner) {
  Feeder feeder;
  feeder.feed(text_packet('R', kBannerText));
  const auto decoded = feeder.finish();
  EXPECT_EQ(types_of(decoded), (std::vector<EventType>{EventType::reset, EventType::device}));
  EXPECT_TRUE(feeder.decoder.completed_signature());
  EXPECT_TRUE(feeder.finish().empty());
}

TEST(SpaceOrbDecoder, AvengerIsNamedInAnyCase) {
  for (const std::string_view text : {" SpaceBall Avenger V4.34", " AVENGER V4.34", " aVeNgEr"}) {
    Feeder feeder;
    feeder.feed(text_packet('R', text));
    const auto decoded = feeder.finish();
    ASSERT_EQ(decoded.size(), 2u) << text;
    EXPECT_EQ(decoded[1].event.device.model, Model::avenger) << text;
  }
}

TEST(SpaceOrbDecoder, BannerWithoutVersionLeavesTheFirmwareUnknown) {
  Feeder feeder;
  feeder.feed(concat({text_packet('R', kBannerText), text_packet('R', " Spaceball (R)")}));
  const auto decoded = feeder.finish();
  ASSERT_EQ(decoded.size(), 2u);
  EXPECT_EQ(decoded[1].event.device.model, Model::spaceorb360);
  EXPECT_STREQ(decoded[1].event.device.firmware, "");
}

TEST(SpaceOrbDecoder, InfoLineIdentifiesADeviceWhoseBannerWasMissed) {
  Feeder feeder;
  const auto decoded = feeder.feed(concat({text_packet('!', "1 Spaceball (R) V4.34 19-Oct-96"),
                                           text_packet('!', "2 20.48N 0.5632Nm 8bit"),
                                           {'\r'}}));
  ASSERT_EQ(types_of(decoded), (std::vector<EventType>{EventType::device, EventType::echo}));
  EXPECT_EQ(decoded[0].event.device.model, Model::spaceorb360);
  EXPECT_STREQ(decoded[0].event.device.firmware, "4.34");
  EXPECT_EQ(decoded[0].text, "1 Spaceball (R) V4.34 19-Oct-96");
  EXPECT_EQ(decoded[1].event.header, '!');
  EXPECT_EQ(decoded[1].text, "2 20.48N 0.5632Nm 8bit");
  // 8.3: an information line is not a signature packet.
  EXPECT_FALSE(feeder.decoder.completed_signature());
}

TEST(SpaceOrbDecoder, InfoLineGivesADeviceEventOnlyWhenItTellsSomethingNew) {
  Feeder feeder;
  feeder.feed(text_packet('R', kBannerText));
  const auto same =
      feeder.feed(concat({{'\r'}, text_packet('!', "1 Spaceball (R) V4.34"), {'\r'}}));
  EXPECT_EQ(types_of(same),
            (std::vector<EventType>{EventType::reset, EventType::device, EventType::echo}));

  const auto newer = feeder.feed(concat({text_packet('!', "1 Spaceball (R) V4.35"), {'\r'}}));
  ASSERT_EQ(types_of(newer), std::vector<EventType>{EventType::device});
  EXPECT_STREQ(newer[0].event.device.firmware, "4.35");
  EXPECT_EQ(newer[0].event.device.model, Model::spaceorb360);
}

TEST(SpaceOrbDecoder, BadXorCheckIsOneErrorAndNothingElse) {
  Bytes corrupted = kMixedBallButtonsAC;
  corrupted[5] ^= 0x01;
  Feeder feeder;
  const auto decoded = feeder.feed(corrupted);
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_xor);
  EXPECT_EQ(decoded[0].event.header, 'D');
  EXPECT_FALSE(feeder.decoder.completed_signature());
  EXPECT_EQ(feeder.decoder.stats().errors, 1u);
  EXPECT_EQ(feeder.decoder.stats().packets, 0u);

  // The next packet decodes normally, and the lost packet's buttons were never reported.
  const auto next = feeder.feed(kMixedBall);
  ASSERT_EQ(types_of(next), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(raw_of(next[0].event), kMixedValues);
}

TEST(SpaceOrbDecoder, PacketCutShortByAHeaderIsAWrongLength) {
  const Bytes truncated(kMixedBall.begin(), kMixedBall.end() - 1);
  Feeder feeder;
  EXPECT_TRUE(feeder.feed(truncated).empty());
  const auto decoded = feeder.feed(kKeysARezero);
  ASSERT_EQ(types_of(decoded), (std::vector<EventType>{EventType::error, EventType::buttons}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(decoded[0].event.header, 'D');
  EXPECT_EQ(decoded[0].byte_index, truncated.size());  // on the K header
  EXPECT_EQ(decoded[1].event.mask, 0x41);
  EXPECT_EQ(feeder.decoder.stats().errors, 1u);
}

TEST(SpaceOrbDecoder, PacketCutShortByTheEndOfInputIsAWrongLength) {
  Feeder feeder;
  feeder.feed(Bytes(kErrorHardwareBrownOut.begin(), kErrorHardwareBrownOut.end() - 1));
  const auto decoded = feeder.finish();
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
}

TEST(SpaceOrbDecoder, TextPacketWithoutItsCheckByteIsAWrongLength) {
  Feeder feeder;
  const auto decoded = feeder.feed({'R', '\r'});
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
}

TEST(SpaceOrbDecoder, DataBytesBeforeAnyHeaderAreDiscarded) {
  Feeder feeder;
  EXPECT_TRUE(feeder.feed({0xC1, 0xE4, 0x80}).empty());
  EXPECT_EQ(feeder.decoder.stats().discarded_bytes, 3u);
  EXPECT_EQ(feeder.decoder.stats().errors, 0u);
  EXPECT_EQ(types_of(feeder.feed(kKeysARezero)), std::vector<EventType>{EventType::buttons});
}

TEST(SpaceOrbDecoder, DataBytesAfterACompleteFixedLengthPacketAreDiscarded) {
  Feeder feeder;
  EXPECT_EQ(feeder.feed(kRestBall).size(), 1u);
  EXPECT_TRUE(feeder.feed({0xC1, 0xC2}).empty());
  EXPECT_EQ(feeder.decoder.stats().discarded_bytes, 2u);
  EXPECT_TRUE(feeder.feed(kKeysReleased).empty());
  EXPECT_EQ(feeder.decoder.stats().errors, 0u);
  EXPECT_EQ(feeder.decoder.stats().packets, 2u);
}

TEST(SpaceOrbDecoder, SixtyFourBytePacketIsAccepted) {
  const Bytes longest = text_packet('!', "2" + std::string(61, 'x'));
  ASSERT_EQ(longest.size(), 64u);
  Feeder feeder;
  feeder.feed(longest);
  const auto decoded = feeder.finish();
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(decoded[0].text.size(), 62u);
}

TEST(SpaceOrbDecoder, OverlongPacketIsOneErrorAndItsRestIsDiscarded) {
  Bytes overlong = text_packet('R', std::string(70, 'x'));  // 72 bytes
  Feeder feeder;
  const auto decoded = feeder.feed(overlong);
  ASSERT_EQ(types_of(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::packet_too_long);
  EXPECT_EQ(decoded[0].byte_index, 64u);  // the 65th byte
  EXPECT_LE(decoded[0].text.size(), 64u);
  EXPECT_EQ(feeder.decoder.stats().discarded_bytes, 8u);
  EXPECT_EQ(feeder.decoder.stats().errors, 1u);

  // Resynchronised at the next header; the over-long packet gives nothing more there.
  const auto next = feeder.feed(kKeysARezero);
  ASSERT_EQ(types_of(next), std::vector<EventType>{EventType::buttons});
  EXPECT_EQ(feeder.decoder.stats().errors, 1u);
}

TEST(SpaceOrbDecoder, UnknownPacketsAreIgnored) {
  Feeder feeder;
  const auto decoded =
      feeder.feed(concat({checked({'X', 0xC1}), {'\n', 0x00, 'Q', 0x80}, kRestBall}));
  EXPECT_EQ(types_of(decoded), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(feeder.decoder.stats().errors, 0u);
}

TEST(SpaceOrbDecoder, CarriageReturnsBetweenPacketsAreHarmless) {
  Feeder feeder;
  const auto decoded = feeder.feed(concat({{'\r'}, kRestBall, {'\r', '\r'}, kKeysARezero, {'\r'}}));
  EXPECT_EQ(types_of(decoded), (std::vector<EventType>{EventType::motion, EventType::buttons}));
  EXPECT_EQ(feeder.decoder.stats().errors, 0u);
  EXPECT_EQ(feeder.decoder.stats().discarded_bytes, 0u);
}

TEST(SpaceOrbDecoder, AxisMapIsConfigurable) {
  Feeder feeder;
  feeder.decoder.set_axis_map(kUsbAxisMap);
  const auto decoded = feeder.feed(kMixedBall);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(raw_of(decoded[0].event), kMixedValues);
  // [x, -z, -y, rx, -rz, -ry] of X -512, Y 511, Z 3, x -1, y 1, z 341.
  EXPECT_EQ(axes_of(decoded[0].event), (Axes{-512, -3, -511, -1, -341, -1}));
}

TEST(SpaceOrbDecoder, SignaturePacketsAreBannersAndCheckedBallAndKeyPackets) {
  const struct {
    Bytes bytes;
    bool signature;
  } cases[] = {
      {kRestBall, true},
      {kKeysReleased, true},
      {kErrorHardwareBrownOut, false},
      {kNullRegion20, false},
  };
  for (const auto& c : cases) {
    Feeder feeder;
    feeder.feed(c.bytes);
    EXPECT_EQ(feeder.decoder.completed_signature(), c.signature) << int{c.bytes[0]};
  }
}

TEST(SpaceOrbDecoder, ResetForgetsEverythingButTheAxisMap) {
  Feeder feeder;
  feeder.decoder.set_axis_map(kUsbAxisMap);
  feeder.feed(concat({text_packet('R', kBannerText), kKeysARezero}));
  feeder.feed(Bytes(kRestBall.begin(), kRestBall.end() - 3));
  feeder.decoder.reset();

  EXPECT_EQ(feeder.decoder.device().model, Model::unknown);
  EXPECT_STREQ(feeder.decoder.device().firmware, "");
  EXPECT_EQ(feeder.decoder.stats().packets, 0u);
  // The half packet is gone: its tail is discarded, not completed.
  EXPECT_TRUE(feeder.feed({0xE1, 0xF2, 0xE5}).empty());
  EXPECT_TRUE(feeder.finish().empty());
  // Buttons are released again: the held A and rezero are reported anew.
  EXPECT_EQ(types_of(feeder.feed(kKeysARezero)), std::vector<EventType>{EventType::buttons});
  const auto motion = feeder.feed(kMixedBall);
  ASSERT_EQ(types_of(motion), (std::vector<EventType>{EventType::motion, EventType::buttons}));
  EXPECT_EQ(axes_of(motion[0].event), (Axes{-512, -3, -511, -1, -341, -1}));
}

TEST(SpaceOrbDecoder, FeedAppendsToTheCallersBuffer) {
  SpaceOrbDecoder decoder;
  EventBuffer out;
  out.add(EventType::echo);
  for (const std::uint8_t byte : kMixedBallButtonsAC)
    decoder.feed(byte, out);
  ASSERT_EQ(out.count, 3);
  EXPECT_EQ(out.events[0].type, EventType::echo);
  EXPECT_EQ(out.events[1].type, EventType::motion);
  EXPECT_EQ(out.events[2].type, EventType::buttons);
}

}  // namespace
}  // namespace ballmouse
