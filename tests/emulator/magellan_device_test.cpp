// The emulated Magellan-family devices, driven in simulated time by a small host that sends the
// recommended init (protocol/magellan_commands.h) and decodes everything with MagellanDecoder.
// Behaviour per docs/protocols.md §2.3 to §2.7 and §10.
#include "host/emulator/magellan_device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "protocol/magellan_commands.h"
#include "protocol/magellan_decoder.h"
#include "protocol/magellan_wire.h"

namespace ballmouse::emulator {
namespace {

using Axes = std::array<std::int16_t, kAxisCount>;

struct Received {
  Event event;
  std::string text;
  Micros at;
};

constexpr Micros kPacing = kMillisecond;  // 2.1: one character per ms

class SimulatedHost {
 public:
  explicit SimulatedHost(std::string_view model) : device_(make_magellan_device(model)) {}

  Device& device() { return *device_; }
  Micros now() const { return now_; }

  void power_on_and_wait() {
    device_->power_on(now_);
    run_for(MagellanDevice::kStartupDelay + 100 * kMillisecond);
  }

  void run_for(Micros duration) {
    for (const Micros end = now_ + duration; now_ < end;) {
      now_ += kMillisecond;
      device_->advance(now_);
      pump();
    }
  }

  void send(std::string_view bytes) {
    for (const char byte : bytes) {
      now_ += kPacing;
      device_->advance(now_);
      device_->receive(static_cast<std::uint8_t>(byte), now_);
      pump();
    }
  }

  // Sends a command and gives the device time to answer it.
  template <typename Encoder>
  void command(Encoder encode) {
    std::array<std::uint8_t, 16> bytes{};
    const std::size_t length = encode(bytes.data(), bytes.size());
    ASSERT_GT(length, 0u);
    send({reinterpret_cast<const char*>(bytes.data()), length});
    run_for(20 * kMillisecond);
  }

  void initialise(bool compressed) {
    for (std::uint8_t index = 0;; ++index) {
      std::array<std::uint8_t, 16> bytes{};
      const std::size_t length =
          magellan_init_command(compressed, index, bytes.data(), bytes.size());
      if (length == 0) return;
      send({reinterpret_cast<const char*>(bytes.data()), length});
      run_for(20 * kMillisecond);
    }
  }

  void set_state(const Axes& raw, std::uint16_t buttons = 0) {
    PhysicalState state;
    std::copy(raw.begin(), raw.end(), state.raw.begin());
    state.buttons = buttons;
    device_->set_state(state, now_);
    pump();
  }

  std::vector<Received> take_events() { return std::exchange(events_, {}); }
  std::string take_bytes() { return std::exchange(bytes_, {}); }

 private:
  void pump() {
    const std::string output = device_->take_output();
    bytes_ += output;
    for (const char byte : output) {
      EventBuffer out;
      decoder_.feed(static_cast<std::uint8_t>(byte), out);
      for (std::uint8_t i = 0; i < out.count; ++i) {
        const Event& event = out.events[i];
        std::string text;
        if (event.text != nullptr) {
          text.assign(reinterpret_cast<const char*>(event.text), event.text_length);
        }
        events_.push_back({event, text, now_});
      }
    }
  }

