// Finding the device and keeping it (issue 3, "Detection and upkeep"): detection at power-up, a
// device that powers up later, a device that only presses buttons or stays at rest, and the
// 4000's mode refresh, and a device unplugged while its cap is pushed.
#include <gtest/gtest.h>

#include "protocol/hid_reports.h"
#include "protocol/magellan_commands.h"
#include "protocol/serial_link.h"
#include "protocol/spaceball_commands.h"
#include "protocol/spaceorb_commands.h"
#include "tests/firmware/bridge_test.h"
#include "tests/firmware/harness/reference_reports.h"
#include "tests/firmware/harness/report_checks.h"

namespace ballmouse::sim {
namespace {

// Issue 3: a device that powers up after the bridge is initialised within 3 s of its banner.
constexpr Cycles kInitialisedAfterBanner = milliseconds(3000);
// Issue 3: a device counts as gone only after 3 s without a valid packet; the tests run well
// past that.
constexpr Cycles kQuietStretch = milliseconds(10000);

// What the bridge sends only when it probes a device or starts its init from the top: a reset
// or a probe (docs/protocols.md §8.4), a Magellan rezero (2.7), the SpaceOrb's init query (3.6).
std::vector<std::string> restart_commands(Family family) {
  switch (family) {
    case Family::spaceball:
      return {encoded(spaceball_encode_probe_reset),
              encoded([](std::uint8_t* out, std::size_t capacity) {
                return spaceball_encode_reset(Model::sb4000flx, out, capacity);
              })};
    case Family::magellan:
      return {encoded(magellan_encode_version_query), encoded(magellan_encode_rezero)};
    case Family::spaceorb:
      return {encoded(spaceorb_encode_info_query)};
    case Family::unknown:
      break;
  }
  return {};
}

class PresenceTest : public BridgeWithDeviceTest {
 protected:
  void expect_no_restart(Cycles since) {
    const std::string sent = bridge_.serial().sent_text(since);
    for (const std::string& command : restart_commands(family())) {
      EXPECT_EQ(sent.find(command), std::string::npos)
          << "the bridge sent " << testing::PrintToString(command) << " to a device in use";
    }
    if (family() == Family::spaceorb) {
      EXPECT_TRUE(bridge_.serial().dtr_asserted() && bridge_.serial().rts_asserted())
          << "the SpaceOrb's power (DTR and RTS) was dropped";
    }
  }
};

TEST_P(PresenceTest, DetectsAndInitialisesTheDeviceAtPowerUp) {
  ASSERT_NO_FATAL_FAILURE(start());
  EXPECT_NEAR(bridge_.serial().baud(), 9600, 96) << "9600 baud within the UART's 1 % (UBRR 103)";
  EXPECT_EQ(bridge_.serial().two_stop_bits(), family() == Family::magellan)
      << "Magellan 8N2, the others 8N1 (docs/protocols.md §1.1, §2.1, §3.1)";
}

TEST_P(PresenceTest, ButtonOnlyTrafficKeepsTheDeviceCountedPresent) {
  ASSERT_NO_FATAL_FAILURE(start());
  const Cycles since = bridge_.board().now();
  bridge_.serial().play(
      button_session(GetParam(), 700 * emulator::kMillisecond,
                     static_cast<emulator::Micros>(kQuietStretch / kCyclesPerMicrosecond)));
  bridge_.run_for(kQuietStretch + milliseconds(500));
  const Cycles until = bridge_.board().now();
  expect_no_restart(since);

  const BridgeSettings settings = default_bridge_settings();
  const ExpectedReports expected = expected_reports(
      family(), bridge_.serial().device_output(), bridge_.serial().device_output_times(), settings);
  const ReportStreams streams = split_reports(bridge_.take_reports(), settings.personality);
  const auto problems = check_buttons(expected, streams, since, until);
  EXPECT_TRUE(problems.empty()) << testing::PrintToString(problems);
  EXPECT_GE(streams.buttons.size(), 14u);
  EXPECT_TRUE(streams.translation.empty() && streams.rotation.empty());
}

TEST_P(PresenceTest, ADeviceAtRestIsNeverResetOrSilenced) {
  ASSERT_NO_FATAL_FAILURE(start());
  const Cycles since = bridge_.board().now();
  bridge_.run_for(kQuietStretch);
  expect_no_restart(since);
  EXPECT_TRUE(bridge_.take_reports().empty());

  // Still there: the next button press comes through at once.
  expect_button_press_reported();
}

// docs/protocols.md §8.5: polled once a second after 1 s of silence (a 4000 also gets its mode
// refresh every 5 s, whose answer counts as a packet), a SpaceOrb never.
TEST_P(PresenceTest, ADeviceAtRestIsPolledOnceASecondUnlessItSaysItIsThereByItself) {
  ASSERT_NO_FATAL_FAILURE(start());
  bridge_.run_for(milliseconds(2000));
  const Cycles since = bridge_.board().now();
  bridge_.run_for(kQuietStretch);
  const std::string sent = bridge_.serial().sent_text(since);
  std::string poll;
  switch (family()) {
    case Family::spaceball:
      poll = encoded(spaceball_encode_request_buttons);
      break;
    case Family::magellan:
      poll = encoded(magellan_encode_mode_query);
      break;
    case Family::spaceorb:
    case Family::unknown:
      EXPECT_EQ(sent, "") << "a SpaceOrb says it is there by its own K";
      return;
  }
  std::size_t polls = 0;
  for (auto at = sent.find(poll); at != std::string::npos; at = sent.find(poll, at + 1))
    ++polls;
  EXPECT_GE(polls, 7u) << testing::PrintToString(sent);
  EXPECT_LE(polls, 10u) << testing::PrintToString(sent);
}

INSTANTIATE_TEST_SUITE_P(EveryModel, PresenceTest, testing::ValuesIn(kAllModels), model_test_name);

// Devices that announce themselves when they power up (docs/protocols.md §1.5, §3.3).
using LateDeviceTest = PresenceTest;

TEST_P(LateDeviceTest, IsInitialisedWithinThreeSecondsOfItsBanner) {
  bridge_.serial().power_off();
  ASSERT_NO_FATAL_FAILURE(enumerate());
  bridge_.run_for(milliseconds(6000));
  const std::size_t bytes_before = bridge_.serial().device_output().size();
  // The cap is held from the start: motion reports show the device initialised.
  emulator::PhysicalState held;
  held.raw = {
      family() == Family::spaceball ? std::int16_t{3000} : std::int16_t{200}, 0, 0, 0, 0, 0};
  bridge_.serial().set_state(held);
  bridge_.serial().power_on();
  ASSERT_TRUE(bridge_.board().run_until(
      [&] { return bridge_.serial().device_output().size() > bytes_before; },
      bridge_.board().now() + milliseconds(3000)))
      << "the device sent no banner";
  const Cycles banner = bridge_.serial().device_output_times()[bytes_before];
  const bool moving = bridge_.board().run_until(
      [&] {
        for (const InputReport& report : bridge_.usb().reports()) {
          if (report.bytes[0] == kTranslationReportId && report.bytes.size() == 7 &&
              (report.bytes[1] | report.bytes[2]) != 0) {
            return true;
          }
        }
        return false;
      },
      banner + kInitialisedAfterBanner);
  EXPECT_TRUE(moving) << "no motion report within 3 s of the banner at " << at_ms(banner);
}

INSTANTIATE_TEST_SUITE_P(BannerModels, LateDeviceTest,
                         testing::Values("4000flx", "3003", "2003", "spaceorb"), model_test_name);

// A Magellan sends nothing unasked: the bridge finds it at its next probe round, 1 s doubling
// to 16 s apart (protocol/prober.h), plus the round itself.
using LateMagellanTest = PresenceTest;

TEST_P(LateMagellanTest, IsFoundByTheNextProbeRound) {
  bridge_.serial().power_off();
  ASSERT_NO_FATAL_FAILURE(enumerate());
  bridge_.run_for(milliseconds(6000));
  bridge_.serial().power_on();
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + milliseconds(24000)));
}

