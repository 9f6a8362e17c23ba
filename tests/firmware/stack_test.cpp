// The stack (issue 14): the firmware's deepest stack use while a device streams motion and
// buttons, is polled for its presence, gets the LED, and the host reads and writes the settings,
// stays within the 512 bytes firmware/CMakeLists.txt keeps free of static RAM.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/firmware/bridge_test.h"

namespace ballmouse::sim {
namespace {

constexpr std::size_t kStackBudget = 512;

using StackTest = BridgeWithDeviceTest;

TEST_P(StackTest, BusiestSessionStaysWithinTheStackBudget) {
  ASSERT_NO_FATAL_FAILURE(start());
  emulator::PhysicalState held;
  held.raw = {
      family() == Family::spaceball ? std::int16_t{3000} : std::int16_t{200}, 0, 0, 0, 0, 200};
  held.buttons = 1;
  bridge_.serial().set_state(held);
  bridge_.run_for(milliseconds(500));
  ASSERT_TRUE(bridge_.set_led(true).ok());
  const std::optional<BridgeSettings> settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  ASSERT_TRUE(bridge_.write_settings(*settings).ok());
  bridge_.serial().set_state({});
  bridge_.run_for(milliseconds(2500));  // at rest: presence polls
  bridge_.take_reports();

  const std::size_t used = bridge_.board().stack_high_water();
  std::printf("%s: deepest stack use %zu bytes\n", std::string(GetParam()).c_str(), used);
  RecordProperty("stack_bytes", static_cast<int>(used));
  EXPECT_GT(used, 0u);
  EXPECT_LE(used, kStackBudget);
}

INSTANTIATE_TEST_SUITE_P(EveryModel, StackTest, testing::ValuesIn(kAllModels), model_test_name);

}  // namespace
}  // namespace ballmouse::sim
