// The HID source through the backend seam (docs/testing.md §8): connecting with the layout from
// the descriptor or the table, decoding, unplug and replug without a restart, re-enumeration on
// the hot-plug signal and on the timer, nodes that appear late, permission problems, the decay
// to zero when reports stop (docs/hid-devices.md §5, §6, §8, §9).
#include "host/input/hid_source.h"

#include <gtest/gtest.h>

#include <functional>
#include <thread>

#include "input/hid_fake_backend.h"

namespace ballmouse::input {
namespace {

using namespace std::chrono_literals;
using test::Bytes;
using Axes = std::array<std::int16_t, kAxisCount>;
using Kind = InputEvent::Kind;

Bytes axis_report(std::uint8_t id, std::int16_t a, std::int16_t b, std::int16_t c) {
  Bytes report{id};
  for (const std::int16_t value : {a, b, c}) {
    report.push_back(static_cast<std::uint8_t>(value & 0xFF));
    report.push_back(static_cast<std::uint8_t>((value >> 8) & 0xFF));
  }
  return report;
}

HidSourceOptions quick_options() {
  HidSourceOptions options;
  options.rescan_period = 50ms;
  options.retry_period = 5ms;
  options.retry_window = 300ms;
  options.motion_timeout = 40ms;
  return options;
}

class HidSourceTest : public ::testing::Test {
 protected:
  HidSource& make_source(HidSourceOptions options = quick_options(), bool with_signal = false) {
    std::unique_ptr<test::FakeRescanSignal> signal;
    if (with_signal) {
      signal = std::make_unique<test::FakeRescanSignal>();
      signal_ = signal.get();
    }
    source_ = std::make_unique<HidSource>(std::make_unique<test::FakeBackend>(system_),
                                          std::move(signal), std::move(options));
    return *source_;
  }

  // Waits until `done` holds for what has arrived, or `limit` passes.
  std::vector<InputEvent> collect(const std::function<bool(const std::vector<InputEvent>&)>& done,
                                  std::chrono::milliseconds limit = 2000ms) {
    std::vector<InputEvent> events;
    const auto deadline = Clock::now() + limit;
    while (!done(events) && Clock::now() < deadline)
      source_->wait(events, 20ms);
    return events;
  }

  static bool has(const std::vector<InputEvent>& events, Kind kind) {
    return std::any_of(events.begin(), events.end(),
                       [kind](const InputEvent& event) { return event.kind == kind; });
  }
  static std::function<bool(const std::vector<InputEvent>&)> until(Kind kind) {
    return [kind](const std::vector<InputEvent>& events) { return has(events, kind); };
  }
  static const InputEvent& first(const std::vector<InputEvent>& events, Kind kind) {
    const auto found = std::find_if(events.begin(), events.end(),
                                    [kind](const InputEvent& event) { return event.kind == kind; });
    EXPECT_NE(found, events.end());
    return *found;
  }

  std::shared_ptr<test::FakeSystem> system_ = std::make_shared<test::FakeSystem>();
  std::unique_ptr<HidSource> source_;
  test::FakeRescanSignal* signal_ = nullptr;
};

TEST_F(HidSourceTest, DecodesASpaceNavigatorIntoCanonicalMotionAndButtons) {
  auto device = system_->plug(test::hid_entry("/dev/hidraw0", 0x046D, 0xC626),
                              test::space_navigator_descriptor());
  device->queue(axis_report(1, 100, 200, 300));
  device->queue(axis_report(2, 10, 20, 30));
  device->queue(Bytes{0x03, 0x02, 0x00});
  HidSource& source = make_source();

  const std::vector<InputEvent> events = collect(until(Kind::buttons));
  const InputEvent& connected = first(events, Kind::connected);
  EXPECT_EQ(connected.device, "046d:c626 /dev/hidraw0");
  EXPECT_NE(connected.message.find("SpaceNavigator"), std::string::npos) << connected.message;
  EXPECT_NE(connected.message.find("split layout from the descriptor"), std::string::npos)
      << connected.message;
  EXPECT_EQ(first(events, Kind::motion).axes, (Axes{100, -300, -200, 10, -30, -20}));
  EXPECT_EQ(first(events, Kind::buttons).buttons.low_mask(), 0x2u);
  ASSERT_NE(source.device(), nullptr);
  EXPECT_EQ(source.device()->path, "/dev/hidraw0");
  EXPECT_NE(source.describe().find("/dev/hidraw0"), std::string::npos);
}

TEST_F(HidSourceTest, WaitBlocksForItsTimeoutWhenNothingHappens) {
  HidSource& source = make_source();
  std::vector<InputEvent> events;
  source.wait(events, 50ms);  // "no device" is said once
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::error);
  EXPECT_NE(events[0].message.find("no HID 6-DOF device found"), std::string::npos);

