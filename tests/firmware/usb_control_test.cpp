// The USB requests beyond enumeration (issue 3, "USB device stack"): the LED output report,
// GET_REPORT of the input state, CLEAR_FEATURE(ENDPOINT_HALT), and bus resets in the middle of
// a control transfer and with a report waiting in the IN bank.
#include <gtest/gtest.h>

#include "protocol/hid_descriptor.h"
#include "protocol/magellan_commands.h"
#include "protocol/spaceball_commands.h"
#include "tests/firmware/bridge_test.h"
#include "tests/firmware/harness/report_checks.h"

namespace ballmouse::sim {
namespace {

constexpr std::uint8_t kInEndpoint = 0x81;

// USB 2.0 9.4.5, 9.4.9: the endpoint's halt feature (selector 0).
constexpr SetupPacket set_endpoint_halt(std::uint8_t endpoint) {
  return {kStandardEndpoint, 3, 0, endpoint, 0};
}
constexpr SetupPacket get_endpoint_status(std::uint8_t endpoint) {
  return {kDeviceToHost | kStandardEndpoint, 0, 0, endpoint, 2};
}

class UsbControlTest : public BridgeWithDeviceTest {
 protected:
  emulator::PhysicalState held_state() const {
    emulator::PhysicalState held;
    held.raw = {
        family() == Family::spaceball ? std::int16_t{3000} : std::int16_t{200}, 0, 0, 0, 0, 0};
    return held;
  }
};

// docs/bridge.md §4.4: the LED report lights a Magellan's LEDs and beeps a
// Spaceball; a SpaceOrb has neither.
TEST_P(UsbControlTest, TheLedReportReachesTheDevice) {
  ASSERT_NO_FATAL_FAILURE(start());
  const Cycles since = bridge_.board().now();
  const ControlResult on = bridge_.set_led(true);
  ASSERT_TRUE(on.ok()) << outcome_name(on.outcome);
  bridge_.run_for(milliseconds(100));
  const ControlResult read = bridge_.get_report(ReportType::output, kLedReportId, kLedReportLength);
  ASSERT_TRUE(read.ok()) << outcome_name(read.outcome);
  bool led = false;
  ASSERT_TRUE(decode_led_report(read.data.data(), read.data.size(), &led));
  EXPECT_TRUE(led);

  std::string expected;
  if (family() == Family::magellan) {
    expected = encoded([](std::uint8_t* out, std::size_t capacity) {
      return magellan_encode_leds(0x07, out, capacity);
    });
  } else if (GetParam() == "4000flx") {
    expected = encoded(spaceball_encode_single_beep);
  } else if (family() == Family::spaceball) {
    expected = encoded([](std::uint8_t* out, std::size_t capacity) {
      return spaceball_encode_beep("cC", out, capacity);
    });
  }
  const std::string sent = bridge_.serial().sent_text(since);
  if (expected.empty()) {
    EXPECT_TRUE(sent.empty()) << "the bridge sent " << testing::PrintToString(sent)
                              << " to a SpaceOrb";
  } else {
    EXPECT_NE(sent.find(expected), std::string::npos)
        << "expected " << testing::PrintToString(expected) << ", sent "
        << testing::PrintToString(sent);
  }
}

TEST_P(UsbControlTest, GetReportGivesTheCurrentStateExactly) {
  ASSERT_NO_FATAL_FAILURE(start());
  bridge_.serial().set_state(held_state());
  bridge_.run_for(milliseconds(300));
  const std::vector<InputReport> reports = bridge_.take_reports();
  const ReportStreams streams = split_reports(reports, default_bridge_settings().personality);
  ASSERT_FALSE(streams.translation.empty());
  const ControlResult read =
      bridge_.get_report(ReportType::input, kTranslationReportId, kAxisReportLength);
  ASSERT_TRUE(read.ok()) << outcome_name(read.outcome);
  std::int16_t axes[kAxisCount] = {};
  ASSERT_TRUE(decode_axis_report(read.data.data(), read.data.size(), axes));
  // The first report after a change is exact; GET_REPORT has no keep-alive.
  EXPECT_EQ(axes[kHidX], streams.translation.front().values[0]);
  EXPECT_NE(axes[kHidX], 0);
}

TEST_P(UsbControlTest, AHaltedEndpointStallsUntilClearFeature) {
  ASSERT_NO_FATAL_FAILURE(start());
  UsbHost& usb = bridge_.usb();
  ASSERT_TRUE(usb.control_write(set_endpoint_halt(kInEndpoint)).ok());
  ControlResult status = usb.control_read(get_endpoint_status(kInEndpoint));
  ASSERT_TRUE(status.ok());
  EXPECT_EQ(status.data, (std::vector<std::uint8_t>{1, 0}));
  const int stalls = usb.stalls_seen();
  bridge_.run_for(milliseconds(20));
  EXPECT_GT(usb.stalls_seen(), stalls) << "the halted endpoint did not STALL the host's polls";

  ASSERT_TRUE(usb.control_write(clear_endpoint_halt(kInEndpoint)).ok());
  status = usb.control_read(get_endpoint_status(kInEndpoint));
  ASSERT_TRUE(status.ok());
  EXPECT_EQ(status.data, (std::vector<std::uint8_t>{0, 0}));
  const int stalls_after = usb.stalls_seen();
  bridge_.take_reports();
  bridge_.serial().set_state(held_state());
  bridge_.run_for(milliseconds(300));
  EXPECT_EQ(usb.stalls_seen(), stalls_after);
  EXPECT_FALSE(
      split_reports(bridge_.take_reports(), Personality::spacemouse_pro).translation.empty())
      << "no reports after CLEAR_FEATURE(ENDPOINT_HALT)";
}

TEST_P(UsbControlTest, ABusResetInTheMiddleOfAControlTransferIsSurvived) {
  ASSERT_NO_FATAL_FAILURE(start());
  std::size_t length = 0;
  hid_report_descriptor(Personality::spacemouse_pro, &length);
  const ControlResult partial = bridge_.usb().control_read_abandoned(
      get_report_descriptor(kBridgeInterface, static_cast<std::uint16_t>(length)), 1);
  ASSERT_TRUE(partial.ok()) << outcome_name(partial.outcome);
  ASSERT_LT(partial.data.size(), length) << "the transfer should still have been going";
  // Linux resets a device whose transfer timed out, then enumerates it again.
  ASSERT_NO_FATAL_FAILURE(enumerate());
  emulator::PhysicalState pressed;
  pressed.buttons = 1;
  bridge_.serial().set_state(pressed);
  bridge_.run_for(milliseconds(100));
  EXPECT_EQ(split_reports(bridge_.take_reports(), Personality::spacemouse_pro).buttons.size(), 1u);
}

// docs/bridge.md §5: after SET_CONFIGURATION the host gets the current state again.
TEST_P(UsbControlTest, ABusResetWithAReportInTheBankLosesNoState) {
  ASSERT_NO_FATAL_FAILURE(start());
  bridge_.usb().stop_polling();
  bridge_.serial().set_state(held_state());
  bridge_.run_for(milliseconds(300));
  ASSERT_NO_FATAL_FAILURE(enumerate());
  bridge_.run_for(milliseconds(100));
  const ReportStreams streams =
      split_reports(bridge_.take_reports(), default_bridge_settings().personality);
  ASSERT_FALSE(streams.translation.empty()) << "the held cap was not reported after the reset";
  EXPECT_NE(streams.translation.back().values[0], 0);
}

INSTANTIATE_TEST_SUITE_P(EveryModel, UsbControlTest, testing::ValuesIn(kAllModels),
                         model_test_name);

}  // namespace
}  // namespace ballmouse::sim
