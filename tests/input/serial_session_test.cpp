// The serial source's protocol side in simulated time, against every emulated model: the family
// is found with the right line settings, the device is initialised, and the motion and buttons
// that the script plays come out as InputEvents; resets, power cuts and garbage are survived;
// a device silent while moving is reported at rest.
#include "host/input/serial_session.h"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>

#include "host/emulator/device.h"
#include "host/emulator/script.h"
#include "input/input_event_checks.h"

namespace ballmouse::input {
namespace {

using emulator::kMillisecond;
using emulator::kSecond;
using emulator::Micros;
using test::Axes;
using test::button_masks;
using test::motion_states;

const char* kPort = "/dev/ttyTEST";

// Simulated time, well away from a steady clock's zero.
Clock::time_point at(Micros now) {
  return Clock::time_point(std::chrono::hours(1)) + std::chrono::microseconds(now);
}

// A device and a session wired together, stepped in 1 ms steps.
struct Bench {
  std::unique_ptr<emulator::Device> device;
  std::unique_ptr<emulator::Player> player;
  SerialSession session{kPort, false};
  std::vector<InputEvent> events;
  std::vector<LineSetting> lines;  // every line change the session asked for
  std::string sent;                // every byte the session sent
  Micros now = 0;
  Micros last_byte_at = 0;  // the last step the device sent anything in

  Bench(const std::string& model, const std::string& script, bool compressed = false)
      : device(emulator::make_device(model)), session(kPort, compressed) {
    std::istringstream text(script);
    player =
        std::make_unique<emulator::Player>(*device, emulator::parse_script(text, device->family()));
    device->power_on(0);
    session.start(at(0));
  }

  void run_until(Micros end) {
    std::vector<PortAction> actions;
    for (; now <= end; now += kMillisecond) {
      player->advance(now);
      device->advance(now);
      const std::string output = device->take_output();
      if (!output.empty()) last_byte_at = now;
      session.receive(output, at(now), events);
      session.update(at(now), actions, events);
      for (const PortAction& action : actions) {
        if (action.kind == PortAction::Kind::set_line) lines.push_back(action.line);
        sent += action.bytes;
        for (const char byte : action.bytes)
          device->receive(static_cast<std::uint8_t>(byte), now);
      }
      actions.clear();
    }
  }

  std::vector<const InputEvent*> of_kind(InputEvent::Kind kind) const {
    return test::events_of_kind(events, kind);
  }
};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t found = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++found;
  return found;
}

// A device held still (an empty script would play the emulator's generated tour).
const char* kStill = "{\"t\":0.1,\"axes\":[0,0,0,0,0,0]}\n";

// Canonical frame ("axes"): the emulator turns them into each family's wire order and signs.
const char* kScript =
    "{\"t\":6.0,\"axes\":[100,-200,300,40,-50,60]}\n"
    "{\"t\":6.5,\"axes\":[0,0,0,0,0,0]}\n"
    "{\"t\":7.0,\"buttons\":1}\n"
    "{\"t\":7.5,\"buttons\":0}\n"
    "{\"t\":8.0,\"axes\":[-300,0,0,0,0,25]}\n"
    "{\"t\":8.5,\"axes\":[0,0,0,0,0,0]}\n";
const std::vector<Axes> kScriptMotion = {
    {100, -200, 300, 40, -50, 60}, {}, {-300, 0, 0, 0, 0, 25}, {}};

struct ModelCase {
  const char* model;
  const char* device;  // as the connected event names it
  LineSetting line;
  bool compressed;
};

void PrintTo(const ModelCase& model, std::ostream* out) {
  *out << model.model;
}

class EveryModel : public testing::TestWithParam<ModelCase> {};

TEST_P(EveryModel, IsFoundInitialisedAndPlaysItsScript) {
  const ModelCase& expected = GetParam();
  Bench bench(expected.model, kScript, expected.compressed);
  bench.run_until(9 * kSecond);

  const auto connected = bench.of_kind(InputEvent::Kind::connected);
  ASSERT_FALSE(connected.empty());
  EXPECT_EQ(connected.back()->device, std::string(expected.device) + " on " + kPort);
  EXPECT_EQ(bench.session.device(), std::string(expected.device) + " on " + kPort);
  ASSERT_FALSE(bench.lines.empty());
  EXPECT_EQ(bench.lines.back(), expected.line) << "the family's own line settings (8.4)";
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::error).empty());
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::disconnected).empty());

  EXPECT_EQ(motion_states(bench.events), kScriptMotion);
  EXPECT_EQ(button_masks(bench.events), (std::vector<std::uint32_t>{1, 0}));
}

