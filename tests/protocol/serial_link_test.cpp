// The link cycle in simulated time, byte for byte: a device taken by its own packets, the
// presence rule of docs/protocols.md §8.5 for each family, a device silent while moving zeroed
// after three data periods, a Magellan that left its mode, and a port with nothing on it.
#include "protocol/serial_link.h"

#include "protocol/magellan_wire.h"
#include "protocol/spaceball_wire.h"
#include "protocol/spaceorb_wire.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace ballmouse {
namespace {

using Kind = LinkStep::Kind;

struct Record {
  uint32_t at;
  Kind kind;
  std::string bytes;  // send

  bool operator==(const Record& other) const {
    return at == other.at && kind == other.kind && bytes == other.bytes;
  }
};

void PrintTo(const Record& record, std::ostream* out) {
  *out << "{" << record.at << " ms, kind " << static_cast<int>(record.kind) << ", "
       << testing::PrintToString(record.bytes) << "}";
}

// A SpaceOrb K packet (docs/protocols.md §3.3): header, period, buttons, reserved, check.
std::string spaceorb_k_packet() {
  const uint8_t period = 100;
  const uint8_t check = static_cast<uint8_t>(('K' ^ period) & 0x7F);
  return std::string{'K', static_cast<char>(0x80 | period), static_cast<char>(0x80),
                     static_cast<char>(0x80), static_cast<char>(0x80 | check)};
}

// One motion packet of each family carrying `tx` on the first wire axis, the rest zero.
std::string spaceball_motion_packet(int16_t tx) {
  uint8_t payload[kSpaceballMotionLength - 1] = {};  // period, then six int16 (1.4)
  spaceball_write_uint16(50 * 16, payload);
  spaceball_write_uint16(static_cast<uint16_t>(tx), payload + 2);
  uint8_t out[2 * sizeof payload + 2];
  const size_t length = spaceball_encode_packet('D', payload, sizeof payload,
                                                SpaceballCommMode::binary, out, sizeof out);
  return std::string(reinterpret_cast<const char*>(out), length);
}

std::string magellan_motion_packet(int16_t tx) {
  const int16_t values[kAxisCount] = {tx, 0, 0, 0, 0, 0};
  uint8_t out[32];
  const size_t length = magellan_encode_standard_motion(values, out, sizeof out);
  return std::string(reinterpret_cast<const char*>(out), length);
}

std::string spaceorb_motion_packet(int16_t tx) {
  const int16_t values[kAxisCount] = {tx, 0, 0, 0, 0, 0};
  uint8_t packet[kSpaceOrbBallPacketLength] = {kSpaceOrbBallHeader, spaceorb_data_byte(0)};
  spaceorb_pack_ball(values, packet + 2);
  packet[kSpaceOrbBallPacketLength - 1] =
      spaceorb_data_byte(spaceorb_check_byte(packet, kSpaceOrbBallPacketLength - 1));
  return std::string(reinterpret_cast<const char*>(packet), sizeof packet);
}

// A link stepped every millisecond; `answer` plays the device: what it sends back, the next
// millisecond, for each command it receives.
struct Bench {
  SerialLink link;
  uint32_t now = 0;
  std::vector<Record> steps;
  uint32_t ready_at = 0;
  std::function<std::string(const std::string&)> answer = [](const std::string&) {
    return std::string();
  };
  std::string pending;

  Bench() { link.start(false, 0); }

  void receive(const std::string& bytes) {
    for (const char byte : bytes) {
      EventBuffer events;
      link.on_byte(static_cast<uint8_t>(byte), now, events);
      link.note_events(events, now);
    }
  }

  void run_until(uint32_t end) {
    for (; now <= end; ++now) {
      receive(pending);
      pending.clear();
      LinkStep step;
      while (link.next(now, true, step) != Kind::wait) {
        const std::string bytes =
            step.kind == Kind::send
                ? std::string(reinterpret_cast<const char*>(step.bytes), step.length)
                : std::string();
        steps.push_back({now, step.kind, bytes});
        if (step.kind == Kind::send) pending += answer(bytes);
      }
      if (ready_at == 0 && link.state() == SerialLink::State::ready) ready_at = now;
    }
  }

