// The Spaceball decoder against hand-built byte strings whose meaning docs/protocols.md fixes:
// packets of 1.4, coding of 1.2 and 1.3, buttons of 6, models of 7, events of 8.1, errors and
// resynchronisation of 8.2, signature packets of 8.3.
#include "protocol/spaceball_decoder.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace ballmouse {
namespace {

using namespace std::string_literals;

struct Decoded {
  Event event;
  std::string text;  // copied: Event::text is only valid until the next feed()
};

std::vector<Decoded> feed(SpaceballDecoder& decoder, std::string_view bytes) {
  std::vector<Decoded> decoded;
  for (const char byte : bytes) {
    EventBuffer events;
    decoder.feed(static_cast<uint8_t>(byte), events);
    for (uint8_t i = 0; i < events.count; ++i) {
      const Event& event = events.events[i];
      decoded.push_back(
          {event, std::string(reinterpret_cast<const char*>(event.text), event.text_length)});
    }
  }
  return decoded;
}

std::vector<Decoded> decode(std::string_view bytes) {
  SpaceballDecoder decoder;
  return feed(decoder, bytes);
}

std::vector<EventType> types(const std::vector<Decoded>& decoded) {
  std::vector<EventType> result;
  for (const Decoded& d : decoded)
    result.push_back(d.event.type);
  return result;
}

std::vector<int16_t> raw_of(const Event& event) {
  return std::vector<int16_t>(event.raw, event.raw + kAxisCount);
}

std::vector<int16_t> axes_of(const Event& event) {
  return std::vector<int16_t>(event.axes, event.axes + kAxisCount);
}

// The motion packet verified through spacenavd (docs/testing.md §7.3): period 0x0010, then
// (100, -200, 300) and (40, -50, 60).
const std::string kMotion = "D\x00\x10\x00\x64\xff\x38\x01\x2c\x00\x28\xff\xce\x00\x3c\r"s;

// --- D packets (1.4) ---

TEST(SpaceballDecoder, MotionPacketGivesPeriodAndSixBigEndianValues) {
  const auto decoded = decode(kMotion);
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::motion});
  const Event& motion = decoded[0].event;
  EXPECT_EQ(raw_of(motion), (std::vector<int16_t>{100, -200, 300, 40, -50, 60}));
  EXPECT_EQ(axes_of(motion), (std::vector<int16_t>{100, -200, 300, 40, -50, 60}));
  EXPECT_TRUE(motion.has_period);
  EXPECT_EQ(motion.period, 0x0010);
}

TEST(SpaceballDecoder, EscapedMotionBytesDecodeToElevenThirteenCrAndCaret) {
  // t = (0x11, 0x13, 0x0D), r = (0x5E, 0, 0x015E), period 0x0320.
  const auto decoded = decode("D\x03\x20\x00^Q\x00^S\x00^M\x00^^\x00\x00\x01^^\r"s);
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(raw_of(decoded[0].event), (std::vector<int16_t>{17, 19, 13, 94, 0, 350}));
  EXPECT_EQ(decoded[0].event.period, 0x0320);
}

TEST(SpaceballDecoder, EscapedPeriodBytes) {
  // Period 0x0D11: both bytes need escapes.
  const auto decoded = decode("D^M^Q\x00\x01\x00\x02\x00\x03\x00\x04\x00\x05\x00\x06\r"s);
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(decoded[0].event.period, 0x0D11);
  EXPECT_EQ(raw_of(decoded[0].event), (std::vector<int16_t>{1, 2, 3, 4, 5, 6}));
}

TEST(SpaceballDecoder, LfAndNulInsideAPayloadAreData) {
  const auto decoded = decode("D\x00\x0a\x00\x0a\x0a\x00\x00\x00\x00\x00\x00\x00\x0a\x0a\r"s);
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(decoded[0].event.period, 0x000A);
  EXPECT_EQ(raw_of(decoded[0].event), (std::vector<int16_t>{10, 0x0A00, 0, 0, 0, 0x0A0A}));
}

TEST(SpaceballDecoder, DefaultMapKeepsTheSpaceballFrame) {
  // docs/protocols.md §5: Spaceball wire order is the canonical order, signs unchanged.
  const auto decoded = decode("D\x00\x00\x80\x00\x7f\xff\xff\xff\x00\x01\x12\x34\xed\xcc\r"s);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(axes_of(decoded[0].event),
            (std::vector<int16_t>{-32768, 32767, -1, 1, 0x1234, -0x1234}));
}

TEST(SpaceballDecoder, ConfiguredMapReordersAndNegatesWithSaturation) {
  SpaceballDecoder decoder;
  decoder.set_axis_map(kUsbAxisMap);  // [x, -z, -y, rx, -rz, -ry]
  const auto decoded =
      feed(decoder, "D\x00\x00\x00\x01\x80\x00\x00\x03\x00\x04\x00\x05\x00\x06\r"s);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(raw_of(decoded[0].event), (std::vector<int16_t>{1, -32768, 3, 4, 5, 6}));
  EXPECT_EQ(axes_of(decoded[0].event), (std::vector<int16_t>{1, -3, 32767, 4, -6, -5}));
}

