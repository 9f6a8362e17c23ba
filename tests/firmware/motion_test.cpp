// Motion and buttons end to end, for every emulated model: what the device sends goes through
// the real firmware and comes out of the interrupt IN endpoint as the protocol decoder and
// protocol/bridge_mapping.h say it must (docs/bridge.md §4.2, §5, §4.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "protocol/bridge_mapping.h"
#include "tests/firmware/bridge_test.h"
#include "tests/firmware/harness/reference_reports.h"
#include "tests/firmware/harness/report_checks.h"

namespace ballmouse::sim {
namespace {

class MotionTest : public BridgeWithDeviceTest {
 protected:
  // Plays the session and checks every report read meanwhile against the reference.
  void play_and_check(const BridgeSettings& settings) {
    const auto session = motion_session(GetParam());
    const Cycles start = bridge_.board().now();
    bridge_.serial().play(session);
    bridge_.run_for(static_cast<Cycles>(session_length(session)) * kCyclesPerMicrosecond);
    const Cycles end = bridge_.board().now();
    const std::vector<InputReport> reports = bridge_.take_reports();

    const ExpectedReports expected =
        expected_reports(family(), bridge_.serial().device_output(),
                         bridge_.serial().device_output_times(), settings);
    const ReportStreams streams = split_reports(reports, settings.personality);
    EXPECT_TRUE(streams.problems.empty()) << testing::PrintToString(streams.problems);
    const auto motion = check_motion(expected, streams, start, end);
    EXPECT_TRUE(motion.empty()) << testing::PrintToString(motion);
    const auto buttons = check_buttons(expected, streams, start, end);
    EXPECT_TRUE(buttons.empty()) << testing::PrintToString(buttons);
    const auto rests = check_zero_rounds(expected, streams, start, end);
    EXPECT_TRUE(rests.empty()) << testing::PrintToString(rests);
    // The session moves every axis and presses three buttons: a run that reports nothing
    // would pass the checks above.
    EXPECT_GE(std::count_if(expected.motion.begin(), expected.motion.end(),
                            [&](const ExpectedMotion& m) { return m.at >= start; }),
              6);
    EXPECT_GE(streams.translation.size(), 6u);
    EXPECT_GE(streams.rotation.size(), 6u);
    EXPECT_GE(streams.buttons.size(), 6u);
  }
};

TEST_P(MotionTest, ReportsMatchTheDecoderThroughTheBridgeMapping) {
  ASSERT_NO_FATAL_FAILURE(start());
  play_and_check(default_bridge_settings());
}

TEST_P(MotionTest, WithoutKeepAliveEveryValueIsExact) {
  ASSERT_NO_FATAL_FAILURE(start());
  BridgeSettings settings = default_bridge_settings();
  settings.keep_alive = false;
  ASSERT_TRUE(bridge_.write_settings(settings).ok());
  ASSERT_NO_FATAL_FAILURE(play_and_check(settings));

  // With the keep-alive off, a held cap repeats exactly the same values.
  emulator::PhysicalState held;
  held.raw = {300, 0, 0, 0, 0, 0};
  bridge_.serial().set_state(held);
  bridge_.run_for(milliseconds(300));
  const ReportStreams streams = split_reports(bridge_.take_reports(), settings.personality);
  ASSERT_GE(streams.translation.size(), 3u);
  for (std::size_t i = 1; i < streams.translation.size(); ++i) {
    EXPECT_EQ(streams.translation[i].values, streams.translation[0].values) << i;
  }
}

// docs/bridge.md §5: while the cap is held off-centre, reports 1 and 2
// alternate at the report period, every other repeat jiggled by one count on the non-zero
// axes only.
TEST_P(MotionTest, HeldCapRepeatsAtTheReportPeriodWithTheKeepAlive) {
  ASSERT_NO_FATAL_FAILURE(start());
  emulator::PhysicalState held;
  held.raw = {0, 0, 0, 0, 0, 0};
  held.raw[0] = family() == Family::spaceball ? 4000 : 200;
  held.raw[4] = family() == Family::spaceball ? -800 : -200;
  bridge_.serial().set_state(held);
  bridge_.run_for(milliseconds(200));
  bridge_.take_reports();
  constexpr Cycles kWindow = milliseconds(1000);
  bridge_.run_for(kWindow);
  const std::vector<InputReport> reports = bridge_.take_reports();
  const BridgeSettings settings = default_bridge_settings();
  const Cycles period = milliseconds(settings.report_period_ms);

  std::vector<const InputReport*> axis_reports;
  for (const InputReport& report : reports) {
    if (report.bytes[0] == kTranslationReportId || report.bytes[0] == kRotationReportId) {
      axis_reports.push_back(&report);
    }
  }
  // 125 a second at 8 ms; a device packet in the window may add a report out of turn. A
  // repeat may wait for the bank (one host poll) and for the byte on the line to end, so that
  // the report a packet makes due finds the bank free (docs/bridge.md §5).
  const auto expected_count = static_cast<std::ptrdiff_t>(kWindow / period);
  EXPECT_NEAR(static_cast<double>(axis_reports.size()), static_cast<double>(expected_count),
              expected_count * 0.1);
  const Cycles longest_gap = period + UsbHost::kFrame + bridge_.serial().frame_cycles();
  int long_gaps = 0;
  Cycles worst = 0;
  for (std::size_t i = 1; i < axis_reports.size(); ++i) {
    const Cycles gap = axis_reports[i]->readable_at - axis_reports[i - 1]->readable_at;
    worst = std::max(worst, gap);
    if (gap > longest_gap) ++long_gaps;
  }
  EXPECT_EQ(long_gaps, 0) << long_gaps << " gaps between axis reports longer than "
                          << at_ms(longest_gap) << ", the longest " << at_ms(worst);

  const ReportStreams streams = split_reports(reports, settings.personality);
  ASSERT_GE(streams.translation.size(), 4u);
  std::set<std::int16_t> x_values;
  for (const AxisReport& report : streams.translation) {
    x_values.insert(report.values[0]);
    EXPECT_EQ(report.values[1], 0) << "an axis at rest must stay exactly 0";
  }
  EXPECT_EQ(x_values.size(), 2u) << "the keep-alive alternates two values one count apart";
  if (x_values.size() == 2) {
    EXPECT_EQ(*x_values.rbegin() - *x_values.begin(), 1);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryModel, MotionTest, testing::ValuesIn(kAllModels), model_test_name);

}  // namespace
}  // namespace ballmouse::sim
