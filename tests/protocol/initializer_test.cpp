// The init of docs/protocols.md §1.6 and §2.7 as the bridge and the host send it.
#include "protocol/initializer.h"

#include <gtest/gtest.h>

#include <string>

#include "protocol/spaceball_decoder.h"

namespace ballmouse {
namespace {

class SpaceballInit : public testing::Test {
 protected:
  // Decodes what the ball "sends" and hands the events to the initializer.
  void ball_sends(const std::string& bytes, uint32_t now_ms) {
    for (const char byte : bytes) {
      EventBuffer events;
      decoder.feed(static_cast<uint8_t>(byte), events);
      for (uint8_t i = 0; i < events.count; ++i)
        init.on_event(events.events[i], now_ms);
    }
  }

  std::string next(uint32_t now_ms) {
    uint8_t command[32];
    const size_t length = init.next(now_ms, command, sizeof command);
    return std::string(reinterpret_cast<char*>(command), length);
  }

  // Every command the initializer sends from `from_ms` to `to_ms`, polled every millisecond.
  std::string commands(uint32_t from_ms, uint32_t to_ms) {
    std::string all;
    for (uint32_t t = from_ms; t <= to_ms; ++t)
      all += next(t);
    return all;
  }

  SpaceballDecoder decoder;
  Initializer init;
};

TEST_F(SpaceballInit, WaitsForTheSecondBannerLineThenIdentifiesAndInitialises4000) {
  init.start(Family::spaceball, false, true, 0);
  ball_sends("\x11\r@1 Spaceball alive and well after a software reset.\r", 10);
  EXPECT_EQ(commands(10, 500), "") << "nothing before @2";
  ball_sends("@2 Firmware version 2.42 created on 24-Oct-1997\r", 500);
  EXPECT_EQ(next(500), "hm\r");
  ball_sends("HvFirmware version 2.42 created on 24-Oct-1997\r", 520);
  EXPECT_EQ(init.model(), Model::sb4000flx);
  // docs/protocols.md §1.6, recommended 4000 init after the reset step.
  EXPECT_EQ(commands(520, 1000), "\"\rYS\rM\rk\r");
  EXPECT_TRUE(init.initialised());
}

TEST_F(SpaceballInit, OlderBallGetsTheAlphaThreeList) {
  init.start(Family::spaceball, false, true, 0);
  ball_sends(
      "\r@1 Spaceball alive and well after a poweron reset.\r"
      "@2 Firmware version 2.63 created on 02-Jun-1998\r",
      5);
  EXPECT_EQ(next(5), "hm\r");
  ball_sends("Hm3003C\r", 30);
  EXPECT_EQ(commands(30, 600), "CB\rP@r@r\rMSSV\rZ\rhm\rk\r");
}

TEST_F(SpaceballInit, ABallThatNeverAnswersTheQueryIsInitialisedAnyway) {
  init.start(Family::spaceball, false, false, 0);
  EXPECT_EQ(next(0), "hm\r");
  EXPECT_EQ(commands(1, Initializer::kIdentifyWaitMs - 1), "");
  EXPECT_EQ(next(Initializer::kIdentifyWaitMs), "CB\r");
}

TEST_F(SpaceballInit, AResetBannerRestartsTheInitWithoutSendingAReset) {
  init.start(Family::spaceball, false, false, 0);
  next(0);
  ball_sends("Hm2003C\r", 10);
  commands(10, 1000);
  ASSERT_TRUE(init.initialised());
  ball_sends("\r@1 Spaceball alive and well after a watchdog reset.\r", 2000);
  EXPECT_FALSE(init.initialised());
  EXPECT_EQ(init.resets_seen(), 1);
  ball_sends("@2 Firmware version 2.15 created on 01-Jan-1993\r", 2010);
  const std::string again = commands(2010, 4000);
  EXPECT_EQ(again.rfind("hm\rCB\rP@r@r\rMSSV\r", 0), 0u) << again;
  EXPECT_EQ(again.find("@RESET"), std::string::npos) << again;
  EXPECT_EQ(again.find("\r@\r"), std::string::npos) << again;
}

TEST_F(SpaceballInit, FourThousandGetsItsModeAgainAfterFiveSecondsWithoutMotion) {
  init.start(Family::spaceball, false, false, 0);
  next(0);
  ball_sends("HvFirmware version 2.42 created on 24-Oct-1997\r", 10);
  uint32_t streaming_since = 10;
  for (; !init.initialised(); ++streaming_since)
    next(streaming_since);
  --streaming_since;
  EXPECT_EQ(commands(streaming_since + 1, streaming_since + Initializer::kModeRefreshMs - 1), "");
  EXPECT_EQ(next(streaming_since + Initializer::kModeRefreshMs), "M\r");
  // Motion data holds the refresh off.
  ball_sends(std::string("D\x00\x10\x00\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\r", 16), 6000);
  EXPECT_EQ(commands(6001, 6000 + Initializer::kModeRefreshMs - 1), "");
}

TEST(MagellanInit, SendsTheRecommendedListPaced) {
  Initializer init;
  init.start(Family::magellan, false, false, 0);
  std::string all;
  uint32_t last_command_ms = 0;
  for (uint32_t t = 0; t < 1000; ++t) {
    uint8_t command[32];
    const size_t length = init.next(t, command, sizeof command);
    if (length == 0) continue;
    if (!all.empty()) {
      EXPECT_GE(t - last_command_ms, Initializer::kCommandGapMs);
    }
    last_command_ms = t;
    all.append(reinterpret_cast<char*>(command), length);
  }
  EXPECT_EQ(all, "\rvQ\rm3\rc3B\rpAA\rnH\rz\rkQ\r");
  EXPECT_TRUE(init.initialised());
}

TEST(MagellanInit, CompressedAsksForTheCompressedFormat) {
  Initializer init;
  init.start(Family::magellan, true, false, 0);
  std::string all;
  for (uint32_t t = 0; t < 1000; ++t) {
    uint8_t command[32];
    all.append(reinterpret_cast<char*>(command), init.next(t, command, sizeof command));
  }
  EXPECT_NE(all.find("c33\r"), std::string::npos) << all;
}

TEST(Initializer, TooSmallABufferSendsNothingAndLosesNothing) {
  Initializer init;
  init.start(Family::magellan, false, false, 0);
  uint8_t tiny[Initializer::kMaxCommandLength - 1];
  EXPECT_EQ(init.next(0, tiny, sizeof tiny), 0u);
  uint8_t command[32];
  EXPECT_EQ(std::string(reinterpret_cast<char*>(command), init.next(0, command, sizeof command)),
            "\r");
}

}  // namespace
}  // namespace ballmouse