TEST(SpaceballDecoder, AxisMapSurvivesReset) {
  SpaceballDecoder decoder;
  decoder.set_axis_map(kMagellanAxisMap);
  decoder.reset();
  const auto decoded =
      feed(decoder, "D\x00\x00\x00\x01\x00\x02\x00\x03\x00\x04\x00\x05\x00\x06\r"s);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(axes_of(decoded[0].event), (std::vector<int16_t>{1, 2, -3, 4, 5, -6}));
}

TEST(SpaceballDecoder, ShortAndLongMotionPacketsAreOneErrorEach) {
  SpaceballDecoder decoder;
  const auto short_packet =
      feed(decoder, "D\x00\x10\x00\x64\xff\x38\x01\x2c\x00\x28\xff\xce\x00\r"s);
  ASSERT_EQ(types(short_packet), std::vector<EventType>{EventType::error});
  EXPECT_EQ(short_packet[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(short_packet[0].event.header, 'D');
  const auto long_packet =
      feed(decoder, "D\x00\x10\x00\x64\xff\x38\x01\x2c\x00\x28\xff\xce\x00\x3c\x00\r"s);
  ASSERT_EQ(types(long_packet), std::vector<EventType>{EventType::error});
  EXPECT_EQ(long_packet[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(decoder.stats().errors, 2u);
  EXPECT_EQ(decoder.stats().packets, 0u);
  // 8.2: decoding resumes at the next packet.
  EXPECT_EQ(types(feed(decoder, kMotion)), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(decoder.stats().packets, 1u);
}

TEST(SpaceballDecoder, LostCrGivesOneErrorThenDecodesTheNextPacket) {
  std::string merged = kMotion;
  merged.pop_back();  // the CR between two D packets is lost
  const auto decoded = decode(merged + kMotion + kMotion);
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::error, EventType::motion}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(raw_of(decoded[1].event), (std::vector<int16_t>{100, -200, 300, 40, -50, 60}));
}

// --- Framing and escapes (1.2, 8.2) ---

TEST(SpaceballDecoder, UnknownEscapeIsAnErrorAndThePacketIsDropped) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, "K^A@\rK@A\r");
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::error, EventType::buttons}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_escape);
  EXPECT_EQ(decoded[0].event.header, 'K');
  EXPECT_EQ(decoded[1].event.mask, 0x0001);
  EXPECT_EQ(decoder.stats().errors, 1u);
}

TEST(SpaceballDecoder, LowerCaseEscapeLettersAreNotEscapes) {
  // Only ^Q ^S ^M ^^ are defined, even though q & 1F = 11.
  const auto decoded = decode("K@^q\r");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_escape);
}

TEST(SpaceballDecoder, CaretRightBeforeCrIsABadEscapeAndTheCrStillEndsThePacket) {
  const auto decoded = decode("K@A^\rK@B\r");
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::error, EventType::buttons}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_escape);
  EXPECT_EQ(decoded[1].event.mask, 0x0002);
}

TEST(SpaceballDecoder, RawXonXoffAreDroppedAnywhere) {
  // Before the header, inside the payload and between `^` and its letter.
  const auto decoded = decode(
      "\x11\x13K\x11@\x13\x41\r"
      "D\x00\x10\x00^\x11Q\xff\x38\x01\x2c\x00\x28\xff\xce\x00\x3c\x13\r"s);
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::buttons, EventType::motion}));
  EXPECT_EQ(decoded[0].event.mask, 0x0001);
  EXPECT_EQ(raw_of(decoded[1].event), (std::vector<int16_t>{0x11, -200, 300, 40, -50, 60}));
}

TEST(SpaceballDecoder, LfAndNulBeforeAHeaderAreSkipped) {
  const auto decoded = decode("\0\0\nK@A\r\n\0K@@\r"s);
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::buttons, EventType::buttons}));
  EXPECT_EQ(decoded[0].event.mask, 0x0001);
  EXPECT_EQ(decoded[1].event.mask, 0x0000);
}

TEST(SpaceballDecoder, PowerOnMarkerAndEmptyPacketsGiveNothing) {
  SpaceballDecoder decoder;
  EXPECT_TRUE(feed(decoder, "\x11\r\n\r\r\x13\r").empty());
  EXPECT_EQ(decoder.stats().packets, 0u);
  EXPECT_EQ(decoder.stats().errors, 0u);
}