INSTANTIATE_TEST_SUITE_P(
    Emulator, EveryModel,
    testing::Values(
        ModelCase{"4000flx", "Spaceball 4000FLX", LineSetting::spaceball_8n1_xonxoff, false},
        ModelCase{"3003", "Spaceball 3003C", LineSetting::spaceball_8n1_xonxoff, false},
        ModelCase{"2003", "Spaceball 2003C", LineSetting::spaceball_8n1_xonxoff, false},
        ModelCase{"magellan", "Magellan/SpaceMouse", LineSetting::magellan_8n2_rtscts, false},
        ModelCase{"magellan-turbo", "Magellan/SpaceMouse", LineSetting::magellan_8n2_rtscts, true},
        ModelCase{"spaceball5000", "Spaceball 5000", LineSetting::magellan_8n2_rtscts, true},
        ModelCase{"spaceorb", "SpaceOrb 360", LineSetting::spaceorb_8n1_powered, false}),
    [](const testing::TestParamInfo<ModelCase>& param) {
      std::string model = param.param.model;
      std::erase(model, '-');
      return "m" + model;
    });

TEST(SerialSession, NothingMovesBeforeTheInitHasRezeroedTheDevice) {
  Bench bench("magellan", "");  // the generated tour moves from the start
  bench.run_until(4 * kSecond);
  ASSERT_FALSE(bench.events.empty());
  EXPECT_EQ(bench.events.front().kind, InputEvent::Kind::connected);
  EXPECT_FALSE(motion_states(bench.events).empty());
}

TEST(SerialSession, SpaceballThatResetsItselfIsInitialisedAgainWithoutAReset) {
  Bench bench("4000flx",
              "{\"t\":7.0,\"event\":\"self-reset\"}\n"
              "{\"t\":11.0,\"axes\":[500,0,0,0,0,0]}\n"
              "{\"t\":11.5,\"axes\":[0,0,0,0,0,0]}\n");
  bench.run_until(12 * kSecond);
  EXPECT_EQ(bench.of_kind(InputEvent::Kind::connected).size(), 1u);
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::disconnected).empty());
  const auto errors = bench.of_kind(InputEvent::Kind::error);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->message,
            "Spaceball 4000FLX on /dev/ttyTEST reset itself; initialising it again");
  EXPECT_EQ(count(bench.sent, "@"), 1u) << "only the probe resets (docs/protocols.md §1.6)";
  EXPECT_EQ(motion_states(bench.events), (std::vector<Axes>{{500, 0, 0, 0, 0, 0}, {}}));
}

TEST(SerialSession, MagellanThatResetsItselfSilentlyIsFoundOutAndInitialisedAgain) {
  // The reset falls between two keep-alive queries (every 3 s from 4.4 s), so the next one
  // finds the device awake but out of 3D mode.
  Bench bench("magellan",
              "{\"t\":8.0,\"event\":\"self-reset\"}\n"
              "{\"t\":14.0,\"axes\":[0,250,0,0,0,0]}\n"
              "{\"t\":14.5,\"axes\":[0,0,0,0,0,0]}\n");
  bench.run_until(15 * kSecond);
  const auto errors = bench.of_kind(InputEvent::Kind::error);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->message,
            "Magellan/SpaceMouse on /dev/ttyTEST left 3D mode (it reset itself); initialising it "
            "again");
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::disconnected).empty());
  EXPECT_EQ(motion_states(bench.events), (std::vector<Axes>{{0, 250, 0, 0, 0, 0}, {}}));
}

