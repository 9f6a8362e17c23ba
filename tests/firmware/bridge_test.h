// What every firmware-in-the-loop test shares: a bridge per test, with or without a device,
// enumerated like Linux, and the checks that hold after any scenario (the firmware is still
// running, and the watchdog never fired).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "host/emulator/device.h"
#include "protocol/bridge_settings.h"
#include "tests/firmware/harness/bridge_identity.h"
#include "tests/firmware/harness/report_checks.h"
#include "tests/firmware/harness/sessions.h"
#include "tests/firmware/harness/simulated_bridge.h"

namespace ballmouse::sim {

// "magellan-turbo" -> "magellan_turbo", "3003" -> "spaceball_3003": gtest names allow only
// letters, digits and '_', and CTest quotes names that are a bare number.
inline std::string model_test_name(const testing::TestParamInfo<std::string_view>& info) {
  std::string name(info.param);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  if (!name.empty() && name[0] >= '0' && name[0] <= '9') name = "spaceball_" + name;
  return name;
}

inline Family model_family(std::string_view model) {
  const auto device = emulator::make_device(model);
  return device ? device->family() : Family::unknown;
}

// From power-up to a device the bridge has detected and initialised: the prober's rounds
// (docs/protocols.md §8.4; Spaceball settle 1 s and reply 2 s, Magellan reply 1 s, SpaceOrb
// listen 1.5 s), the device's own start-up (a 4000 FLX takes 2 s) and the init, with margin.
inline Cycles ready_within(std::string_view model) {
  switch (model_family(model)) {
    case Family::spaceball:
      return milliseconds(7000);
    case Family::magellan:
      return milliseconds(8000);
    default:
      return milliseconds(10000);
  }
}

// The bytes a protocol/ command encoder writes.
inline std::string encoded(const std::function<std::size_t(std::uint8_t*, std::size_t)>& encode) {
  std::uint8_t buffer[32];
  const std::size_t length = encode(buffer, sizeof buffer);
  return std::string(reinterpret_cast<const char*>(buffer), length);
}

class BridgeTest : public testing::Test {
 protected:
  void TearDown() override {
    EXPECT_FALSE(bridge_.board().stopped()) << bridge_.board().stop_reason();
    EXPECT_EQ(bridge_.board().unexpected_resets(), 0) << "the watchdog reset the bridge";
    if (HasFailure() && !bridge_.board().log().empty()) {
      std::string log;
      for (const std::string& line : bridge_.board().log())
        log += "  simavr: " + line;
      std::fputs(log.c_str(), stderr);
    }
  }

  // Enumerates and checks the identity the settings give.
  void enumerate(const BridgeSettings& settings = default_bridge_settings()) {
    const EnumeratedDevice device = bridge_.enumerate();
    ASSERT_TRUE(device.ok()) << testing::PrintToString(device.problems);
    const auto problems = identity_problems(device, settings);
    ASSERT_TRUE(problems.empty()) << testing::PrintToString(problems);
  }

  SimulatedBridge bridge_;
};

// The same, with one emulated model (the test parameter) on the cable from power-up.
class BridgeWithDeviceTest : public BridgeTest,
                             public testing::WithParamInterface<std::string_view> {
 protected:
  void SetUp() override { bridge_.connect_device(GetParam()); }

  // Enumerates, then waits until the device is detected and initialised.
  void start() {
    ASSERT_NO_FATAL_FAILURE(enumerate());
    ASSERT_TRUE(bridge_.wait_until_device_ready(ready_within(GetParam())))
        << GetParam() << ": no button report within "
        << ready_within(GetParam()) / kCyclesPerMillisecond << " ms of power-up";
  }

  Family family() const { return model_family(GetParam()); }

  // The device is still served: a button pressed now comes through at once, as one report.
  void expect_button_press_reported() {
    emulator::PhysicalState pressed;
    pressed.buttons = 1;
    bridge_.serial().set_state(pressed);
    bridge_.run_for(milliseconds(100));
    const ReportStreams streams =
        split_reports(bridge_.take_reports(), default_bridge_settings().personality);
    ASSERT_EQ(streams.buttons.size(), 1u);
    EXPECT_NE(streams.buttons[0].usages, 0u);
  }
};

}  // namespace ballmouse::sim