  std::unique_ptr<Device> device_;
  MagellanDecoder decoder_;
  Micros now_ = 0;
  std::vector<Received> events_;
  std::string bytes_;
};

std::vector<Received> of_type(const std::vector<Received>& events, EventType type) {
  std::vector<Received> selected;
  std::copy_if(events.begin(), events.end(), std::back_inserter(selected),
               [type](const Received& received) { return received.event.type == type; });
  return selected;
}

Axes raw_of(const Event& event) {
  Axes axes;
  std::copy(std::begin(event.raw), std::end(event.raw), axes.begin());
  return axes;
}

Axes axes_of(const Event& event) {
  Axes axes;
  std::copy(std::begin(event.axes), std::end(event.axes), axes.begin());
  return axes;
}

// 5: the default canonical frame of the family is [X, Y, -Z, A, B, -C].
Axes canonical(const Axes& raw) {
  return {raw[0], raw[1], saturating_negate(raw[2]), raw[3], raw[4], saturating_negate(raw[5])};
}

constexpr Axes kPush = {100, -200, 300, -40, 50, -60};

struct ModelCase {
  std::string_view short_name;
  bool compressed_init;
  Model model;
  std::string_view firmware;
  std::size_t motion_bytes;  // d packet on the wire, CR included
};

void PrintTo(const ModelCase& model, std::ostream* out) {
  *out << model.short_name;
}

class MagellanModels : public testing::TestWithParam<ModelCase> {};

TEST_P(MagellanModels, InitIsAnsweredByVersionEchoesAndKeys) {
  const ModelCase& model = GetParam();
  SimulatedHost host(model.short_name);
  host.power_on_and_wait();
  host.initialise(model.compressed_init);
  const auto events = host.take_events();
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[0].event.type, EventType::device);
  EXPECT_EQ(events[0].event.device.family, Family::magellan);
  EXPECT_EQ(events[0].event.device.model, model.model);
  EXPECT_EQ(std::string_view(events[0].event.device.firmware), model.firmware);
  const std::string_view config = model.compressed_init ? "33" : "3B";
  const std::pair<char, std::string_view> echoes[] = {
      {'m', "3"}, {'c', config}, {'p', "AA"}, {'n', "H"}, {'z', ""}};
  for (std::size_t i = 0; i < std::size(echoes); ++i) {
    EXPECT_EQ(events[1 + i].event.type, EventType::echo) << i;
    EXPECT_EQ(events[1 + i].event.header, echoes[i].first) << i;
    EXPECT_EQ(events[1 + i].text, echoes[i].second) << i;
  }
  EXPECT_EQ(events[6].event.type, EventType::buttons);
  EXPECT_EQ(events[6].event.mask, 0);
}

TEST_P(MagellanModels, MotionRoundTripsAndReleaseGivesExactlyOneZeroPacket) {
  const ModelCase& model = GetParam();
  SimulatedHost host(model.short_name);
  host.power_on_and_wait();
  host.initialise(model.compressed_init);
  host.take_events();
  host.take_bytes();

  host.set_state(kPush);
  host.run_for(30 * kMillisecond);
  const auto pushed = host.take_events();
  ASSERT_EQ(pushed.size(), 1u);
  EXPECT_EQ(pushed[0].event.type, EventType::motion);
  EXPECT_EQ(raw_of(pushed[0].event), kPush);
  EXPECT_EQ(axes_of(pushed[0].event), canonical(kPush));
  EXPECT_EQ(host.take_bytes().size(), model.motion_bytes);

  host.set_state({});
  host.run_for(2 * kSecond);
  const auto released = host.take_events();
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].event.type, EventType::motion);
  EXPECT_EQ(raw_of(released[0].event), Axes{});
}

TEST_P(MagellanModels, NothingIsSentUnaskedAtPowerUp) {
  SimulatedHost host(GetParam().short_name);
  host.power_on_and_wait();
  host.set_state(kPush);
  host.run_for(2 * kSecond);
  EXPECT_EQ(host.take_bytes(), "");
}

TEST_P(MagellanModels, NoMotionUntilTheModeCommand) {
  SimulatedHost host(GetParam().short_name);
  host.power_on_and_wait();
  host.set_state(kPush);
  host.run_for(kSecond);
  host.command([](auto out, auto capacity) { return magellan_encode_period(1, 1, out, capacity); });
  host.run_for(kSecond);
  EXPECT_TRUE(of_type(host.take_events(), EventType::motion).empty());

  host.command([](auto out, auto capacity) { return magellan_encode_mode(3, out, capacity); });
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(raw_of(motion[0].event), kPush);
}

TEST_P(MagellanModels, SelfResetFallsSilentUntilReinitialised) {
  const ModelCase& model = GetParam();
  SimulatedHost host(model.short_name);
  host.power_on_and_wait();
  host.initialise(model.compressed_init);
  host.device().self_reset(host.now());
  host.run_for(MagellanDevice::kStartupDelay + 100 * kMillisecond);
  host.take_events();
  host.set_state(kPush);
  host.run_for(2 * kSecond);
  EXPECT_TRUE(host.take_events().empty());

  host.initialise(model.compressed_init);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(raw_of(motion[0].event), kPush);
}

TEST_P(MagellanModels, KeysRoundTripWithExtkeyOn) {
  const ModelCase& model = GetParam();
  SimulatedHost host(model.short_name);
  host.power_on_and_wait();
  host.initialise(model.compressed_init);
  host.take_events();
  // 6: keys 1-8 = bits 0-7, `*` 8, `+` 9, `-` 10.
  for (const std::uint16_t buttons :
       std::initializer_list<std::uint16_t>{0x001, 0x081, 0x100, 0x200, 0x400, 0x000}) {
    host.set_state({}, buttons);
    const auto events = host.take_events();
    ASSERT_EQ(events.size(), 1u) << buttons;
    EXPECT_EQ(events[0].event.type, EventType::buttons);
    EXPECT_EQ(events[0].event.mask, buttons);
  }
}