TEST(SpaceballDecoder, SixtyFourBytesFitAndSixtyFiveAreTooLong) {
  SpaceballDecoder decoder;
  const std::string longest = "%" + std::string(63, 'x');
  const auto fits = feed(decoder, longest + "\r");
  ASSERT_EQ(types(fits), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(fits[0].text, std::string(63, 'x'));

  // An escaped byte counts once: 64 decoded bytes, 65 on the wire.
  const auto escaped = feed(decoder, "%" + std::string(62, 'x') + "^^\r");
  ASSERT_EQ(types(escaped), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(escaped[0].text, std::string(62, 'x') + "^");

  const auto too_long = feed(decoder, "%" + std::string(63, 'x') + "yz12\r");
  ASSERT_EQ(types(too_long), std::vector<EventType>{EventType::error});
  EXPECT_EQ(too_long[0].event.error, ErrorCode::packet_too_long);
  EXPECT_EQ(too_long[0].event.header, '%');
  EXPECT_EQ(too_long[0].event.text_length, 0);     // a dropped packet's bytes mean nothing
  EXPECT_EQ(decoder.stats().discarded_bytes, 4u);  // y, z, 1, 2
  EXPECT_EQ(decoder.stats().errors, 1u);
  EXPECT_EQ(types(feed(decoder, "K@A\r")), std::vector<EventType>{EventType::buttons});
}

TEST(SpaceballDecoder, AnOverlongDmotionPacketIsOneError) {
  // A run of motion data without CRs never yields more than one error per packet.
  SpaceballDecoder decoder;
  std::string stream = "D";
  for (int i = 0; i < 200; ++i)
    stream += "\x01\x02"s;
  const auto decoded = feed(decoder, stream + "\r" + kMotion);
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::error, EventType::motion}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::packet_too_long);
  EXPECT_EQ(decoder.stats().errors, 1u);
  EXPECT_EQ(decoder.stats().discarded_bytes, 401u - 64u);
}

TEST(SpaceballDecoder, PartialPacketAtEndOfInputGivesNothing) {
  SpaceballDecoder decoder;
  EXPECT_TRUE(feed(decoder, "K@A").empty());
  EventBuffer events;
  decoder.finish(events);
  EXPECT_EQ(events.count, 0);
  EXPECT_FALSE(decoder.completed_signature());
}

// --- K packets (1.7, 6) ---

struct KBit {
  uint8_t b1;
  uint8_t b2;
  uint16_t mask;
};

TEST(SpaceballDecoder, KBitsFollowTheSectionSixTable) {
  const KBit table[] = {
      {0x40, 0x41, 1u << 0}, {0x40, 0x42, 1u << 1}, {0x40, 0x44, 1u << 2},  {0x40, 0x48, 1u << 3},
      {0x41, 0x40, 1u << 4}, {0x42, 0x40, 1u << 5}, {0x44, 0x40, 1u << 6},  {0x50, 0x40, 1u << 7},
      {0x48, 0x40, 1u << 8}, {0x40, 0x60, 1u << 9}, {0x40, 0x50, 1u << 10}, {0x60, 0x40, 1u << 11},
  };
  for (const KBit& bit : table) {
    const std::string packet = {'K', static_cast<char>(bit.b1), static_cast<char>(bit.b2), '\r'};
    const auto decoded = decode(packet);
    ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::buttons});
    EXPECT_EQ(decoded[0].event.mask, bit.mask) << std::hex << int{bit.b1} << " " << int{bit.b2};
  }
}

TEST(SpaceballDecoder, ThreeThousandThreeRightPressIsButtonsEightAndEleven) {
  // 1.7: Right sets b2 bit 4 and the pick bit b1 bit 4.
  const auto decoded = decode("KPP\r");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].event.mask, (1u << 7) | (1u << 10));
}

TEST(SpaceballDecoder, KConstantBitsAreIgnored) {
  // Bits 6 and 7 of both bytes: present, absent, or set where they should be clear.
  EXPECT_EQ(decode("K\x00\x01\r"s)[0].event.mask, 0x0001);
  EXPECT_EQ(decode("K\xc0\xc0\r"s)[0].event.mask, 0x0000);
  EXPECT_EQ(decode("K\x7f\x7f\r"s)[0].event.mask, 0x0FFF);
}

TEST(SpaceballDecoder, EveryKPacketGivesAButtonsEventEvenUnchanged) {
  EXPECT_EQ(types(decode("K@A\rK@A\rK@A\r")),
            (std::vector<EventType>{EventType::buttons, EventType::buttons, EventType::buttons}));
}