INSTANTIATE_TEST_SUITE_P(MagellanModels, LateMagellanTest,
                         testing::Values("magellan", "magellan-turbo", "spaceball5000"),
                         model_test_name);

// docs/protocols.md §8.5: a device unplugged while its cap is pushed is zeroed three of its data
// periods after its last packet, and still counted gone 3 s after it. The periods are those the
// project's init sets (docs/protocols.md §1.6 `P@r@r`, §2.7 `pAA`, §3.6 `P` for 33 ms); a 4000
// keeps its 1.5 s MaxPulse, so only the presence rule zeroes it.
Cycles data_period(Family family) {
  switch (family) {
    case Family::spaceball:
      return milliseconds(50);
    case Family::magellan:
      return milliseconds(40);
    default:
      return milliseconds(33);
  }
}

using SilentWhileMovingTest = PresenceTest;

TEST_P(SilentWhileMovingTest, IsZeroedAfterThreeDataPeriodsAndGoneAfterThreeSeconds) {
  ASSERT_NO_FATAL_FAILURE(start());
  emulator::PhysicalState held;
  held.raw = {
      family() == Family::spaceball ? std::int16_t{3000} : std::int16_t{200}, 0, 0, 0, 0, 0};
  bridge_.serial().set_state(held);
  bridge_.run_for(milliseconds(1000));
  const Cycles unplugged = bridge_.board().now();
  bridge_.serial().unplug();
  bridge_.run_for(milliseconds(4500));
  // The end of the last whole packet: the unplug may cut one short.
  const ExpectedReports sent_packets =
      expected_reports(family(), bridge_.serial().device_output(),
                       bridge_.serial().device_output_times(), default_bridge_settings());
  ASSERT_FALSE(sent_packets.motion.empty());
  const Cycles last_packet = sent_packets.motion.back().at;

  Cycles zeroed_at = 0;
  bool moved = false;
  for (const InputReport& report : bridge_.usb().reports()) {
    if (report.bytes[0] != kTranslationReportId) continue;
    std::int16_t axes[kAxisCount] = {};
    ASSERT_TRUE(decode_axis_report(report.bytes.data(), report.bytes.size(), axes));
    const bool zero = axes[0] == 0 && axes[1] == 0 && axes[2] == 0;
    if (!zero && report.readable_at < unplugged) moved = true;
    EXPECT_FALSE(moved && zero && report.readable_at < last_packet)
        << "zeroed at " << at_ms(report.readable_at) << " while the device was still sending";
    EXPECT_FALSE(zeroed_at != 0 && !zero) << "motion after the zero at " << at_ms(zeroed_at);
    if (zero && moved && report.readable_at > last_packet && zeroed_at == 0) {
      zeroed_at = report.readable_at;
    }
  }
  ASSERT_TRUE(moved) << "no motion while the cap was held";
  ASSERT_NE(zeroed_at, 0u) << "never zeroed after the unplug";
  const Cycles expected = last_packet + 3 * data_period(family());
  // The bridge counts on its 1 ms clock from the byte's next whole millisecond.
  EXPECT_GE(zeroed_at + milliseconds(1), expected) << "zeroed at " << at_ms(zeroed_at);
  EXPECT_LE(zeroed_at, expected + milliseconds(3)) << "zeroed at " << at_ms(zeroed_at);

  // Gone 3 s after the last byte; each probe round opens with the Spaceball's settle and reset
  // (docs/protocols.md §8.4).
  const std::string probe = encoded(spaceball_encode_probe_reset);
  const auto& sent = bridge_.serial().sent_by_bridge();
  Cycles probed_at = 0;
  for (std::size_t i = 0; i + probe.size() <= sent.size() && probed_at == 0; ++i) {
    bool match = sent[i].at > unplugged;
    for (std::size_t j = 0; j < probe.size() && match; ++j)
      match = sent[i + j].byte == static_cast<std::uint8_t>(probe[j]);
    if (match) probed_at = sent[i].at;
  }
  const Cycles probe_due =
      last_packet + milliseconds(SerialLink::kGoneAfterMs) + milliseconds(kSpaceballSettleMs);
  ASSERT_NE(probed_at, 0u) << "never probed again after the unplug";
  EXPECT_GE(probed_at + milliseconds(1), probe_due) << "probed at " << at_ms(probed_at);
  EXPECT_LE(probed_at, probe_due + milliseconds(10)) << "probed at " << at_ms(probed_at);
}