TEST(SerialSession, SpaceOrbThatResetsItselfIsInitialisedAgain) {
  Bench bench("spaceorb",
              "{\"t\":7.0,\"event\":\"self-reset\"}\n"
              "{\"t\":10.0,\"axes\":[0,0,-200,0,0,0]}\n"
              "{\"t\":10.5,\"axes\":[0,0,0,0,0,0]}\n");
  bench.run_until(11 * kSecond);
  const auto errors = bench.of_kind(InputEvent::Kind::error);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->message, "SpaceOrb 360 on /dev/ttyTEST reset itself; initialising it again");
  // spaceorb_init_command 0 is `?`: sent by the first init and again after the reset.
  EXPECT_GE(count(bench.sent, "?\r"), 2u);
  EXPECT_EQ(motion_states(bench.events), (std::vector<Axes>{{0, 0, -200, 0, 0, 0}, {}}));
}

TEST(SerialSession, DeviceSwitchedOffIsReportedGoneWithItsButtonReleasedAndFoundAgain) {
  Bench bench("4000flx",
              "{\"t\":6.0,\"buttons\":1}\n"
              "{\"t\":7.0,\"event\":\"power-off\"}\n"
              "{\"t\":14.0,\"buttons\":0}\n"
              "{\"t\":15.0,\"event\":\"power-on\"}\n"
              "{\"t\":24.0,\"axes\":[0,0,0,0,700,0]}\n"
              "{\"t\":24.5,\"axes\":[0,0,0,0,0,0]}\n");
  bench.run_until(25 * kSecond);

  std::vector<InputEvent::Kind> kinds;
  for (const InputEvent& event : bench.events) {
    if (event.kind != InputEvent::Kind::motion) kinds.push_back(event.kind);
  }
  EXPECT_EQ(kinds,
            (std::vector<InputEvent::Kind>{
                InputEvent::Kind::connected, InputEvent::Kind::buttons, InputEvent::Kind::buttons,
                InputEvent::Kind::disconnected, InputEvent::Kind::connected}));
  EXPECT_EQ(button_masks(bench.events), (std::vector<std::uint32_t>{1, 0}))
      << "the held button is released when the device goes";
  const auto disconnected = bench.of_kind(InputEvent::Kind::disconnected);
  ASSERT_EQ(disconnected.size(), 1u);
  EXPECT_EQ(disconnected[0]->device, "Spaceball 4000FLX on /dev/ttyTEST");
  EXPECT_EQ(disconnected[0]->message, "no answer for 3 s; searching again");
  // The last packet was the answer to the press at 6 s: polled from 7 s on, gone at 9 s
  // (docs/protocols.md §8.5).
  const auto gone_at = disconnected[0]->time - at(0);
  EXPECT_GE(gone_at, std::chrono::seconds(6 + 3));
  EXPECT_LT(gone_at, std::chrono::milliseconds(6000 + 3000 + 100));
  EXPECT_EQ(motion_states(bench.events), (std::vector<Axes>{{0, 0, 0, 0, 700, 0}, {}}));
}

// docs/protocols.md §8.5: a device switched off while its cap is pushed is reported at rest three
// of its data periods after its last byte (the periods the project's init sets: §1.6 `P@r@r`,
// §2.7 `pAA`, §3.6 `P`), and still counted gone 3 s after it.
struct SilentWhileMoving {
  const char* model;
  Micros period;
};

void PrintTo(const SilentWhileMoving& silent, std::ostream* out) {
  *out << silent.model;
}

class SilentWhileMovingDevice : public testing::TestWithParam<SilentWhileMoving> {};

