#include "protocol/prober.h"

#include <gtest/gtest.h>

#include <string>

namespace ballmouse {
namespace {

using Kind = ProbeStep::Kind;

std::string sent(const ProbeStep& step) {
  return std::string(reinterpret_cast<const char*>(step.bytes), step.length);
}

void receive(Prober& prober, const std::string& bytes, uint32_t now_ms) {
  for (const char byte : bytes)
    prober.on_byte(static_cast<uint8_t>(byte), now_ms);
}

// A SpaceOrb K packet (docs/protocols.md §3.3): header, period, buttons, reserved, check.
std::string spaceorb_k_packet(uint8_t period, uint8_t buttons) {
  const uint8_t check = static_cast<uint8_t>(('K' ^ period ^ buttons) & 0x7F);
  return std::string{'K', static_cast<char>(0x80 | period), static_cast<char>(0x80 | buttons),
                     static_cast<char>(0x80), static_cast<char>(0x80 | check)};
}

// Runs the prober to the Magellan listening phase without any answer, as 8.4 times it.
void skip_spaceball_phase(Prober& prober) {
  prober.start(0);
  ASSERT_EQ(prober.next(0).kind, Kind::set_line);
  ASSERT_EQ(prober.next(kSpaceballSettleMs).kind, Kind::send);
  const uint32_t after = kSpaceballSettleMs + kSpaceballReplyMs;
  const ProbeStep line = prober.next(after);
  ASSERT_EQ(line.kind, Kind::set_line);
  ASSERT_EQ(line.line, LineSetting::magellan_8n2_rtscts);
  const ProbeStep probe = prober.next(after);
  ASSERT_EQ(probe.kind, Kind::send);
  ASSERT_EQ(sent(probe), "\rvQ\r");
}

TEST(Prober, SpaceballAnswersTheResetAfterTheSettleTime) {
  Prober prober;
  prober.start(0);
  const ProbeStep line = prober.next(0);
  ASSERT_EQ(line.kind, Kind::set_line);
  EXPECT_EQ(line.line, LineSetting::spaceball_8n1_xonxoff);
  EXPECT_EQ(prober.next(999).kind, Kind::wait);
  const ProbeStep reset = prober.next(1000);
  ASSERT_EQ(reset.kind, Kind::send);
  EXPECT_EQ(sent(reset), "\r@RESET\r");
  EXPECT_EQ(prober.next(1050).kind, Kind::wait);
  receive(prober, "\x13\x11\r@1 Spaceball alive and well after a software reset.\r", 1200);
  const ProbeStep found = prober.next(1200);
  EXPECT_EQ(found.kind, Kind::found);
  EXPECT_EQ(found.family, Family::spaceball);
}

TEST(Prober, BannerFoundBehindNulsAndWithoutACarriageReturn) {
  Prober prober;
  prober.start(0);
  prober.next(0);
  prober.next(1000);
  receive(prober, std::string("\0\0\0@1 Spaceball", 15), 1300);
  EXPECT_EQ(prober.next(1300).family, Family::spaceball);
}

TEST(Prober, MagellanAnswersVersionQueryAt8N2) {
  Prober prober;
  skip_spaceball_phase(prober);
  receive(prober, "v  MAGELLAN  Version 5.79  by LOGITECH INC. 10/10/97", 3100);
  EXPECT_EQ(prober.next(3100).kind, Kind::wait) << "the packet is not complete before its CR";
  receive(prober, "\r", 3110);
  const ProbeStep found = prober.next(3110);
  EXPECT_EQ(found.kind, Kind::found);
  EXPECT_EQ(found.family, Family::magellan);
}

TEST(Prober, SpaceOrbFoundByListeningForAValidPacket) {
  Prober prober;
  skip_spaceball_phase(prober);
  const uint32_t listen_start = 3000 + kMagellanReplyMs;
  const ProbeStep line = prober.next(listen_start);
  ASSERT_EQ(line.kind, Kind::set_line);
  EXPECT_EQ(line.line, LineSetting::spaceorb_8n1_powered);
  std::string bad = spaceorb_k_packet(100, 0);
  bad[4] = static_cast<char>(bad[4] ^ 0x01);
  receive(prober, bad, listen_start + 100);
  EXPECT_EQ(prober.next(listen_start + 100).kind, Kind::wait) << "a wrong XOR proves nothing";
  receive(prober, spaceorb_k_packet(100, 0), listen_start + 1000);
  const ProbeStep found = prober.next(listen_start + 1000);
  EXPECT_EQ(found.kind, Kind::found);
  EXPECT_EQ(found.family, Family::spaceorb);
}

TEST(Prober, SilenceEndsTheRoundAndRetriesBackOff) {
  Prober prober;
  skip_spaceball_phase(prober);
  const uint32_t listen_start = 3000 + kMagellanReplyMs;
  prober.next(listen_start);
  EXPECT_EQ(prober.next(listen_start + kSpaceOrbListenMs - 1).kind, Kind::wait);
  EXPECT_EQ(prober.next(listen_start + kSpaceOrbListenMs).kind, Kind::not_found);
  EXPECT_EQ(Prober::retry_delay_ms(0), 1000u);
  EXPECT_EQ(Prober::retry_delay_ms(1), 2000u);
  EXPECT_EQ(Prober::retry_delay_ms(4), 16000u);
  EXPECT_EQ(Prober::retry_delay_ms(200), 16000u);
}

TEST(Prober, LateSpaceballBannerWinsInALaterPhase) {
  // 8.4: a 4000 still starting up ignores @RESET and sends its power-up banner by itself.
  Prober prober;
  skip_spaceball_phase(prober);
  receive(prober, "\x11\r@1 Spaceball alive and well after a poweron reset.\r", 3200);
  const ProbeStep found = prober.next(3200);
  EXPECT_EQ(found.kind, Kind::found);
  EXPECT_EQ(found.family, Family::spaceball);
}

TEST(Prober, SpaceballPhaseEndsAfterSilenceFollowingOtherBytes) {
  Prober prober;
  prober.start(0);
  prober.next(0);
  prober.next(1000);
  receive(prober, "?\r", 1100);
  EXPECT_EQ(prober.next(1100 + kSpaceballSilenceMs - 1).kind, Kind::wait);
  EXPECT_EQ(prober.next(1100 + kSpaceballSilenceMs).kind, Kind::set_line);
}

TEST(Prober, TimesWrapAround) {
  Prober prober;
  const uint32_t start = 0xFFFFFF00u;
  prober.start(start);
  prober.next(start);
  EXPECT_EQ(prober.next(start + 999).kind, Kind::wait);
  EXPECT_EQ(prober.next(start + 1000).kind, Kind::send);
}

}  // namespace
}  // namespace ballmouse