TEST(SpaceballDecoder, KOfWrongLengthIsAnError) {
  const auto decoded = decode("K@\rK@AA\rK@A\r");
  ASSERT_EQ(types(decoded),
            (std::vector<EventType>{EventType::error, EventType::error, EventType::buttons}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(decoded[1].event.error, ErrorCode::bad_length);
}

// --- `.` packets (1.7, 6) ---

TEST(SpaceballDecoder, DotBitsFollowTheSectionSixTable) {
  const KBit table[] = {
      {0x60, 0x41, 1u << 0}, {0x60, 0x42, 1u << 1}, {0x60, 0x44, 1u << 2},  {0x60, 0x48, 1u << 3},
      {0x60, 0x50, 1u << 4}, {0x60, 0x60, 1u << 5}, {0x60, 0xc0, 1u << 6},  {0x61, 0x40, 1u << 7},
      {0x62, 0x40, 1u << 8}, {0x64, 0x40, 1u << 9}, {0x68, 0x40, 1u << 10}, {0x70, 0x40, 1u << 11},
  };
  for (const KBit& bit : table) {
    const std::string packet = {'.', static_cast<char>(bit.b1), static_cast<char>(bit.b2), '\r'};
    const auto decoded = decode(packet);
    ASSERT_FALSE(decoded.empty());
    EXPECT_EQ(decoded.back().event.type, EventType::buttons);
    EXPECT_EQ(decoded.back().event.mask, bit.mask) << std::hex << int{bit.b1} << " " << int{bit.b2};
  }
}

TEST(SpaceballDecoder, OrientationBitAndConstantBitsAreNotButtons) {
  // b1 bit 5 (orientation), b1 bits 6-7 and b2 bit 6 set, no button pressed.
  const auto decoded = decode(".\xe0\x40\r"s);
  ASSERT_FALSE(decoded.empty());
  EXPECT_EQ(decoded.back().event.mask, 0x0000);
}

TEST(SpaceballDecoder, FirstDotPacketReportsA4000ThenTheButtons) {
  SpaceballDecoder decoder;
  const auto first = feed(decoder, ".`A\r");  // right-handed, button 1
  ASSERT_EQ(types(first), (std::vector<EventType>{EventType::device, EventType::buttons}));
  EXPECT_EQ(first[0].event.device.family, Family::spaceball);
  EXPECT_EQ(first[0].event.device.model, Model::sb4000flx);
  EXPECT_EQ(first[0].event.device.lefty, Lefty::right_handed);
  EXPECT_EQ(first[1].event.mask, 0x0001);
  // Nothing new about the device: buttons only.
  EXPECT_EQ(types(feed(decoder, ".`@\r")), std::vector<EventType>{EventType::buttons});
  // Orientation bit clear: left-handed, a new device event.
  const auto lefty = feed(decoder, ".@@\r");
  ASSERT_EQ(types(lefty), (std::vector<EventType>{EventType::device, EventType::buttons}));
  EXPECT_EQ(lefty[0].event.device.lefty, Lefty::left_handed);
  EXPECT_EQ(decoder.device().lefty, Lefty::left_handed);
}

TEST(SpaceballDecoder, KIsIgnoredOnceADotPacketWasSeen) {
  SpaceballDecoder decoder;
  EXPECT_EQ(types(feed(decoder, "K@A\r")), std::vector<EventType>{EventType::buttons});
  feed(decoder, ".`A\r");
  EXPECT_TRUE(feed(decoder, "K@@\r").empty());
  EXPECT_EQ(types(feed(decoder, ".`@\r")), std::vector<EventType>{EventType::buttons});
}

TEST(SpaceballDecoder, DotOfWrongLengthIsAnErrorAndTellsNothing) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, ".`\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
  EXPECT_EQ(decoder.device().model, Model::unknown);
  EXPECT_EQ(types(feed(decoder, "K@A\r")), std::vector<EventType>{EventType::buttons});
}

// --- Banners (1.4, 7, 8.1) ---

TEST(SpaceballDecoder, FirstBannerLineIsAReset) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, "\x11\r@1 Spaceball alive and well after a poweron reset.\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::reset});
  EXPECT_EQ(decoded[0].event.device.family, Family::spaceball);
  EXPECT_EQ(decoded[0].event.header, '@');
  EXPECT_EQ(decoded[0].text, "1 Spaceball alive and well after a poweron reset.");
}

TEST(SpaceballDecoder, ResetBannerWithoutCrBeforeIt) {
  // 1.5: some balls send no CR before `@1`; the preceding XON alone is flow control.
  EXPECT_EQ(types(decode("\x11@1 Spaceball alive and well after a software reset.\r")),
            std::vector<EventType>{EventType::reset});
}

struct FirmwareCase {
  const char* banner;
  const char* firmware;
  Model model;
};

TEST(SpaceballDecoder, SecondBannerLineGivesFirmwareAndAProvisionalModel) {
  const FirmwareCase cases[] = {
      {"@2 Firmware version 2.02 created on 10-Jan-91\r", "2.02", Model::sb2003},
      {"@2 Firmware version 2.13 created on 10-Jan-92\r", "2.13", Model::sb2003},
      {"@2 Firmware version 2.15 created on 10-Jan-92\r", "2.15", Model::sb2003},
      {"@2 Firmware version 2.42 created on 24-Oct-1997\r", "2.42", Model::sb2003},
      {"@2 Firmware version 2.35 created on 10-Jan-95\r", "2.35", Model::sb3003},
      {"@2 Firmware version 2.62 created on 10-Jan-96\r", "2.62", Model::sb3003},
      {"@2 Firmware version 2.63 created on 10-Jan-96\r", "2.63", Model::sb3003},
      {"@2 Firmware version 2.43 created on 10-Jan-98\r", "2.43", Model::sb4000flx},
      {"@2 Firmware version 2.45 created on 10-Jan-99\r", "2.45", Model::sb4000flx},
      {"@2 Firmware version 3.10 created on 10-Jan-99\r", "3.10", Model::unknown},
  };
  for (const FirmwareCase& c : cases) {
    SpaceballDecoder decoder;
    const auto decoded = feed(decoder, c.banner);
    ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::device}) << c.banner;
    EXPECT_STREQ(decoded[0].event.device.firmware, c.firmware);
    EXPECT_EQ(decoded[0].event.device.model, c.model) << c.banner;
    EXPECT_EQ(decoded[0].event.device.family, Family::spaceball);
    EXPECT_EQ(decoded[0].event.device.lefty, Lefty::unknown);
  }
}