TEST_P(SilentWhileMovingDevice, IsReportedAtRestAfterThreeDataPeriodsAndGoneAfterThreeSeconds) {
  Bench bench(GetParam().model,
              "{\"t\":6.0,\"axes\":[300,0,0,0,0,0]}\n"
              "{\"t\":7.0,\"event\":\"power-off\"}\n");
  bench.run_until(7 * kSecond);
  EXPECT_EQ(motion_states(bench.events), (std::vector<Axes>{{300, 0, 0, 0, 0, 0}}));
  const Micros last_byte_at = bench.last_byte_at;
  ASSERT_GT(last_byte_at, 6 * kSecond);
  bench.run_until(11 * kSecond);

  EXPECT_EQ(motion_states(bench.events), (std::vector<Axes>{{300, 0, 0, 0, 0, 0}, {}}));
  const auto motion = bench.of_kind(InputEvent::Kind::motion);
  ASSERT_FALSE(motion.empty());
  const Micros expected = last_byte_at + 3 * GetParam().period;
  EXPECT_EQ(motion.back()->time, at(expected)) << "the bench steps every millisecond";
  const auto disconnected = bench.of_kind(InputEvent::Kind::disconnected);
  ASSERT_EQ(disconnected.size(), 1u);
  EXPECT_EQ(disconnected[0]->time, at(last_byte_at + 3 * kSecond));
}

INSTANTIATE_TEST_SUITE_P(Emulator, SilentWhileMovingDevice,
                         testing::Values(SilentWhileMoving{"2003", 50 * kMillisecond},
                                         SilentWhileMoving{"3003", 50 * kMillisecond},
                                         SilentWhileMoving{"magellan", 40 * kMillisecond},
                                         SilentWhileMoving{"magellan-turbo", 40 * kMillisecond},
                                         SilentWhileMoving{"spaceball5000", 40 * kMillisecond},
                                         SilentWhileMoving{"spaceorb", 33 * kMillisecond}));

TEST(SerialSession, QuietDeviceAtRestIsAskedAndStaysConnected) {
  Bench bench("2003", kStill);
  bench.run_until(20 * kSecond);
  EXPECT_EQ(bench.of_kind(InputEvent::Kind::connected).size(), 1u);
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::disconnected).empty());
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::buttons).empty())
      << "the keep-alive's key packets change nothing, so they report nothing";
  // About every 3 s of silence once initialised: at least four in 20 s.
  EXPECT_GE(count(bench.sent, "k\r"), 1u + 5u) << "the init's own `k`, then the keep-alive's";
}

// docs/protocols.md §8.5: each family at rest, as the presence rule treats it.
struct AtRest {
  const char* model;
  const char* poll;  // what the device is asked once a second after 1 s of silence
};

void PrintTo(const AtRest& rest, std::ostream* out) {
  *out << rest.model;
}

class DeviceAtRest : public testing::TestWithParam<AtRest> {};

TEST_P(DeviceAtRest, IsPolledOnlyIfItCannotSayItIsThereAndStaysConnected) {
  Bench bench(GetParam().model, kStill);
  bench.run_until(10 * kSecond);
  ASSERT_TRUE(bench.session.connected());
  const std::size_t polls_before = count(bench.sent, GetParam().poll);
  bench.run_until(20 * kSecond);
  EXPECT_EQ(bench.of_kind(InputEvent::Kind::connected).size(), 1u);
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::disconnected).empty());
  const std::size_t polls = count(bench.sent, GetParam().poll) - polls_before;
  EXPECT_GE(polls, 9u) << "about one a second over 10 s of rest";
  EXPECT_LE(polls, 11u);
}

TEST(SerialSession, SpaceOrbAtRestIsNeverAskedAndStaysConnectedByItsOwnK) {
  Bench bench("spaceorb", kStill);
  bench.run_until(10 * kSecond);
  ASSERT_TRUE(bench.session.connected());
  const std::size_t sent_before = bench.sent.size();
  bench.run_until(20 * kSecond);
  EXPECT_EQ(bench.sent.size(), sent_before)
      << "the SpaceOrb was sent " << testing::PrintToString(bench.sent.substr(sent_before));
  EXPECT_TRUE(bench.of_kind(InputEvent::Kind::disconnected).empty());
}

INSTANTIATE_TEST_SUITE_P(Emulator, DeviceAtRest,
                         testing::Values(AtRest{"3003", "k\r"}, AtRest{"magellan", "mQ\r"}),
                         [](const testing::TestParamInfo<AtRest>& param) {
                           std::string model = param.param.model;
                           return "m" + model;
                         });