  events.clear();
  const auto start = Clock::now();
  EXPECT_TRUE(source.wait(events, 120ms));
  const auto waited = Clock::now() - start;
  EXPECT_TRUE(events.empty());
  EXPECT_GE(waited, 120ms);
  EXPECT_LT(waited, 1000ms);
}

TEST_F(HidSourceTest, PollNeverBlocks) {
  auto device = system_->plug(test::hid_entry("/dev/hidraw0", 0x256F, 0xC62E),
                              test::space_mouse_wireless_descriptor());
  HidSource& source = make_source();
  std::vector<InputEvent> events;
  const auto start = Clock::now();
  for (int i = 0; i < 20; ++i)
    source.poll(events);
  EXPECT_LT(Clock::now() - start, 200ms);
  EXPECT_TRUE(has(events, Kind::connected));
}

TEST_F(HidSourceTest, UnplugReleasesEverythingAndReplugReconnects) {
  const HidDeviceEntry entry = test::hid_entry("/dev/hidraw1", 0x256F, 0xC62E);
  auto device = system_->plug(entry, test::space_mouse_wireless_descriptor());
  device->queue(Bytes{0x01, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  device->queue(Bytes{0x03, 0x01, 0x00});
  HidSourceOptions options = quick_options();
  options.motion_timeout = 60s;  // the release must come from the unplug
  make_source(options);
  collect(until(Kind::buttons));

  device->unplug();
  system_->remove(entry.path);
  std::vector<InputEvent> events = collect(until(Kind::disconnected));
  ASSERT_GE(events.size(), 3u);
  // The cap and the key are let go before the device is reported gone.
  EXPECT_EQ(events[0].kind, Kind::motion);
  EXPECT_EQ(events[0].axes, Axes{});
  EXPECT_EQ(events[1].kind, Kind::buttons);
  EXPECT_EQ(events[1].buttons.low_mask(), 0u);
  EXPECT_EQ(events[2].kind, Kind::disconnected);
  EXPECT_EQ(events[2].device, "256f:c62e /dev/hidraw1");

  auto replugged = system_->plug(entry, test::space_mouse_wireless_descriptor());
  replugged->queue(Bytes{0x01, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  events = collect(until(Kind::motion));
  EXPECT_TRUE(has(events, Kind::connected));
  EXPECT_EQ(first(events, Kind::motion).axes[0], 7);
}

TEST_F(HidSourceTest, TheHotplugSignalTriggersAnImmediateRescan) {
  HidSourceOptions options = quick_options();
  options.rescan_period = 60s;  // only the signal can find the device in time
  make_source(options, true);
  std::vector<InputEvent> events;
  source_->wait(events, 20ms);
  const int scans = system_->enumerations;

  std::thread plug([this] {
    std::this_thread::sleep_for(50ms);
    system_->plug(test::hid_entry("/dev/hidraw2", 0x046D, 0xC626),
                  test::space_navigator_descriptor());
    signal_->trigger();
  });
  const auto start = Clock::now();
  events = collect(until(Kind::connected), 2000ms);
  plug.join();
  EXPECT_TRUE(has(events, Kind::connected));
  EXPECT_LT(Clock::now() - start, 1000ms);
  EXPECT_GT(system_->enumerations, scans);
}

TEST_F(HidSourceTest, WithoutASignalTheTimerFindsNewDevices) {
  make_source();
  std::vector<InputEvent> events;
  source_->wait(events, 20ms);
  system_->plug(test::hid_entry("/dev/hidraw3", 0x046D, 0xC626),
                test::space_navigator_descriptor());
  events = collect(until(Kind::connected), 1000ms);
  EXPECT_TRUE(has(events, Kind::connected));
}

TEST_F(HidSourceTest, ANodeThatAppearsLateIsRetriedQuietly) {
  HidSourceOptions options = quick_options();
  options.rescan_period = 60s;  // only the quick retries can open it in time
  make_source(options, true);
  std::vector<InputEvent> events;
  source_->wait(events, 20ms);
  events.clear();
  // Enumeration already lists it, but its hidraw node opens only on the fourth try.
  system_->plug(test::hid_entry("/dev/hidraw4", 0x046D, 0xC626), test::space_navigator_descriptor(),
                HidOpenError::not_found, 3);
  signal_->trigger();
  const auto start = Clock::now();
  events = collect(until(Kind::connected), 2000ms);
  EXPECT_TRUE(has(events, Kind::connected));
  EXPECT_FALSE(has(events, Kind::error));
  EXPECT_LT(Clock::now() - start, 1000ms);
  EXPECT_EQ(system_->opens("/dev/hidraw4"), 4);
}

TEST_F(HidSourceTest, PermissionDeniedIsReportedOncePerPlug) {
  const HidDeviceEntry entry = test::hid_entry("/dev/hidraw5", 0x256F, 0xC635);
  system_->plug(entry, test::space_navigator_descriptor(), HidOpenError::permission_denied, -1);
  make_source();
  std::vector<InputEvent> events = collect(until(Kind::error));
  const InputEvent& problem = first(events, Kind::error);
  EXPECT_EQ(problem.device, "256f:c635 /dev/hidraw5");
  EXPECT_NE(problem.message.find("permission denied: install the udev rule"), std::string::npos);

  events.clear();
  const auto quiet_until = Clock::now() + 300ms;
  while (Clock::now() < quiet_until)
    source_->wait(events, 20ms);
  EXPECT_TRUE(events.empty());
  EXPECT_GT(system_->opens(entry.path), 2);  // it keeps trying, in silence

  system_->remove(entry.path);
  source_->wait(events, 100ms);
  system_->plug(entry, test::space_navigator_descriptor(), HidOpenError::permission_denied, -1);
  events = collect([](const std::vector<InputEvent>& got) {
    return std::count_if(got.begin(), got.end(), [](const InputEvent& event) {
             return event.message.find("permission denied") != std::string::npos;
           }) == 1;
  });
  EXPECT_TRUE(has(events, Kind::error));
}

TEST_F(HidSourceTest, AMalformedDescriptorFallsBackToTheTable) {
  auto device =
      system_->plug(test::hid_entry("/dev/hidraw6", 0x046D, 0xC626), Bytes{0x05, 0x01, 0xB4});
  device->queue(axis_report(1, 1, 2, 3));
  device->queue(axis_report(2, 4, 5, 6));
  make_source();
  const std::vector<InputEvent> events = collect(until(Kind::motion));
  const InputEvent& problem = first(events, Kind::error);
  EXPECT_NE(problem.message.find("Pop with an empty stack at byte 2"), std::string::npos)
      << problem.message;
  EXPECT_NE(first(events, Kind::connected).message.find("split layout from the table"),
            std::string::npos);
  EXPECT_EQ(first(events, Kind::motion).axes, (Axes{1, -3, -2, 4, -6, -5}));
}

TEST_F(HidSourceTest, EnterpriseKeysAbove32ReachTheEvent) {
  auto device = system_->plug(test::hid_entry("/dev/hidraw9", 0x256F, 0xC633),
                              test::space_mouse_enterprise_descriptor());
  device->queue(Bytes{0x03, 0x01, 0x00, 0x00, 0x00});
  // Report 0x1C: key numbers 40 and 175 (docs/hid-devices.md §2.4), 0 = none.
  device->queue(Bytes{0x1C, 40, 0, 175, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  device->queue(Bytes{0x1C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  make_source();
  const std::vector<InputEvent> events = collect([](const std::vector<InputEvent>& seen) {
    return std::count_if(seen.begin(), seen.end(),
                         [](const InputEvent& event) { return event.kind == Kind::buttons; }) >= 3;
  });
  std::vector<std::vector<int>> pressed;
  for (const InputEvent& event : events)
    if (event.kind == Kind::buttons)
      pressed.emplace_back(event.buttons.begin(), event.buttons.end());
  EXPECT_EQ(pressed, (std::vector<std::vector<int>>{{1}, {1, 40, 175}, {1}}));
}

TEST_F(HidSourceTest, ABridgeWithoutADescriptorUsesItsOwn) {
  auto device = system_->plug(test::hid_entry("/dev/hidraw7", 0x256F, 0xC631, "ballmouse-0042"),
                              std::nullopt);
  // Serial button 1 of the spacemouse-pro personality is Button usage 13 (docs/bridge.md §4.3).
  device->queue(Bytes{0x03, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00});
  make_source();
  const std::vector<InputEvent> events = collect(until(Kind::buttons));
  EXPECT_NE(first(events, Kind::connected).message.find("(ballmouse bridge)"), std::string::npos);
  EXPECT_EQ(first(events, Kind::buttons).buttons.low_mask(), 1u << 12);
}

TEST_F(HidSourceTest, AnInterfaceWithoutAxesIsPassedOver) {
  test::DescriptorWriter keyboard_like;
  keyboard_like.usage_page(0x01).usage(0x08).collection(test::kApplication).usage_page(0x09);
  keyboard_like.usage_minimum(1).usage_maximum(8).report_size(1).report_count(8);
  keyboard_like.input(test::kDataVariable).end_collection();
  system_->plug(test::hid_entry("/dev/hidraw8", 0x256F, 0xC652), keyboard_like.bytes());
  system_->plug(test::hid_entry("/dev/hidraw9", 0x256F, 0xC652),
                test::space_mouse_wireless_descriptor());
  HidSource& source = make_source();
  collect(until(Kind::connected));
  ASSERT_NE(source.device(), nullptr);
  EXPECT_EQ(source.device()->path, "/dev/hidraw9");
}

TEST_F(HidSourceTest, APathOptionOpensOnlyThatDevice) {
  system_->plug(test::hid_entry("/dev/hidraw10", 0x046D, 0xC626),
                test::space_navigator_descriptor());
  system_->plug(test::hid_entry("/dev/hidraw11", 0x256F, 0xC62E),
                test::space_mouse_wireless_descriptor());
  HidSourceOptions options = quick_options();
  options.path = "/dev/hidraw11";
  HidSource& source = make_source(options);
  collect(until(Kind::connected));
  ASSERT_NE(source.device(), nullptr);
  EXPECT_EQ(source.device()->path, "/dev/hidraw11");
  EXPECT_EQ(system_->opens("/dev/hidraw10"), 0);
}

TEST_F(HidSourceTest, MotionDecaysToZeroWhenReportsStop) {
  auto device = system_->plug(test::hid_entry("/dev/hidraw12", 0x256F, 0xC62E),
                              test::space_mouse_wireless_descriptor());
  device->queue(Bytes{0x01, 50, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  make_source();
  std::vector<InputEvent> events = collect(until(Kind::motion));
  const auto moved = first(events, Kind::motion).time;
  EXPECT_EQ(first(events, Kind::motion).axes[0], 50);

  events = collect(until(Kind::motion), 1000ms);
  const InputEvent& released = first(events, Kind::motion);
  EXPECT_EQ(released.axes, Axes{});
  EXPECT_GE(released.time - moved, 40ms);
  EXPECT_LT(released.time - moved, 1000ms);
}

}  // namespace
}  // namespace ballmouse::input
