// What `ballmouse devices` lists for HID (docs/hid-devices.md §6.1, §6.2, §9): each 6-DOF device
// once, its layout and where it came from, and whether this user may open it.
#include "host/input/hid_device_survey.h"

#include <gtest/gtest.h>

#include "input/hid_fake_backend.h"

namespace ballmouse::input {
namespace {

using test::Bytes;

TEST(HidDeviceSurvey, ListsLayoutOriginAndAccessPerDevice) {
  auto system = std::make_shared<test::FakeSystem>();
  system->plug(test::hid_entry("/dev/hidraw0", 0x046D, 0xC626), test::space_navigator_descriptor());
  system->plug(test::hid_entry("/dev/hidraw1", 0x256F, 0xC633), std::nullopt,
               HidOpenError::permission_denied, -1);
  system->plug(test::hid_entry("/dev/hidraw2", 0x1234, 0x5678), std::nullopt);
  HidDeviceEntry keyboard = test::hid_entry("/dev/hidraw3", 0x046D, 0xC52B);
  keyboard.usage = 0x06;
  system->plug(keyboard, std::nullopt);
  test::FakeBackend backend(system);

  const std::vector<HidSurveyEntry> survey = survey_hid_devices(backend);
  ASSERT_EQ(survey.size(), 3u);
  EXPECT_EQ(survey[0].entry.path, "/dev/hidraw0");
  EXPECT_EQ(survey[0].layout.origin, HidLayoutOrigin::descriptor);
  EXPECT_TRUE(survey[0].layout.is_split());
  EXPECT_EQ(survey[0].access, HidOpenError::none);

  EXPECT_EQ(survey[1].layout.origin, HidLayoutOrigin::table);
  EXPECT_FALSE(survey[1].layout.is_split());
  EXPECT_EQ(survey[1].access, HidOpenError::permission_denied);
  EXPECT_EQ(survey[1].access_problem, "permission denied: install the udev rule");

  EXPECT_EQ(survey[2].layout.origin, HidLayoutOrigin::guess);
}

TEST(HidDeviceSurvey, AMalformedDescriptorIsShownAndTheTableUsed) {
  auto system = std::make_shared<test::FakeSystem>();
  system->plug(test::hid_entry("/dev/hidraw0", 0x256F, 0xC62E), Bytes{0xA1, 0x01});
  test::FakeBackend backend(system);
  const std::vector<HidSurveyEntry> survey = survey_hid_devices(backend);
  ASSERT_EQ(survey.size(), 1u);
  EXPECT_EQ(survey[0].descriptor_problem,
            "malformed report descriptor: 1 collection(s) left open at the end at byte 2");
  EXPECT_EQ(survey[0].layout.origin, HidLayoutOrigin::table);
}

TEST(HidDeviceSurvey, InterfacesWithoutAxesAreLeftOut) {
  test::DescriptorWriter buttons_only;
  buttons_only.usage_page(0x09).usage_minimum(1).usage_maximum(8).report_size(1).report_count(8);
  buttons_only.input(test::kDataVariable);
  auto system = std::make_shared<test::FakeSystem>();
  system->plug(test::hid_entry("/dev/hidraw0", 0x256F, 0xC652), buttons_only.bytes());
  test::FakeBackend backend(system);
  EXPECT_TRUE(survey_hid_devices(backend).empty());
}

}  // namespace
}  // namespace ballmouse::input