INSTANTIATE_TEST_SUITE_P(StreamingModels, SilentWhileMovingTest,
                         testing::Values("2003", "3003", "magellan", "spaceball5000", "spaceorb"),
                         model_test_name);

// docs/protocols.md §1.6 ([ARP]): a 4000 that reset by itself streams again only after `M`,
// so the bridge sends it again after 5 s without motion data.
using ModeRefreshTest = PresenceTest;

TEST_P(ModeRefreshTest, The4000GetsItsModeCommandAgainAfterFiveSecondsWithoutMotion) {
  ASSERT_NO_FATAL_FAILURE(start());
  const ExpectedReports before =
      expected_reports(family(), bridge_.serial().device_output(),
                       bridge_.serial().device_output_times(), default_bridge_settings());
  ASSERT_FALSE(before.motion.empty()) << "the 4000 sends a null D after M";
  const Cycles last_motion = before.motion.back().at;
  bridge_.run_for(milliseconds(7000));

  const std::string mode = encoded([](std::uint8_t* out, std::size_t capacity) {
    return spaceball_encode_ball_mode(Model::sb4000flx, true, out, capacity);
  });
  const auto& sent = bridge_.serial().sent_by_bridge();
  Cycles sent_at = 0;
  for (std::size_t i = 0; i + mode.size() <= sent.size() && sent_at == 0; ++i) {
    bool match = sent[i].at > last_motion;
    for (std::size_t j = 0; j < mode.size() && match; ++j)
      match = sent[i + j].byte == mode[j];
    if (match) sent_at = sent[i].at;
  }
  ASSERT_NE(sent_at, 0u) << "no `M` after the last motion packet at " << at_ms(last_motion);
  // The bridge counts on its 1 ms clock, so the 5 s may end up to one tick early.
  EXPECT_GE(sent_at + milliseconds(1), last_motion + milliseconds(5000));
  EXPECT_LE(sent_at, last_motion + milliseconds(5200)) << "`M` at " << at_ms(sent_at);
}

INSTANTIATE_TEST_SUITE_P(Spaceball4000, ModeRefreshTest, testing::Values("4000flx"),
                         model_test_name);

}  // namespace
}  // namespace ballmouse::sim
