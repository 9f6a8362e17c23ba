// Nothing on the serial side hangs the bridge or its USB side (issue 3, "Robustness"): garbage,
// a minute of it, line noise, a break, a pulled cable, a device switched off, a device swapped for
// another, and a storm of USB bus resets. The
// watchdog must not fire (checked after every test), USB stays enumerated and answers, and the
// bridge finds its device again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "tests/firmware/bridge_test.h"
#include "tests/firmware/harness/reference_reports.h"
#include "tests/firmware/harness/report_checks.h"

namespace ballmouse::sim {
namespace {

// Issue 3: a device counts as gone after 3 s without a valid packet; then the state drops to
// zero. The zero rounds take three report periods more.
constexpr Cycles kGoneWithin = milliseconds(3500);
// A device found again after it came back: the prober's back-off (at most 16 s) and a round.
constexpr Cycles kFoundAgainWithin = milliseconds(25000);
// tests/firmware/stack_test.cpp: what firmware/CMakeLists.txt keeps free of static RAM.
constexpr std::size_t kStackBudget = 512;

// Control transfers keep being answered while `stretch` of simulated time passes.
void expect_usb_answers_throughout(SimulatedBridge& bridge, Cycles stretch) {
  const Cycles end = bridge.board().now() + stretch;
  int failures = 0;
  while (bridge.board().now() < end) {
    if (!bridge.usb().control_read(get_status()).ok()) ++failures;
    bridge.run_for(milliseconds(100));
  }
  EXPECT_EQ(failures, 0) << "GET_STATUS went unanswered " << failures << " times";
  EXPECT_TRUE(bridge.usb().attached());
  EXPECT_EQ(bridge.usb().detach_count(), 0);
}

// The last translation and rotation the host saw.
bool host_state_is_zero(const std::vector<InputReport>& reports) {
  std::int16_t last[2][3] = {};
  for (const InputReport& report : reports) {
    if (report.bytes.size() != kAxisReportLength) continue;
    if (report.bytes[0] != kTranslationReportId && report.bytes[0] != kRotationReportId) continue;
    std::int16_t axes[kAxisCount] = {};
    decode_axis_report(report.bytes.data(), report.bytes.size(), axes);
    const int half = report.bytes[0] == kTranslationReportId ? 0 : 1;
    for (int i = 0; i < 3; ++i)
      last[half][i] = axes[half * 3 + i];
  }
  for (const auto& half : last) {
    for (const std::int16_t value : half) {
      if (value != 0) return false;
    }
  }
  return true;
}

using GarbageTest = BridgeTest;

TEST_F(GarbageTest, RandomBytesAtFullRateNeverHangTheBridge) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  std::mt19937 random(3);
  std::string garbage;
  for (int i = 0; i < 3000; ++i)
    garbage += static_cast<char>(random() & 0xFF);
  bridge_.serial().send_noise(garbage);
  expect_usb_answers_throughout(bridge_, milliseconds(4000));

  // The line is clean again: a device plugged in now is found.
  bridge_.connect_device("4000flx");
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + kFoundAgainWithin));
}

// A device that floods garbage at the line's full rate (9600 baud 8N1: 960 bytes a second, back
// to back) for a whole minute: USB answers all along, the stack stays within its budget (static
// RAM is fixed, so the stack is all the memory that could grow), and a device plugged in after
// it is found.
TEST_F(GarbageTest, AMinuteOfGarbageAtFullRateLeavesTheBridgeAsItWas) {
  constexpr int kSeconds = 60;
  ASSERT_NO_FATAL_FAILURE(enumerate());
  std::mt19937 random(16);
  std::string garbage;
  for (int i = 0; i < 960 * kSeconds; ++i)
    garbage += static_cast<char>(random() & 0xFF);
  bridge_.serial().send_noise(garbage);
  expect_usb_answers_throughout(bridge_, milliseconds(kSeconds * 1000 + 500));
  const std::size_t stack = bridge_.board().stack_high_water();
  std::printf("a minute of garbage: deepest stack use %zu bytes\n", stack);
  EXPECT_LE(stack, kStackBudget);

  bridge_.connect_device("3003");
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + kFoundAgainWithin));
}