INSTANTIATE_TEST_SUITE_P(
    MagellanDevice, MagellanModels,
    testing::Values(ModelCase{"magellan", false, Model::magellan, "5.79", 26},
                    ModelCase{"magellan-turbo", true, Model::magellan, "5.49", 16},
                    ModelCase{"spaceball5000", true, Model::spaceball5000, "8.20", 16}),
    [](const testing::TestParamInfo<ModelCase>& param) {
      std::string name(param.param.short_name);
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

TEST(MagellanDevice, FactoryKnowsOnlyItsFamily) {
  for (const std::string_view name : {"magellan", "magellan-turbo", "spaceball5000"}) {
    const auto device = make_magellan_device(name);
    ASSERT_NE(device, nullptr) << name;
    EXPECT_EQ(device->short_name(), name);
    EXPECT_EQ(device->family(), Family::magellan);
    EXPECT_EQ(device->line_settings(), LineSettings::magellan_8n2_rtscts);
  }
  EXPECT_EQ(make_magellan_device("4000flx"), nullptr);
  EXPECT_EQ(make_magellan_device("spaceorb"), nullptr);
  EXPECT_EQ(make_magellan_device(""), nullptr);
}

TEST(MagellanDevice, VersionTextsAreTheDocumentedOnes) {
  // 2.6.
  const std::pair<std::string_view, std::string_view> texts[] = {
      {"magellan", "v  MAGELLAN  Version 5.79  by LOGITECH INC. 10/10/97\r"},
      {"magellan-turbo", "v MAGELLAN Version 5.49 by LOGITECH INC. 10/22/96\r"},
      {"spaceball5000", "v SPACEBALL Version 8.20 3Dconnexion\r"}};
  for (const auto& [name, text] : texts) {
    SimulatedHost host(name);
    host.power_on_and_wait();
    host.command(magellan_encode_version_query);
    EXPECT_EQ(host.take_bytes(), text) << name;
  }
}

TEST(MagellanDevice, CommandsSentBeforeStartUpAreLost) {
  SimulatedHost host("magellan");
  host.device().power_on(host.now());
  host.command(magellan_encode_version_query);
  EXPECT_EQ(host.take_bytes(), "");
  host.run_for(MagellanDevice::kStartupDelay);
  host.command(magellan_encode_version_query);
  EXPECT_EQ(of_type(host.take_events(), EventType::device).size(), 1u);
}

TEST(MagellanDevice, PowerOffSilencesAndForgets) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.initialise(false);
  host.set_state(kPush, 0x001);
  host.run_for(100 * kMillisecond);
  host.device().power_off(host.now());
  host.take_bytes();
  host.command(magellan_encode_version_query);
  host.set_state({}, 0);
  host.run_for(kSecond);
  EXPECT_EQ(host.take_bytes(), "");

  host.power_on_and_wait();
  host.command(magellan_encode_config_query);
  // Defaults again: mode 0, extkey and compress off.
  EXPECT_EQ(host.take_bytes(), "c00\r");
}

TEST(MagellanDevice, EveryCommandIsEchoedAsDocumented) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  // 2.3: the reply to each command, byte for byte.
  host.send("m3\rc3B\rpBB\rq00\rqGG\rnH\rb<\rf:\rl500\rz\r");
  host.run_for(20 * kMillisecond);
  EXPECT_EQ(host.take_bytes(), "m3\rc3B\rpBB\rq00\rqGG\rnH\rb\rf\rl500\rz\r");
}

TEST(MagellanDevice, QueriesReportTheSettings) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\rc3B\rp?B\rqGA\rnM\rlA00\r");
  host.take_bytes();
  host.send("mQ\rcQ\rpQ\rqQ\rnQ\rlQ\rkQ\r");
  host.run_for(20 * kMillisecond);
  EXPECT_EQ(host.take_bytes(), "m3\rc3B\rp?B\rqGA\rnM\rlA00\rk000\r");
}

