// The serial source against the emulator on a pseudo-terminal in real time, as a user runs it:
// no preload, so the pty, which has no modem lines (docs/architecture.md §5.3), is opened through
// the termios path. Every family is found and initialised, its motion and buttons come out, a port
// that closes and comes back is reconnected, and a device that resets is initialised again.
#include "host/input/serial_source.h"

#include <gtest/gtest.h>
#include <time.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <memory>

#include "host/emulator/emulated_port.h"
#include "input/input_event_checks.h"

namespace ballmouse::input {
namespace {

using emulator::EmulatedPort;
using test::Axes;
using test::button_masks;
using test::collect_until;
using test::events_of_kind;
using test::motion_states;

// The emulator's PtyLink removes the link again when it goes.
std::filesystem::path scratch_link(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("ballmouse-" + name + "-" + std::to_string(getpid()));
}

// Canonical frame: the emulator turns it into each family's wire order and signs.
const char* kScript =
    "{\"t\":6.0,\"axes\":[100,-200,300,40,-50,60]}\n"
    "{\"t\":6.4,\"axes\":[0,0,0,0,0,0]}\n"
    "{\"t\":6.8,\"buttons\":2}\n"
    "{\"t\":7.2,\"buttons\":0}\n"
    "{\"t\":7.6,\"axes\":[0,0,0,-150,0,0]}\n"
    "{\"t\":8.0,\"axes\":[0,0,0,0,0,0]}\n";
const std::vector<Axes> kScriptMotion = {
    {100, -200, 300, 40, -50, 60}, {}, {0, 0, 0, -150, 0, 0}, {}};

struct ModelCase {
  const char* model;
  const char* device;
  bool compressed;
};

void PrintTo(const ModelCase& model, std::ostream* out) {
  *out << model.model;
}

class EveryFamilyOnAPty : public testing::TestWithParam<ModelCase> {};

TEST_P(EveryFamilyOnAPty, IsFoundAndPlaysItsScript) {
  const ModelCase& expected = GetParam();
  const auto link = scratch_link(std::string("tty-") + expected.model);
  EmulatedPort port(expected.model, kScript, link);
  SerialSource source(link.string(), SerialOptions{expected.compressed});

  const auto events = collect_until(
      source, [](const auto& seen) { return motion_states(seen).size() >= kScriptMotion.size(); },
      std::chrono::seconds(15));

  const auto connected = events_of_kind(events, InputEvent::Kind::connected);
  ASSERT_FALSE(connected.empty());
  EXPECT_EQ(connected.back()->device, std::string(expected.device) + " on " + link.string());
  EXPECT_EQ(source.describe(), std::string(expected.device) + " on " + link.string());
  EXPECT_TRUE(events_of_kind(events, InputEvent::Kind::error).empty())
      << events_of_kind(events, InputEvent::Kind::error)[0]->message;
  EXPECT_EQ(motion_states(events), kScriptMotion);
  EXPECT_EQ(button_masks(events), (std::vector<std::uint32_t>{2, 0}));
}

INSTANTIATE_TEST_SUITE_P(Emulator, EveryFamilyOnAPty,
                         testing::Values(ModelCase{"4000flx", "Spaceball 4000FLX", false},
                                         ModelCase{"3003", "Spaceball 3003C", false},
                                         ModelCase{"2003", "Spaceball 2003C", false},
                                         ModelCase{"magellan", "Magellan/SpaceMouse", false},
                                         ModelCase{"magellan-turbo", "Magellan/SpaceMouse", true},
                                         ModelCase{"spaceball5000", "Spaceball 5000", true},
                                         ModelCase{"spaceorb", "SpaceOrb 360", false}),
                         [](const testing::TestParamInfo<ModelCase>& param) {
                           std::string model = param.param.model;
                           std::erase(model, '-');
                           return "m" + model;
                         });

TEST(SerialSource, PortThatClosesAndComesBackIsReconnected) {
  const auto link = scratch_link("tty-replugged");
  auto port =
      std::make_unique<EmulatedPort>("4000flx", "{\"t\":4.0,\"axes\":[0,900,0,0,0,0]}\n", link);
  SerialSource source(link.string());
  auto events = collect_until(
      source, [](const auto& seen) { return !motion_states(seen).empty(); },
      std::chrono::seconds(10));
  ASSERT_EQ(motion_states(events), (std::vector<Axes>{{0, 900, 0, 0, 0, 0}}));

  port.reset();  // the pty goes away, as a USB adapter does when unplugged
  auto gone = collect_until(
      source,
      [](const auto& seen) { return !events_of_kind(seen, InputEvent::Kind::error).empty(); },
      std::chrono::seconds(5));
  std::vector<InputEvent::Kind> kinds;
  for (const InputEvent& event : gone)
    kinds.push_back(event.kind);
  // The held axis is released first, so nothing keeps moving.
  EXPECT_EQ(kinds,
            (std::vector<InputEvent::Kind>{InputEvent::Kind::motion, InputEvent::Kind::disconnected,
                                           InputEvent::Kind::error}));
  ASSERT_EQ(gone.size(), 3u);
  EXPECT_EQ(gone[0].axes, Axes{});
  EXPECT_EQ(gone[1].device, "Spaceball 4000FLX on " + link.string());
  EXPECT_EQ(gone[1].message, "the port hung up (device unplugged?)");
  EXPECT_EQ(gone[2].message, "cannot open " + link.string() +
                                 ": No such file or directory; trying again every second");

  port = std::make_unique<EmulatedPort>("4000flx", "{\"t\":5.0,\"axes\":[0,0,-700,0,0,0]}\n", link);
  auto back = collect_until(
      source, [](const auto& seen) { return !motion_states(seen).empty(); },
      std::chrono::seconds(12));
  const auto connected = events_of_kind(back, InputEvent::Kind::connected);
  ASSERT_EQ(connected.size(), 1u);
  EXPECT_EQ(connected[0]->device, "Spaceball 4000FLX on " + link.string());
  EXPECT_EQ(motion_states(back), (std::vector<Axes>{{0, 0, -700, 0, 0, 0}}));
}

TEST(SerialSource, DeviceThatResetsItselfIsInitialisedAgain) {
  const auto link = scratch_link("tty-reset");
  EmulatedPort port("4000flx",
                    "{\"t\":5.0,\"event\":\"self-reset\"}\n"
                    "{\"t\":8.0,\"axes\":[0,0,0,0,0,321]}\n",
                    link);
  SerialSource source(link.string());
  const auto events = collect_until(
      source, [](const auto& seen) { return !motion_states(seen).empty(); },
      std::chrono::seconds(14));
  const auto errors = events_of_kind(events, InputEvent::Kind::error);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->message,
            "Spaceball 4000FLX on " + link.string() + " reset itself; initialising it again");
  EXPECT_EQ(events_of_kind(events, InputEvent::Kind::connected).size(), 1u);
  EXPECT_TRUE(events_of_kind(events, InputEvent::Kind::disconnected).empty());
  EXPECT_EQ(motion_states(events), (std::vector<Axes>{{0, 0, 0, 0, 0, 321}}));
}

TEST(SerialSource, MissingPortIsReportedOnceWithTheOsReason) {
  SerialSource source("/nonexistent/ttyBALL");
  EXPECT_EQ(source.describe(), "serial port /nonexistent/ttyBALL");
  const auto events = collect_until(
      source, [](const auto&) { return false; }, std::chrono::seconds(3));
  ASSERT_EQ(events.size(), 1u) << "retried every second, reported once";
  EXPECT_EQ(events[0].kind, InputEvent::Kind::error);
  EXPECT_EQ(events[0].message,
            "cannot open /nonexistent/ttyBALL: No such file or directory; trying again every "
            "second");
}

TEST(SerialSource, FileThatIsNoSerialPortIsReported) {
  SerialSource source("/dev/null");
  const auto events = collect_until(
      source, [](const auto& seen) { return !seen.empty(); }, std::chrono::seconds(3));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].message,
            "cannot open /dev/null: not a serial port; trying again every second");
}

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) / 1e9;
}

TEST(SerialSource, WaitingForEventsDoesNotSpin) {
  SerialSource source("/nonexistent/ttyIDLE");
  std::vector<InputEvent> events;
  source.wait(events, std::chrono::seconds(2));
  events.clear();
  const double cpu_before = process_cpu_seconds();
  const auto before = Clock::now();
  source.wait(events, std::chrono::seconds(2));
  EXPECT_GE(Clock::now() - before, std::chrono::milliseconds(1900)) << "wait() honours its timeout";
  EXPECT_TRUE(events.empty());
  EXPECT_LT(process_cpu_seconds() - cpu_before, 0.05) << "2 s of waiting took CPU time";
}

}  // namespace
}  // namespace ballmouse::input