// A USB reset storm (a hub or a host driver retrying): bus resets a few milliseconds apart, every
// third in the middle of a control transfer. The bridge then enumerates and reports as before,
// and the watchdog never fires (checked after every test).
class UsbResetStormTest : public BridgeWithDeviceTest {};

TEST_P(UsbResetStormTest, TwoHundredBusResetsThenEnumeratesAndReports) {
  constexpr int kResets = 200;
  ASSERT_NO_FATAL_FAILURE(start());
  std::mt19937 random(16);
  for (int i = 0; i < kResets; ++i) {
    if (i % 3 == 0) {
      bridge_.usb().control_read_abandoned(get_descriptor(kConfigurationDescriptor, 0, 255), 1);
    }
    bridge_.usb().bus_reset();
    bridge_.run_for(milliseconds(1 + random() % 20));
  }
  ASSERT_NO_FATAL_FAILURE(enumerate());
  expect_button_press_reported();
}

INSTANTIATE_TEST_SUITE_P(OneModelAFamily, UsbResetStormTest,
                         testing::Values("4000flx", "magellan", "spaceorb"), model_test_name);

class SerialFaultTest : public BridgeWithDeviceTest {
 protected:
  // The motion session after a fault: every report must again be exactly what the device sent.
  void expect_session_reported_correctly() {
    const auto session = motion_session(GetParam());
    const Cycles start = bridge_.board().now();
    bridge_.serial().play(session);
    bridge_.run_for(static_cast<Cycles>(session_length(session)) * kCyclesPerMicrosecond);
    const BridgeSettings settings = default_bridge_settings();
    const ExpectedReports expected =
        expected_reports(family(), bridge_.serial().device_output(),
                         bridge_.serial().device_output_times(), settings);
    const ReportStreams streams = split_reports(bridge_.take_reports(), settings.personality);
    const auto motion = check_motion(expected, streams, start, bridge_.board().now());
    EXPECT_TRUE(motion.empty()) << testing::PrintToString(motion);
    const auto buttons = check_buttons(expected, streams, start, bridge_.board().now());
    EXPECT_TRUE(buttons.empty()) << testing::PrintToString(buttons);
    EXPECT_FALSE(streams.translation.empty());
  }

  void hold_cap() {
    emulator::PhysicalState held;
    held.raw = {
        family() == Family::spaceball ? std::int16_t{3000} : std::int16_t{200}, 0, 0, 0, 0, 0};
    bridge_.serial().set_state(held);
    bridge_.run_for(milliseconds(300));
    ASSERT_FALSE(host_state_is_zero(bridge_.take_reports())) << "no motion while held";
  }

  // The device vanished with the cap held: within 3 s and the zero rounds the host reads rest.
  void expect_motion_drops_to_zero() {
    bridge_.run_for(kGoneWithin);
    const std::vector<InputReport> reports = bridge_.take_reports();
    EXPECT_TRUE(host_state_is_zero(reports)) << "the motion did not drop to zero";
    // The held cap moved only X: report 1 goes to zero in three zero rounds, like a zero packet.
    int zero_translation = 0;
    for (const InputReport& report : reports) {
      if (report.bytes[0] != kTranslationReportId || report.bytes.size() != kAxisReportLength) {
        continue;
      }
      const bool zero = std::all_of(report.bytes.begin() + 1, report.bytes.end(),
                                    [](std::uint8_t b) { return b == 0; });
      zero_translation = zero ? zero_translation + 1 : 0;
    }
    EXPECT_EQ(zero_translation, 3) << "zero reports 1 after the last non-zero one";
  }
};