TEST(MagellanDevice, IllegalCommandBytesAreAnsweredWithE1) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  // An unknown letter, an argument that is not a nibble character (`c32` of 2.7: 2 is `B`), a
  // character past the fixed length, and an undocumented `v` form.
  host.send("x\rc32\rm33\rvt\r");
  host.run_for(20 * kMillisecond);
  const auto events = host.take_events();
  ASSERT_EQ(events.size(), 4u);
  const std::uint16_t bytes[] = {'x', '2', '3', 't'};
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].event.type, EventType::error) << i;
    EXPECT_EQ(events[i].event.error, ErrorCode::illegal_command) << i;
    EXPECT_EQ(events[i].event.error_bits, bytes[i]) << i;
  }
}

TEST(MagellanDevice, ShortCommandWaitsForItsCharactersAndTheCarriageReturn) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("pA");
  host.run_for(100 * kMillisecond);
  host.send("A");
  host.run_for(100 * kMillisecond);
  EXPECT_EQ(host.take_bytes(), "");
  host.send("\r");
  EXPECT_EQ(host.take_bytes(), "pAA\r");
  // Cut short by a CR, a command is dropped without a reply; the next one is understood.
  host.send("p\rm3\r");
  EXPECT_EQ(host.take_bytes(), "m3\r");
}

TEST(MagellanDevice, ConstantDeflectionRepeatsAtTheMaxPeriod) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\rp?B\r");  // max 320 ms, min 60 ms
  host.set_state(kPush);
  host.run_for(1000 * kMillisecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 4u);
  for (std::size_t i = 1; i < motion.size(); ++i) {
    EXPECT_EQ(motion[i].at - motion[i - 1].at, 320 * kMillisecond) << i;
    EXPECT_EQ(raw_of(motion[i].event), kPush);
  }
}

TEST(MagellanDevice, ChangingValuesAreSentNoFasterThanTheMinPeriod) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\rp?B\r");
  for (std::int16_t step = 1; step <= 60; ++step) {
    host.set_state({step, 0, 0, 0, 0, 0});
    host.run_for(10 * kMillisecond);
  }
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_GE(motion.size(), 9u);
  for (std::size_t i = 1; i < motion.size(); ++i) {
    EXPECT_EQ(motion[i].at - motion[i - 1].at, 60 * kMillisecond) << i;
  }
}

TEST(MagellanDevice, PeriodNeverGoesBelowFortyMilliseconds) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\rp00\r");  // asks for 20 ms
  host.set_state(kPush);
  host.run_for(390 * kMillisecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 10u);
  for (std::size_t i = 1; i < motion.size(); ++i) {
    EXPECT_EQ(motion[i].at - motion[i - 1].at, 40 * kMillisecond) << i;
  }
}

TEST(MagellanDevice, DataQueryIsAnsweredOnceAfterTheMinPeriod) {
  // Mode 0 sends nothing by itself, so every `d` here answers a dQ.
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("pBB\r");  // 60 ms
  host.send("dQ\r");
  const Micros first_query_at = host.now();
  host.send("dQ\rdQ\r");  // the second of these is ignored
  host.run_for(kSecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 2u);
  EXPECT_EQ(motion[0].at, first_query_at);
  EXPECT_EQ(motion[1].at - motion[0].at, 60 * kMillisecond);
  // Translation and rotation are switched off in mode 0, so they read zero.
  EXPECT_EQ(raw_of(motion[0].event), Axes{});
}

TEST(MagellanDevice, DataQueryDuringDeflectionIsAnsweredBetweenPeriodicPackets) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\rp?B\r");  // max 320 ms, min 60 ms
  host.set_state(kPush);
  const Micros pushed_at = host.now();
  host.run_for(100 * kMillisecond);
  host.send("dQ\r");
  const Micros query_at = host.now();
  host.run_for(300 * kMillisecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 2u);
  EXPECT_EQ(motion[0].at, pushed_at);
  EXPECT_EQ(motion[1].at, query_at);
  EXPECT_EQ(raw_of(motion[1].event), kPush);
}

TEST(MagellanDevice, DataQueryAtRestGivesOneZeroPacket) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\r");
  host.take_events();
  host.send("dQ\r");
  host.run_for(kSecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(raw_of(motion[0].event), Axes{});
}

TEST(MagellanDevice, RezeroMakesThePositionTheRestAndSendsNothing) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\rpAA\r");
  host.set_state(kPush);
  host.run_for(100 * kMillisecond);
  host.take_events();
  host.send("z\r");
  host.run_for(kSecond);
  const auto after_rezero = host.take_events();
  ASSERT_EQ(after_rezero.size(), 1u);
  EXPECT_EQ(after_rezero[0].event.type, EventType::echo);

  host.set_state({110, -200, 300, -40, 50, -60});
  host.run_for(20 * kMillisecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(raw_of(motion[0].event), (Axes{10, 0, 0, 0, 0, 0}));
}

