// The bridge as a USB device: Linux's enumeration with every descriptor checked
// (docs/testing.md §5.4.3, docs/bridge.md §3), how soon it is up, and what it does with requests it
// does not know.
#include <gtest/gtest.h>

#include "tests/firmware/bridge_test.h"
#include "tests/firmware/harness/usb_requests.h"

namespace ballmouse::sim {
namespace {

// Issue 3: USB up within 2 s of power-up, with or without a device.
constexpr Cycles kUsbUpWithin = milliseconds(2000);

using EnumerationTest = BridgeTest;

TEST_F(EnumerationTest, EnumeratesAsTheDefaultSpaceMouseProWithoutADevice) {
  const EnumeratedDevice device = bridge_.enumerate();
  ASSERT_TRUE(device.ok()) << testing::PrintToString(device.problems);
  EXPECT_TRUE(identity_problems(device, default_bridge_settings()).empty())
      << testing::PrintToString(identity_problems(device, default_bridge_settings()));
  EXPECT_EQ(device.device->vendor_id, 0x256F);
  EXPECT_EQ(device.device->product_id, 0xC631);
  EXPECT_EQ(device.manufacturer, "3Dconnexion");
  EXPECT_TRUE(device.serial_number.starts_with("ballmouse"));
  EXPECT_LE(bridge_.board().now(), kUsbUpWithin);
}

TEST_F(EnumerationTest, InterruptEndpointStaysSilentWhileNothingIsConnected) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  bridge_.run_for(milliseconds(3000));
  EXPECT_TRUE(bridge_.take_reports().empty());
}

TEST_F(EnumerationTest, UnknownRequestsStallAndTheNextSetupRecovers) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  UsbHost& usb = bridge_.usb();
  const SetupPacket unknown[] = {
      {kDeviceToHost | kVendorDevice, 0x55, 0, 0, 4},
      // USB 2.0 9.6.2: a full-speed-only device answers a request error.
      get_descriptor(kDeviceQualifierDescriptor, 0, 10),
      get_descriptor(kBosDescriptor, 0, 5),
      get_descriptor(kStringDescriptor, 9, 255, kEnglishUs),
      // HID 1.11 7.2.5: GET_PROTOCOL is for boot devices only.
      {kDeviceToHost | kClassInterface, 0x03, 0, kBridgeInterface, 1},
      get_report(ReportType::feature, 0x77, kBridgeInterface, 8),
  };
  for (const SetupPacket& setup : unknown) {
    EXPECT_EQ(usb.control_read(setup).outcome, Outcome::stall)
        << "bmRequestType " << int{setup.request_type} << " bRequest " << int{setup.request}
        << " wValue " << setup.value;
    const ControlResult status = usb.control_read(get_status());
    EXPECT_TRUE(status.ok()) << outcome_name(status.outcome);
  }
  EXPECT_EQ(usb.control_write({kVendorDevice, 0x66, 0, 0, 0}).outcome, Outcome::stall);
}

TEST_F(EnumerationTest, IdleRateIsStoredAndReadBack) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  UsbHost& usb = bridge_.usb();
  ASSERT_TRUE(usb.control_write(set_idle(5, 0, kBridgeInterface)).ok());
  const ControlResult idle = usb.control_read(get_idle(0, kBridgeInterface));
  ASSERT_TRUE(idle.ok()) << outcome_name(idle.outcome);
  EXPECT_EQ(idle.data, std::vector<std::uint8_t>{5});
}

using EnumerationWithDeviceTest = BridgeWithDeviceTest;

TEST_P(EnumerationWithDeviceTest, UsbIsUpWithinTwoSecondsOfPowerUp) {
  const EnumeratedDevice device = bridge_.enumerate(kUsbUpWithin);
  ASSERT_TRUE(device.ok()) << testing::PrintToString(device.problems);
  EXPECT_LE(bridge_.board().now(), kUsbUpWithin);
  EXPECT_TRUE(identity_problems(device, default_bridge_settings()).empty());
}

INSTANTIATE_TEST_SUITE_P(EveryModel, EnumerationWithDeviceTest, testing::ValuesIn(kAllModels),
                         model_test_name);

}  // namespace
}  // namespace ballmouse::sim