  // What came after the init was done.
  std::vector<Record> after_init() const {
    std::vector<Record> after;
    for (const Record& record : steps) {
      if (record.at > ready_at) after.push_back(record);
    }
    return after;
  }
};

TEST(SerialLink, DeviceAlreadyStreamingIsTakenByItsOwnPacketWithItsLineSettings) {
  Bench bench;
  bench.receive("k000\r");  // a Magellan key packet (docs/protocols.md §2.5)
  EXPECT_EQ(bench.link.family(), Family::magellan);
  bench.run_until(0);
  ASSERT_GE(bench.steps.size(), 3u);
  EXPECT_EQ(bench.steps[0].kind, Kind::set_line);
  EXPECT_EQ(bench.link.state(), SerialLink::State::initialising);
  EXPECT_EQ(bench.steps[1].kind, Kind::found);
  EXPECT_EQ(bench.steps[2], (Record{0, Kind::send, "\r"})) << "the Magellan init's first command";
}

TEST(SerialLink, QuietMagellanIsAskedItsModeAfterOneSecondEverySecondAndGoneAtThree) {
  Bench bench;
  bench.receive("k000\r");
  bench.run_until(4000);
  ASSERT_EQ(bench.ready_at, 240u) << "eight init commands 30 ms apart";
  EXPECT_EQ(bench.after_init(), (std::vector<Record>{{1000, Kind::send, "mQ\r"},
                                                     {2000, Kind::send, "mQ\r"},
                                                     {3000, Kind::gone, ""},
                                                     {3000, Kind::set_line, ""},
                                                     {4000, Kind::send, "\r@RESET\r"}}))
      << "probing again from the top (docs/protocols.md §8.4)";
  EXPECT_EQ(bench.link.state(), SerialLink::State::searching);
}

TEST(SerialLink, MagellanThatAnswersItsPollsStaysAndIsAskedOnceASecond) {
  Bench bench;
  bench.answer = [](const std::string& sent) { return sent == "mQ\r" ? "m3\r" : ""; };
  bench.receive("k000\r");
  bench.run_until(10000);
  std::vector<Record> expected;
  for (uint32_t at = 1000; at <= 10000; at += 1001)
    expected.push_back({at, Kind::send, "mQ\r"});
  EXPECT_EQ(bench.after_init(), expected) << "each answer 1 ms later restarts the second";
}

TEST(SerialLink, MagellanThatLeftItsModeIsInitialisedAgain) {
  Bench bench;
  bench.answer = [](const std::string& sent) { return sent == "mQ\r" ? "m0\r" : ""; };
  bench.receive("k000\r");
  bench.run_until(1001);
  const std::vector<Record> after = bench.after_init();
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[0], (Record{1000, Kind::send, "mQ\r"}));
  EXPECT_EQ(after[1], (Record{1001, Kind::reinitialised, ""}));
  EXPECT_EQ(after[2], (Record{1001, Kind::send, "\r"})) << "the init from the top";
  EXPECT_EQ(bench.link.state(), SerialLink::State::initialising);
}

TEST(SerialLink, QuietSpaceballIsAskedForItsButtonsAndGoneAtThree) {
  Bench bench;
  bench.receive("K@@\r");  // a ball's key packet (docs/protocols.md §1.7)
  EXPECT_EQ(bench.link.family(), Family::spaceball);
  bench.run_until(5000);
  ASSERT_NE(bench.ready_at, 0u);
  EXPECT_EQ(bench.after_init(), (std::vector<Record>{{1000, Kind::send, "k\r"},
                                                     {2000, Kind::send, "k\r"},
                                                     {3000, Kind::gone, ""},
                                                     {3000, Kind::set_line, ""},
                                                     {4000, Kind::send, "\r@RESET\r"}}))
      << "probing again from the top (docs/protocols.md §8.4)";
}

TEST(SerialLink, SpaceOrbIsNeverAskedAndCountsPresentByItsKEverySecond) {
  Bench bench;
  bench.receive(spaceorb_k_packet());
  EXPECT_EQ(bench.link.family(), Family::spaceorb);
  for (uint32_t second = 1; second <= 10; ++second) {
    bench.run_until(second * 1000 - 1);
    bench.receive(spaceorb_k_packet());  // at second * 1000
  }
  bench.run_until(13500);
  EXPECT_EQ(bench.after_init(),
            (std::vector<Record>{{13000, Kind::gone, ""}, {13000, Kind::set_line, ""}}))
      << "gone 3 s after the last K at 10000 ms, nothing sent before";
}