TEST(MagellanDevice, ModeBitsSwitchTranslationRotationAndDominantAxis) {
  struct Case {
    std::string_view mode;
    Axes raw;
  };
  // 2.3: switched-off values read zero; the dominant axis alone survives.
  for (const Case& c :
       {Case{"mB\r", {100, -200, 300, 0, 0, 0}}, Case{"mA\r", {0, 0, 0, -40, 50, -60}},
        Case{"m6\r", {0, 0, 300, 0, 0, 0}}, Case{"m5\r", {0, 0, 0, 0, 0, -60}}}) {
    SimulatedHost host("magellan");
    host.power_on_and_wait();
    host.send(c.mode);
    host.set_state(kPush);
    host.run_for(20 * kMillisecond);
    const auto motion = of_type(host.take_events(), EventType::motion);
    ASSERT_EQ(motion.size(), 1u) << c.mode;
    EXPECT_EQ(raw_of(motion[0].event), c.raw) << c.mode;
  }
}

TEST(MagellanDevice, ConfigSwitchesTheDataFormat) {
  SimulatedHost host("magellan-turbo");
  host.power_on_and_wait();
  host.send("m3\r");
  host.set_state(kPush);
  host.run_for(20 * kMillisecond);
  host.take_bytes();
  host.send("c30\r");
  host.set_state({1, 2, 3, 4, 5, 6});
  host.run_for(100 * kMillisecond);
  EXPECT_EQ(host.take_bytes().substr(0, 4 + 26), "c30\rdH00AH00BH003H00DH005H006\r");
  host.send("c33\r");
  host.set_state({});
  host.run_for(100 * kMillisecond);
  EXPECT_EQ(host.take_bytes(), "c33\rd\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xE0\x80\xA1\x80\r");
}

TEST(MagellanDevice, CompressedValuesSaturateAtTwelveBits) {
  SimulatedHost host("spaceball5000");
  host.power_on_and_wait();
  host.send("m3\r");
  host.set_state({5000, -5000, 2047, -2048, 0, 1});
  host.run_for(20 * kMillisecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(raw_of(motion[0].event), (Axes{2047, -2048, 2047, -2048, 0, 1}));
}

TEST(MagellanDevice, StandardFormatCarriesTheFullRange) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("m3\r");
  const Axes extremes = {32767, -32768, -32768, 1, -1, -32768};
  host.set_state(extremes);
  host.run_for(20 * kMillisecond);
  const auto motion = of_type(host.take_events(), EventType::motion);
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(raw_of(motion[0].event), extremes);
  EXPECT_EQ(axes_of(motion[0].event), (Axes{32767, -32768, 32767, 1, -1, 32767}));
}

TEST(MagellanDevice, ExtkeyOffReportsPlusAndMinusAsKeysSixAndSeven) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  // 2.5: extkey is off at power-up.
  host.set_state({}, 0x200);
  host.set_state({}, 0x400);
  host.set_state({}, 0x601);
  const auto buttons = of_type(host.take_events(), EventType::buttons);
  ASSERT_EQ(buttons.size(), 3u);
  EXPECT_EQ(buttons[0].event.mask, 0x020);
  EXPECT_EQ(buttons[1].event.mask, 0x040);
  EXPECT_EQ(buttons[2].event.mask, 0x061);
}

TEST(MagellanDevice, KeysTheModelLacksAreNeverReported) {
  // The Plus XT has 11 keys (2.5): no QuickTip; the Spaceball 5000 has 12.
  SimulatedHost magellan("magellan");
  magellan.power_on_and_wait();
  magellan.set_state({}, 0x800);
  EXPECT_EQ(magellan.take_bytes(), "");
  magellan.command(magellan_encode_key_query);
  EXPECT_EQ(magellan.take_bytes(), "k000\r");

  SimulatedHost spaceball("spaceball5000");
  spaceball.power_on_and_wait();
  spaceball.set_state({}, 0x800);
  EXPECT_EQ(spaceball.take_bytes(), "k00H\r");
}

TEST(MagellanDevice, KeyQueryReportsTheHeldKeys) {
  SimulatedHost host("magellan");
  host.power_on_and_wait();
  host.send("c3B\r");
  host.set_state({}, 0x109);
  host.take_bytes();
  host.command(magellan_encode_key_query);
  EXPECT_EQ(host.take_bytes(), "k90A\r");
}

}  // namespace
}  // namespace ballmouse::emulator