TEST(SpaceballDecoder, EverySecondBannerLineGivesADeviceEvent) {
  const std::string banner = "@2 Firmware version 2.42 created on 24-Oct-1997\r";
  EXPECT_EQ(types(decode(banner + banner)),
            (std::vector<EventType>{EventType::device, EventType::device}));
}

TEST(SpaceballDecoder, LaterProvisionalGuessReplacesAnEarlierOne) {
  SpaceballDecoder decoder;
  feed(decoder, "@2 Firmware version 2.63 created on 10-Jan-96\r");
  const auto decoded = feed(decoder, "@2 Firmware version 2.45 created on 10-Jan-99\r");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].event.device.model, Model::sb4000flx);
}

TEST(SpaceballDecoder, StrongEvidenceIsNotReplacedByALaterBanner) {
  SpaceballDecoder decoder;
  feed(decoder, "Hm3003C\r");
  const auto decoded = feed(decoder,
                            "@1 Spaceball alive and well after a watchdog reset.\r"
                            "@2 Firmware version 2.42 created on 24-Oct-1997\r");
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::reset, EventType::device}));
  EXPECT_EQ(decoded[1].event.device.model, Model::sb3003c);
  EXPECT_STREQ(decoded[1].event.device.firmware, "2.42");
}

TEST(SpaceballDecoder, OtherAtPacketsAreEchoes) {
  const auto decoded = decode("@3 something\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(decoded[0].text, "3 something");
}

// --- H replies (1.4, 7) ---

struct ModelCase {
  const char* reply;
  Model model;
};

TEST(SpaceballDecoder, ModelRepliesNameTheModel) {
  const ModelCase cases[] = {
      {"Hm1003\r", Model::sb1003},   {"Hm2003\r", Model::sb2003}, {"Hm2003B\r", Model::sb2003b},
      {"Hm2003C\r", Model::sb2003c}, {"Hm3003\r", Model::sb3003}, {"Hm3003C\r", Model::sb3003c},
  };
  for (const ModelCase& c : cases) {
    SpaceballDecoder decoder;
    const auto decoded = feed(decoder, c.reply);
    ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::device}) << c.reply;
    EXPECT_EQ(decoded[0].event.device.model, c.model) << c.reply;
    EXPECT_TRUE(decoder.completed_signature()) << c.reply;
  }
}

TEST(SpaceballDecoder, ModelReplyReplacesTheBannerGuess) {
  SpaceballDecoder decoder;
  feed(decoder, "@2 Firmware version 2.15 created on 10-Jan-92\r");
  const auto decoded = feed(decoder, "Hm2003B\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::device});
  EXPECT_EQ(decoded[0].event.device.model, Model::sb2003b);
  EXPECT_STREQ(decoded[0].event.device.firmware, "2.15");
}

TEST(SpaceballDecoder, UnknownModelReplyIsAnEcho) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, "Hm2003X5\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(decoded[0].text, "m2003X5");
  EXPECT_FALSE(decoder.completed_signature());
  EXPECT_EQ(decoder.device().model, Model::unknown);
}

TEST(SpaceballDecoder, RepeatedModelReplyIsAnEchoTheSecondTime) {
  SpaceballDecoder decoder;
  feed(decoder, "Hm3003C\r");
  const auto decoded = feed(decoder, "Hm3003C\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(decoded[0].event.header, 'H');
}

TEST(SpaceballDecoder, HvFirmwareReplyIsA4000InAnyCase) {
  for (const char* reply :
       {"HvFirmware version 2.42 created on 24-Oct-1997\r",
        "HVFIRMWARE VERSION 2.42 CREATED ON 24-OCT-1997\r", "Hvfirmware version 2.42\r"}) {
    SpaceballDecoder decoder;
    feed(decoder, "@2 Firmware version 2.42 created on 24-Oct-1997\r");
    const auto decoded = feed(decoder, reply);
    ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::device}) << reply;
    EXPECT_EQ(decoded[0].event.device.model, Model::sb4000flx) << reply;
    EXPECT_STREQ(decoded[0].event.device.firmware, "2.42");
    EXPECT_TRUE(decoder.completed_signature());
  }
}

