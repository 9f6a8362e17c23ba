// The Magellan's CTS (docs/bridge.md §7.1): a cable without the line still gets
// the bridge's commands after the 500 ms time-out, and a device that has asserted CTS is obeyed
// from then on, however long it holds the line off.
#include <gtest/gtest.h>

#include <string>

#include "protocol/magellan_commands.h"
#include "tests/firmware/bridge_test.h"

namespace ballmouse::sim {
namespace {

// Three times the bridge's 500 ms CTS time-out, and short of the 3 s after which a device that
// sends nothing counts as gone (the bridge's upkeep poll, held by CTS, gets no answer).
constexpr Cycles kCtsHeldOff = milliseconds(1500);

using MagellanCtsTest = BridgeWithDeviceTest;

TEST_P(MagellanCtsTest, ACableWithoutCtsStillGetsTheDeviceFoundAndInitialised) {
  bridge_.serial().set_device_rts(false);
  ASSERT_NO_FATAL_FAILURE(start());
  EXPECT_NE(bridge_.serial().sent_text().find(encoded(magellan_encode_version_query)),
            std::string::npos)
      << "the probe went out with CTS never asserted";
}

TEST_P(MagellanCtsTest, ADeviceThatAssertedCtsIsObeyedPastTheTimeOut) {
  ASSERT_NO_FATAL_FAILURE(start());
  const Cycles held_from = bridge_.board().now();
  bridge_.serial().set_device_rts(false);
  bridge_.run_for(kCtsHeldOff);
  EXPECT_EQ(bridge_.serial().sent_text(held_from), "")
      << "the bridge sent while the device held CTS off";

  const Cycles released_at = bridge_.board().now();
  bridge_.serial().set_device_rts(true);
  bridge_.run_for(milliseconds(100));
  EXPECT_NE(bridge_.serial().sent_text(released_at), "")
      << "the upkeep poll held by CTS did not go out once CTS was asserted again";
  EXPECT_TRUE(bridge_.wait_until_device_ready(bridge_.board().now() + milliseconds(3000)))
      << "the device was lost after CTS came back";
}

INSTANTIATE_TEST_SUITE_P(MagellanModels, MagellanCtsTest,
                         testing::Values("magellan", "magellan-turbo", "spaceball5000"),
                         model_test_name);

}  // namespace
}  // namespace ballmouse::sim