// A device pushed for a second, one motion packet each data period, then silent: the link says
// stopped three periods after the last packet, and gone 3 s after it.
struct SilentWhileMoving {
  std::string signature;  // what makes the link take the family
  std::function<std::string(int16_t)> motion;
  uint32_t period_ms;
};

void expect_stopped_after_three_periods(const SilentWhileMoving& device) {
  Bench bench;
  bench.receive(device.signature);
  bench.run_until(999);
  uint32_t last = 0;
  for (uint32_t at = 1000; at <= 2000; at += device.period_ms) {
    bench.run_until(at - 1);
    bench.receive(device.motion(300));
    EXPECT_TRUE(bench.link.moving());
    last = at;
  }
  const size_t before = bench.steps.size();
  bench.run_until(last + 3000);
  std::vector<Record> after(bench.steps.begin() + static_cast<std::ptrdiff_t>(before),
                            bench.steps.end());
  ASSERT_GE(after.size(), 2u);
  EXPECT_EQ(after[0], (Record{last + 3 * device.period_ms, Kind::stopped, ""}));
  EXPECT_FALSE(bench.link.moving());
  for (size_t i = 1; i < after.size(); ++i) {
    EXPECT_NE(after[i].kind, Kind::stopped) << "stopped once only";
  }
  EXPECT_EQ(after.back().at, last + SerialLink::kGoneAfterMs) << "the presence rule still holds";
  EXPECT_NE(std::find_if(after.begin(), after.end(),
                         [](const Record& record) { return record.kind == Kind::gone; }),
            after.end());
}

TEST(SerialLink, SpaceballSilentWhileMovingIsStoppedAfterThreeFiftyMsPeriods) {
  expect_stopped_after_three_periods({"K@@\r", spaceball_motion_packet, 50});
}

TEST(SerialLink, MagellanSilentWhileMovingIsStoppedAfterThreeFortyMsPeriods) {
  expect_stopped_after_three_periods({"k000\r", magellan_motion_packet, 40});
}

TEST(SerialLink, SpaceOrbSilentWhileMovingIsStoppedAfterThreeThirtyThreeMsPeriods) {
  expect_stopped_after_three_periods({spaceorb_k_packet(), spaceorb_motion_packet, 33});
}

TEST(SerialLink, Spaceball4000KeepsItsMotionUntilGoneAsItsInitLeavesMaxPulseAt1500Ms) {
  Bench bench;
  bench.receive(".@A\r");  // a 4000's button packet names the model (docs/protocols.md §1.8)
  bench.run_until(999);
  bench.receive(spaceball_motion_packet(300));
  bench.run_until(4000);
  std::vector<Kind> kinds;
  for (const Record& record : bench.after_init())
    kinds.push_back(record.kind);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), Kind::stopped), 0);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), Kind::gone), 1);
}

TEST(SerialLink, DeviceThatCameToRestIsNotStoppedAgain) {
  Bench bench;
  bench.receive("k000\r");
  bench.run_until(999);
  bench.receive(magellan_motion_packet(300));
  bench.run_until(1039);
  bench.receive(magellan_motion_packet(0));  // the one zero packet at rest (2.4)
  bench.run_until(2500);
  for (const Record& record : bench.steps)
    EXPECT_NE(record.kind, Kind::stopped);
}

TEST(SerialLink, NothingOnTheLineEndsTheRoundAndTheNextStartsAfterTheBackOff) {
  Bench bench;
  bench.run_until(8000);
  std::vector<Record> ends;
  for (const Record& record : bench.steps) {
    if (record.kind == Kind::not_found || record.at > 5600) ends.push_back(record);
  }
  ASSERT_GE(ends.size(), 2u);
  const uint32_t round =
      kSpaceballSettleMs + kSpaceballReplyMs + kMagellanReplyMs + kSpaceOrbListenMs;
  EXPECT_EQ(ends[0], (Record{round, Kind::not_found, ""}));
  EXPECT_EQ(ends[1].at, round + Prober::retry_delay_ms(0));
  EXPECT_EQ(ends[1].kind, Kind::set_line);
}

}  // namespace
}  // namespace ballmouse