TEST(SpaceballDecoder, Alpha3VersionRepliesGiveOnlyTheFirmware) {
  SpaceballDecoder decoder;
  feed(decoder, "@2 Firmware version 2.63 created on 10-Jan-96\r");
  const auto short_form = feed(decoder, "HvV2.64 12-Mar-96\r");
  ASSERT_EQ(types(short_form), std::vector<EventType>{EventType::device});
  EXPECT_STREQ(short_form[0].event.device.firmware, "2.64");
  EXPECT_EQ(short_form[0].event.device.model, Model::sb3003);
  EXPECT_FALSE(decoder.completed_signature());
  const auto long_form = feed(decoder, "Hv Firmware version 2.65 created on 1-Apr-96\r");
  ASSERT_EQ(types(long_form), std::vector<EventType>{EventType::device});
  EXPECT_STREQ(long_form[0].event.device.firmware, "2.65");
  EXPECT_EQ(long_form[0].event.device.model, Model::sb3003);
}

TEST(SpaceballDecoder, OtherHelpRepliesAreEchoes) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, "Hss20.48N 0.5632Nm 10bit\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(decoded[0].text, "ss20.48N 0.5632Nm 10bit");
  EXPECT_EQ(decoder.device().firmware[0], '\0');
}

// --- `"` descriptor lines (1.4, 7) ---

TEST(SpaceballDecoder, DescriptorLinesGiveModelHandednessAndFirmware) {
  SpaceballDecoder decoder;
  const auto line1 = feed(decoder, "\"1 Spaceball 4000 FLX\r");
  ASSERT_EQ(types(line1), std::vector<EventType>{EventType::device});
  EXPECT_EQ(line1[0].event.device.model, Model::sb4000flx);
  EXPECT_TRUE(decoder.completed_signature());

  const auto line2 = feed(decoder, "\"2 B:12 L PnP:1 Az:1 Sns:S 2710 14\r");
  ASSERT_EQ(types(line2), std::vector<EventType>{EventType::device});
  EXPECT_EQ(line2[0].event.device.lefty, Lefty::left_handed);
  EXPECT_FALSE(decoder.completed_signature());

  const auto line3 = feed(decoder, "\"3 V2.42 created on Oct-24-1997\r");
  ASSERT_EQ(types(line3), std::vector<EventType>{EventType::device});
  EXPECT_STREQ(line3[0].event.device.firmware, "2.42");
  EXPECT_EQ(line3[0].event.device.model, Model::sb4000flx);
  EXPECT_EQ(line3[0].event.device.lefty, Lefty::left_handed);

  const auto line4 = feed(decoder, "\"4 Copyright(C) 1997 Spacetec IMC Corporation\r");
  ASSERT_EQ(types(line4), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(line4[0].event.header, '"');
  EXPECT_EQ(line4[0].text, "4 Copyright(C) 1997 Spacetec IMC Corporation");
}

TEST(SpaceballDecoder, RightHandedDescriptorLine) {
  const auto decoded = decode("\"2 B:12 R PnP:0 Az:0 Sns:C 2710 14\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::device});
  EXPECT_EQ(decoded[0].event.device.lefty, Lefty::right_handed);
  // 7: a `"2` line alone identifies the 4000.
  EXPECT_EQ(decoded[0].event.device.model, Model::sb4000flx);
}

TEST(SpaceballDecoder, FiveThousandDescriptorSticksAgainst4000Evidence) {
  SpaceballDecoder decoder;
  const auto line1 = feed(decoder, "\"1 Spaceball 5000FLX-A\r");
  ASSERT_EQ(line1.size(), 1u);
  EXPECT_EQ(line1[0].event.device.model, Model::sb5000flxa);
  feed(decoder, "\"2 B:12 R PnP:0 Az:0 Sns:S 2710 14\r");
  feed(decoder, "HvFirmware version 2.45 created on 24-Oct-1999\r");
  const auto dot = feed(decoder, ".`A\r");
  ASSERT_FALSE(dot.empty());
  EXPECT_EQ(dot.back().event.mask, 0x0001);
  EXPECT_EQ(decoder.device().model, Model::sb5000flxa);
  EXPECT_EQ(decoder.device().lefty, Lefty::right_handed);
}

TEST(SpaceballDecoder, DotPacketOverridesAnotherStrongModel) {
  // 7: a `.` packet makes the model 4000FLX unless it is 5000FLX-A.
  SpaceballDecoder decoder;
  feed(decoder, "Hm2003C\r");
  const auto decoded = feed(decoder, ".`A\r");
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::device, EventType::buttons}));
  EXPECT_EQ(decoded[0].event.device.model, Model::sb4000flx);
}

