// docs/protocols.md §8.3: the family is decided by the first signature packet; nothing comes out
// before the decision, and afterwards only the winner decodes.
#include "protocol/auto_decoder.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol/magellan_wire.h"
#include "protocol/spaceorb_packets.h"

namespace ballmouse {
namespace {

std::vector<Event> decode(AutoDecoder& decoder, const std::string& bytes, bool finish = false) {
  std::vector<Event> events;
  EventBuffer buffer;
  for (const char byte : bytes) {
    buffer.clear();
    decoder.feed(static_cast<uint8_t>(byte), buffer);
    events.insert(events.end(), buffer.events, buffer.events + buffer.count);
  }
  if (finish) {
    buffer.clear();
    decoder.finish(buffer);
    events.insert(events.end(), buffer.events, buffer.events + buffer.count);
  }
  return events;
}

std::string magellan_motion(std::initializer_list<int16_t> values) {
  int16_t raw[kAxisCount];
  std::copy(values.begin(), values.end(), raw);
  uint8_t packet[32];
  const size_t length = magellan_encode_standard_motion(raw, packet, sizeof packet);
  return std::string(reinterpret_cast<char*>(packet), length);
}

std::string spaceorb_text(uint8_t header, const std::string& text) {
  uint8_t packet[80];
  const size_t length =
      spaceorb_encode_text_packet(header, text.data(), text.size(), packet, sizeof packet);
  return std::string(reinterpret_cast<char*>(packet), length);
}

TEST(AutoDecoder, SpaceballBannerDecidesAndItsEventsComeOut) {
  AutoDecoder decoder;
  const auto events = decode(decoder,
                             "\x11\r@1 Spaceball alive and well after a poweron reset.\r"
                             "@2 Firmware version 2.42 created on 24-Oct-1997\r");
  EXPECT_EQ(decoder.family(), Family::spaceball);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, EventType::reset);
  EXPECT_EQ(events[1].type, EventType::device);
  EXPECT_STREQ(events[1].device.firmware, "2.42");
}

TEST(AutoDecoder, NothingBeforeTheDecisionThenTheSignaturePacketsOwnEvents) {
  AutoDecoder decoder;
  // Magellan echoes are not signature packets (8.3), so they are swallowed.
  const auto events = decode(decoder, "m3\rc3B\r" + magellan_motion({100, -200, 300, 0, 0, 0}));
  EXPECT_EQ(decoder.family(), Family::magellan);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::motion);
  EXPECT_EQ(events[0].axes[2], -300) << "the Magellan decoder's canonical frame";
}

TEST(AutoDecoder, AfterTheDecisionOtherFamiliesAreNotDecoded) {
  AutoDecoder decoder;
  decode(decoder, "\r@1 Spaceball alive and well after a software reset.\r");
  ASSERT_EQ(decoder.family(), Family::spaceball);
  for (const Event& event : decode(decoder, magellan_motion({1, 2, 3, 4, 5, 6}))) {
    EXPECT_NE(event.type, EventType::motion);
  }
}

TEST(AutoDecoder, SpaceOrbBannerPendingAtTheEndDecidesInFinish) {
  AutoDecoder decoder;
  const auto events =
      decode(decoder, spaceorb_text('R', " Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996"),
             /*finish=*/true);
  EXPECT_EQ(decoder.family(), Family::spaceorb);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, EventType::reset);
  EXPECT_EQ(events[1].type, EventType::device);
  EXPECT_EQ(events[1].device.model, Model::spaceorb360);
}

TEST(AutoDecoder, TextWithoutAnyPacketDecidesNothingAndResetStartsOver) {
  AutoDecoder decoder;
  // Lower-case letters and no CR: no family completes a packet, so nothing is emitted.
  std::string noise;
  for (int i = 0; i < 512; ++i)
    noise += static_cast<char>('a' + i % 26);
  EXPECT_TRUE(decode(decoder, noise).empty());
  EXPECT_EQ(decoder.family(), Family::unknown);
  decode(decoder, "\r@1 Spaceball alive\r");
  EXPECT_EQ(decoder.family(), Family::spaceball);
  decoder.reset();
  EXPECT_EQ(decoder.family(), Family::unknown);
  decode(decoder, magellan_motion({0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(decoder.family(), Family::magellan);
}

}  // namespace
}  // namespace ballmouse