TEST(SerialSession, NothingOnThePortIsReportedOnceAndProbedLessAndLessOften) {
  SerialSession session(kPort, false);
  std::vector<InputEvent> events;
  std::vector<PortAction> actions;
  std::string sent;
  session.start(at(0));
  for (Micros now = 0; now <= 40 * kSecond; now += kMillisecond) {
    session.update(at(now), actions, events);
    for (const PortAction& action : actions)
      sent += action.bytes;
    actions.clear();
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, InputEvent::Kind::error);
  EXPECT_EQ(events[0].message,
            "no Spaceball, Magellan or SpaceOrb answers on /dev/ttyTEST; still trying");
  // Rounds of 5.5 s with pauses of 1, 2, 4 and 8 s: five in 40 s (seven without the back-off).
  EXPECT_EQ(count(sent, "@RESET"), 5u);
}

TEST(SerialSession, AFloodOfMalformedPacketsIsReportedOnceASecondWithTheCountNotShown) {
  Bench bench("4000flx", kStill);
  bench.run_until(5 * kSecond);
  ASSERT_TRUE(bench.session.connected());
  bench.events.clear();
  std::string flood;
  for (int i = 0; i < 1000; ++i)
    flood += "K@^x\r";  // a bad escape each (docs/protocols.md §8.2)
  bench.session.receive(flood, at(bench.now), bench.events);
  ASSERT_EQ(bench.events.size(), 1u) << "one report for the burst";
  EXPECT_EQ(bench.events[0].message,
            "Spaceball 4000FLX on /dev/ttyTEST: bad escape; packet dropped");
  bench.events.clear();
  bench.session.receive("K@^x\r", at(bench.now + kSecond), bench.events);
  ASSERT_EQ(bench.events.size(), 1u);
  EXPECT_EQ(bench.events[0].message,
            "Spaceball 4000FLX on /dev/ttyTEST: bad escape; packet dropped (and 999 more "
            "malformed packets since the last one shown)");
}

TEST(SerialSession, MalformedPacketIsOneErrorNamingThePortAndDecodingGoesOn) {
  Bench bench("4000flx", kStill);
  bench.run_until(5 * kSecond);
  ASSERT_TRUE(bench.session.connected());
  bench.events.clear();
  // docs/protocols.md §8.2: `^x` is a bad escape; the D packet after the CR decodes normally.
  const std::string garbled = "K@^x\r";
  const std::string motion = {'D',  0x00, 0x10, 0x00,   0x64,   '\xff', '\x38', 0x01,
                              0x2c, 0x00, 0x28, '\xff', '\xce', 0x00,   0x3c,   '\r'};
  bench.session.receive(garbled + motion, at(bench.now), bench.events);
  ASSERT_EQ(bench.events.size(), 2u);
  EXPECT_EQ(bench.events[0].kind, InputEvent::Kind::error);
  EXPECT_EQ(bench.events[0].message,
            "Spaceball 4000FLX on /dev/ttyTEST: bad escape; packet dropped");
  EXPECT_EQ(bench.events[1].kind, InputEvent::Kind::motion);
  EXPECT_EQ(bench.events[1].axes, (Axes{100, -200, 300, 40, -50, 60}));
}

TEST(SerialSession, LostPortReleasesWhatWasHeldAndNamesTheReason) {
  Bench bench("4000flx", "{\"t\":4.0,\"axes\":[10,0,0,0,0,0]}\n");
  bench.run_until(5 * kSecond);
  ASSERT_TRUE(bench.session.connected());
  bench.events.clear();
  bench.session.port_lost("the port hung up (device unplugged?)", at(bench.now), bench.events);
  ASSERT_EQ(bench.events.size(), 2u);
  EXPECT_EQ(bench.events[0].kind, InputEvent::Kind::motion);
  EXPECT_EQ(bench.events[0].axes, Axes{});
  EXPECT_EQ(bench.events[1].kind, InputEvent::Kind::disconnected);
  EXPECT_EQ(bench.events[1].device, "Spaceball 4000FLX on /dev/ttyTEST");
  EXPECT_EQ(bench.events[1].message, "the port hung up (device unplugged?)");
  EXPECT_FALSE(bench.session.connected());
}

}  // namespace
}  // namespace ballmouse::input