TEST(SpaceballDecoder, DeviceEventCarriesEveryKnownField) {
  SpaceballDecoder decoder;
  feed(decoder, "@2 Firmware version 2.42 created on 24-Oct-1997\r");
  feed(decoder, "\"2 B:12 L PnP:0 Az:0 Sns:S 2710 14\r");
  const auto decoded = feed(decoder, "@2 Firmware version 2.42 created on 24-Oct-1997\r");
  ASSERT_EQ(decoded.size(), 1u);
  const DeviceInfo& device = decoded[0].event.device;
  EXPECT_EQ(device.family, Family::spaceball);
  EXPECT_EQ(device.model, Model::sb4000flx);
  EXPECT_EQ(device.lefty, Lefty::left_handed);
  EXPECT_STREQ(device.firmware, "2.42");
}

// --- Errors reported by the ball (1.4, 8.2) ---

TEST(SpaceballDecoder, Alpha3ErrorLettersBecomeBits) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, "EE\rE@AH\r");
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::error, EventType::error}));
  EXPECT_EQ(decoded[0].event.error, ErrorCode::device_error);
  EXPECT_EQ(decoded[0].event.error_bits, 1u << 5);  // E: receive overflow
  EXPECT_EQ(decoded[0].event.header, 'E');
  EXPECT_EQ(decoded[0].text, "E");
  EXPECT_EQ(decoded[1].event.error_bits, (1u << 0) | (1u << 1) | (1u << 8));
  EXPECT_EQ(decoder.stats().errors, 2u);
  EXPECT_EQ(decoder.stats().packets, 2u);
}

TEST(SpaceballDecoder, FourThousandErrorIsABitField) {
  SpaceballDecoder decoder;
  feed(decoder, "\"1 Spaceball 4000 FLX\r");
  // Upper 0 1 0 0 0 E10 E9 E8, lower 0 1 E6 … E1.
  const auto decoded = feed(decoder, "E@P\rED@\rEGa\r");
  ASSERT_EQ(decoded.size(), 3u);
  EXPECT_EQ(decoded[0].event.error, ErrorCode::device_error);
  EXPECT_EQ(decoded[0].event.error_bits, 1u << 4);  // E5 receive queue overflow
  EXPECT_EQ(decoded[1].event.error_bits, 1u << 9);  // E10 command unrecognised
  EXPECT_EQ(decoded[2].event.error_bits, (1u << 7) | (1u << 8) | (1u << 9) | (1u << 0) | (1u << 5));
}

TEST(SpaceballDecoder, TwoCodeErrorIsLettersUntilTheModelIsA4000) {
  // The same packet as the E5 above, from a ball not known to be a 4000: alpha-3 codes `@` and
  // `P` (not a code letter).
  const auto decoded = decode("E@P\r");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].event.error_bits, 1u << 0);
}

TEST(SpaceballDecoder, FourThousandWithMoreThanTwoCodesIsLetters) {
  SpaceballDecoder decoder;
  feed(decoder, ".`@\r");
  const auto decoded = feed(decoder, "EDEF\r");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].event.error_bits, (1u << 4) | (1u << 5) | (1u << 6));
}

TEST(SpaceballDecoder, ErrorWithoutCodeIsMalformed) {
  const auto decoded = decode("E\r");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_length);
}

TEST(SpaceballDecoder, QuestionMarkIsABadCommandReply) {
  SpaceballDecoder decoder;
  const auto decoded = feed(decoder, "?xyz\r");
  ASSERT_EQ(types(decoded), std::vector<EventType>{EventType::error});
  EXPECT_EQ(decoded[0].event.error, ErrorCode::bad_command);
  EXPECT_EQ(decoded[0].event.header, '?');
  EXPECT_EQ(decoded[0].text, "xyz");
  EXPECT_EQ(decoder.stats().errors, 1u);
}

// --- Echoes (1.4, 8.1) ---

TEST(SpaceballDecoder, CommandEchoesCarryHeaderAndText) {
  const auto decoded = decode("%test\r test\rMSSV\rP@r@r\rZ\0\0\0\0\0\0\0\0\0\0\0\0\rN@!\r-\r"s);
  ASSERT_EQ(decoded.size(), 7u);
  const std::pair<char, std::string> expected[] = {
      {'%', "test"}, {' ', "test"}, {'M', "SSV"}, {'P', "@r@r"}, {'Z', std::string(12, '\0')},
      {'N', "@!"},   {'-', ""}};
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    EXPECT_EQ(decoded[i].event.type, EventType::echo);
    EXPECT_EQ(decoded[i].event.header, expected[i].first);
    EXPECT_EQ(decoded[i].text, expected[i].second);
  }
}

// --- Printable communications mode (1.3, 8.2) ---