// Bursts of the bytes a noisy line produces (XON and XOFF among them), each ending in a CR
// that any decoder takes as the end of a packet, between the device's own packets.
TEST_P(SerialFaultTest, LineNoiseIsNotAValidPacketAndHarmsNothing) {
  ASSERT_NO_FATAL_FAILURE(start());
  const char noise[] = {'\x00', '\xFF', '\x11', '\x13', '\x7F', '\x80', 'x', '\x55', '\xAA', '\r'};
  for (int burst = 0; burst < 5; ++burst) {
    bridge_.serial().send_noise(std::string(noise, sizeof noise));
    expect_usb_answers_throughout(bridge_, milliseconds(300));
  }
  // XOFF held the bridge's output for at most 2 s (docs/bridge.md §7.1): wait it out.
  bridge_.run_for(milliseconds(2000));
  EXPECT_TRUE(bridge_.take_reports().empty()) << "noise produced reports";
  expect_session_reported_correctly();
}

TEST_P(SerialFaultTest, ABreakWhileStreamingHarmsNothing) {
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_NO_FATAL_FAILURE(hold_cap());
  bridge_.serial().send_break(milliseconds(250));
  bridge_.serial().set_state({});
  expect_usb_answers_throughout(bridge_, milliseconds(1000));
  bridge_.take_reports();
  expect_session_reported_correctly();
}

TEST_P(SerialFaultTest, APulledCableDropsTheMotionAndTheDeviceIsFoundWhenPluggedBack) {
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_NO_FATAL_FAILURE(hold_cap());
  bridge_.serial().unplug();
  ASSERT_NO_FATAL_FAILURE(expect_motion_drops_to_zero());
  expect_usb_answers_throughout(bridge_, milliseconds(2000));
  bridge_.connect_device(GetParam());
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + kFoundAgainWithin));
  expect_session_reported_correctly();
}

TEST_P(SerialFaultTest, ADeviceSwitchedOffMidMotionIsFoundWhenSwitchedOn) {
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_NO_FATAL_FAILURE(hold_cap());
  bridge_.serial().power_off();
  ASSERT_NO_FATAL_FAILURE(expect_motion_drops_to_zero());
  bridge_.serial().set_state({});
  bridge_.serial().power_on();
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + kFoundAgainWithin));
  expect_session_reported_correctly();
}

INSTANTIATE_TEST_SUITE_P(EveryModel, SerialFaultTest, testing::ValuesIn(kAllModels),
                         model_test_name);

// One device swapped for one of another family: the bridge follows.
struct Swap {
  std::string_view from;
  std::string_view to;
};

std::string swap_test_name(const testing::TestParamInfo<Swap>& swap) {
  std::string name = std::string(swap.param.from) + "_to_" + std::string(swap.param.to);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

class DeviceSwapTest : public BridgeTest, public testing::WithParamInterface<Swap> {};

TEST_P(DeviceSwapTest, TheNewDeviceIsFoundAndReported) {
  bridge_.connect_device(GetParam().from);
  ASSERT_NO_FATAL_FAILURE(enumerate());
  ASSERT_TRUE(bridge_.wait_until_device_ready(ready_within(GetParam().from)));
  bridge_.serial().unplug();
  bridge_.run_for(milliseconds(500));
  bridge_.connect_device(GetParam().to);
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + kFoundAgainWithin));
  EXPECT_TRUE(bridge_.usb().attached());
  EXPECT_EQ(bridge_.usb().detach_count(), 0);
}

INSTANTIATE_TEST_SUITE_P(Swaps, DeviceSwapTest,
                         testing::Values(Swap{"4000flx", "magellan"}, Swap{"magellan", "spaceorb"},
                                         Swap{"spaceorb", "3003"}, Swap{"2003", "spaceball5000"}),
                         swap_test_name);

}  // namespace
}  // namespace ballmouse::sim
