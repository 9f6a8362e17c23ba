// The sculptor's device thread (host/app/device_thread.h) over the serial source and an emulated
// ball on a pty, as the application runs them: the emulator's thread, the source's port thread
// and the device thread fill the queue while this thread, the main loop's, takes from it, asks
// what the device is and is woken. The tsan preset runs this under ThreadSanitizer
// (docs/testing.md §2).
#include "host/app/device_thread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <thread>

#include "host/emulator/emulated_port.h"
#include "host/input/serial_source.h"
#include "input/input_event_checks.h"

namespace ballmouse::input {
namespace {

using test::Axes;
using test::events_of_kind;
using test::motion_states;

TEST(DeviceThread, HandsTheLoopEveryEventTheSerialSourceReads) {
  const auto link = std::filesystem::temp_directory_path() /
                    ("ballmouse-device-thread-" + std::to_string(::getpid()));
  emulator::EmulatedPort port("3003",
                              "{\"t\":5.0,\"axes\":[0,400,0,0,0,0]}\n"
                              "{\"t\":5.4,\"axes\":[0,0,0,0,0,0]}\n",
                              link);
  std::atomic<int> wakes{0};
  app::DeviceThread device(std::make_unique<SerialSource>(link.string()), [&] { ++wakes; });

  std::vector<InputEvent> events;
  std::string described;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (motion_states(events).size() < 2 && Clock::now() < deadline) {
    device.take(events);
    described = device.describe();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(motion_states(events), (std::vector<Axes>{{0, 400, 0, 0, 0, 0}, {}}));
  EXPECT_FALSE(events_of_kind(events, InputEvent::Kind::connected).empty());
  EXPECT_EQ(described, "Spaceball 3003C on " + link.string());
  EXPECT_GE(wakes.load(), 2) << "the loop was not woken for each batch";
}

}  // namespace
}  // namespace ballmouse::input