TEST(SpaceballDecoder, PrintableModeFollowsTheAcknowledgedCommunicationsMode) {
  SpaceballDecoder decoder;
  // Still binary: `^A` is a bad escape.
  EXPECT_EQ(feed(decoder, "%^A\r")[0].event.error, ErrorCode::bad_escape);
  ASSERT_EQ(types(feed(decoder, "CP\r")), std::vector<EventType>{EventType::echo});

  // D, period 0x0010, (100, -1, 300, 40, -50, 60) packed 6 bits a character after the `^`,
  // 3F sent as `?`.
  const auto motion = feed(decoder, "D^@A@@YO??@Rp@JO?N@Cp\r");
  ASSERT_EQ(types(motion), std::vector<EventType>{EventType::motion});
  EXPECT_EQ(motion[0].event.period, 0x0010);
  EXPECT_EQ(raw_of(motion[0].event), (std::vector<int16_t>{100, -1, 300, 40, -50, 60}));

  // Unchanged up to the first unprintable byte: "ab", then 01 5E packed.
  const auto echo = feed(decoder, "%ab^@Ux\r");
  ASSERT_EQ(types(echo), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(echo[0].text, "ab\x01^");

  // A fully printable packet has no `^` at all.
  EXPECT_EQ(feed(decoder, "K@A\r")[0].event.mask, 0x0001);

  ASSERT_EQ(types(feed(decoder, "CB\r")), std::vector<EventType>{EventType::echo});
  EXPECT_EQ(raw_of(feed(decoder, kMotion)[0].event),
            (std::vector<int16_t>{100, -200, 300, 40, -50, 60}));
}

TEST(SpaceballDecoder, PrintableWithLineFeedsAndTheAnswerToC) {
  SpaceballDecoder decoder;
  ASSERT_EQ(types(feed(decoder, "Cp\r\n")), std::vector<EventType>{EventType::echo});
  const auto decoded = feed(decoder, "%ab^@Ux\r\nK@A\r\n");
  ASSERT_EQ(types(decoded), (std::vector<EventType>{EventType::echo, EventType::buttons}));
  EXPECT_EQ(decoded[0].text, "ab\x01^");
  // `Cb`: binary again, still with CR LF.
  feed(decoder, "Cb\r\n");
  EXPECT_EQ(feed(decoder, "%^A\r\n")[0].event.error, ErrorCode::bad_escape);
}

TEST(SpaceballDecoder, ResetBannerRestoresBinaryMode) {
  SpaceballDecoder decoder;
  feed(decoder, "CP\r");
  feed(decoder, "@1 Spaceball alive and well after a software reset.\r");
  EXPECT_EQ(types(feed(decoder, kMotion)), std::vector<EventType>{EventType::motion});
}

// --- Signature packets (8.3) ---

TEST(SpaceballDecoder, SignatureIsCompletedOnlyByTheSignaturePackets) {
  const std::pair<std::string, bool> cases[] = {
      {"@1 Spaceball alive and well after a poweron reset.\r", true},
      {"@2 Firmware version 2.42 created on 24-Oct-1997\r", true},
      {kMotion, true},
      {"K@A\r", true},
      {"K\x00\x01\r"s, false},
      {"K@\x01\r"s, false},
      {".`A\r", true},
      {"HvFirmware version 2.42 created on 24-Oct-1997\r", true},
      {"Hm2003B\r", true},
      {"\"1 Spaceball 4000 FLX\r", true},
      {"\"2 B:12 R PnP:0 Az:0 Sns:S 2710 14\r", false},
      {"D\x00\x10\x00\r"s, false},
      {"%test\r", false},
      {"EE\r", false},
      {"?\r", false},
      {"@3\r", false},
  };
  for (const auto& [packet, signature] : cases) {
    SpaceballDecoder decoder;
    for (std::size_t i = 0; i < packet.size(); ++i) {
      EventBuffer events;
      decoder.feed(static_cast<uint8_t>(packet[i]), events);
      const bool last = i + 1 == packet.size();
      EXPECT_EQ(decoder.completed_signature(), last && signature) << packet << " byte " << i;
    }
    EventBuffer events;
    decoder.finish(events);
    EXPECT_FALSE(decoder.completed_signature());
  }
}

// --- State ---

TEST(SpaceballDecoder, ResetForgetsEverythingLearned) {
  SpaceballDecoder decoder;
  feed(decoder, ".@A\rCP\r%^A\rK@A");
  decoder.reset();
  EXPECT_EQ(decoder.device().model, Model::unknown);
  EXPECT_EQ(decoder.device().lefty, Lefty::unknown);
  EXPECT_EQ(decoder.device().family, Family::spaceball);
  EXPECT_EQ(decoder.stats().packets, 0u);
  EXPECT_EQ(decoder.stats().errors, 0u);
  // No half packet, binary mode, and `K` counts again.
  EXPECT_EQ(types(feed(decoder, "K@B\r")), std::vector<EventType>{EventType::buttons});
  EXPECT_EQ(feed(decoder, "%^A\r")[0].event.error, ErrorCode::bad_escape);
}

TEST(SpaceballDecoder, StatsCountPacketsAndErrors) {
  SpaceballDecoder decoder;
  feed(decoder, kMotion + "K@A\rK@\r^\r%^x\r\x11\r");
  EXPECT_EQ(decoder.stats().packets, 3u);  // D, K, and the `^` header's echo
  EXPECT_EQ(decoder.stats().errors, 2u);   // short K, bad escape
}

}  // namespace
}  // namespace ballmouse
