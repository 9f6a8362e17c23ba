// The emulated SpaceOrb 360 against the SpaceOrb decoder, in simulated time
// (docs/protocols.md §3, §10): what a host sees after power-up, while the ball is pushed and
// released, and in answer to every documented command.
#include "host/emulator/spaceorb_device.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "protocol/spaceorb_commands.h"
#include "protocol/spaceorb_decoder.h"

namespace ballmouse::emulator {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Axes = std::array<std::int16_t, kAxisCount>;

constexpr Micros kStep = kMillisecond;
constexpr Micros kAwake = SpaceOrbDevice::kBannerDelay + kStep;

struct Decoded {
  Event event;
  std::string text;  // copied: Event::text dangles after the next call into the decoder
  Micros at;
};

// Each packet as sent, with the time it came out.
struct Packet {
  Bytes bytes;
  Micros at;
};

// The host side: a serial port read every millisecond into the decoder.
class SpaceOrbHost {
 public:
  SpaceOrbHost() : device_(make_spaceorb_device("spaceorb")) {}

  void power_on() { device_->power_on(now_); }
  void power_off() { device_->power_off(now_); }
  void self_reset() { device_->self_reset(now_); }

  void set_state(const Axes& raw, std::uint16_t buttons = 0) {
    PhysicalState state;
    state.raw = raw;
    state.buttons = buttons;
    device_->set_state(state, now_);
    read();
  }

  void send(const Bytes& bytes) {
    for (const std::uint8_t byte : bytes)
      device_->receive(byte, now_);
    read();
  }

  // What the project sends once a SpaceOrb is detected.
  void send_init_sequence() {
    std::array<std::uint8_t, 16> command{};
    for (std::uint8_t index = 0;; ++index) {
      const std::size_t length = spaceorb_init_command(index, command.data(), command.size());
      if (length == 0) return;
      send(Bytes(command.begin(), command.begin() + length));
    }
  }

  void run_for(Micros duration) {
    for (const Micros end = now_ + duration; now_ < end;) {
      now_ += kStep;
      device_->advance(now_);
      read();
    }
  }

  // Starts listening afresh, as a host that opens the port late.
  void forget() {
    decoder_.reset();
    events_.clear();
    packets_.clear();
  }

  std::vector<Decoded> events_of(EventType type) const {
    std::vector<Decoded> matching;
    for (const Decoded& decoded : events_) {
      if (decoded.event.type == type) matching.push_back(decoded);
    }
    return matching;
  }

  std::vector<Packet> packets_with(std::uint8_t header) const {
    std::vector<Packet> matching;
    for (const Packet& packet : packets_) {
      if (packet.bytes.front() == header) matching.push_back(packet);
    }
    return matching;
  }

  void clear() {
    events_.clear();
    packets_.clear();
  }

  const std::vector<Decoded>& events() const { return events_; }
  const std::vector<Packet>& packets() const { return packets_; }
  const SpaceOrbDecoder& decoder() const { return decoder_; }
  Micros now() const { return now_; }

 private:
  void read() {
    for (const char c : device_->take_output()) {
      const auto byte = static_cast<std::uint8_t>(c);
      // 3.2: a byte with bit 7 clear starts a packet.
      if ((byte & 0x80) == 0 || packets_.empty()) packets_.push_back({{}, now_});
      packets_.back().bytes.push_back(byte);

      EventBuffer out;
      decoder_.feed(byte, out);
      for (std::uint8_t i = 0; i < out.count; ++i) {
        const Event& event = out.events[i];
        std::string text;
        if (event.text) text.assign(reinterpret_cast<const char*>(event.text), event.text_length);
        events_.push_back({event, text, now_});
      }
    }
  }

  std::unique_ptr<Device> device_;
  SpaceOrbDecoder decoder_;
  Micros now_ = 0;
  std::vector<Decoded> events_;
  std::vector<Packet> packets_;
};

Bytes period_command(std::uint16_t period_ms) {
  std::array<std::uint8_t, 8> out{};
  return Bytes(out.begin(),
               out.begin() + spaceorb_encode_period(period_ms, out.data(), out.size()));
}

Bytes null_region_command(std::uint8_t value) {
  std::array<std::uint8_t, 8> out{};
  return Bytes(out.begin(),
               out.begin() + spaceorb_encode_null_region(value, out.data(), out.size()));
}

template <typename Encode>
Bytes query(Encode encode) {
  std::array<std::uint8_t, 8> out{};
  return Bytes(out.begin(), out.begin() + encode(out.data(), out.size()));
}

Axes raw_of(const Event& event) {
  Axes raw;
  for (int i = 0; i < kAxisCount; ++i)
    raw[i] = event.raw[i];
  return raw;
}

Axes axes_of(const Event& event) {
  Axes axes;
  for (int i = 0; i < kAxisCount; ++i)
    axes[i] = event.axes[i];
  return axes;
}

std::size_t zero_motions(const std::vector<Decoded>& motions) {
  std::size_t count = 0;
  for (const Decoded& motion : motions)
    count += raw_of(motion.event) == Axes{} ? 1 : 0;
  return count;
}

// A host that has seen the power-up banner and sent the init sequence.
void start(SpaceOrbHost& host) {
  host.power_on();
  host.run_for(kAwake);
  host.send_init_sequence();
  host.run_for(10 * kMillisecond);
  host.clear();
}

TEST(SpaceOrbDevice, FactoryMakesOnlyTheSpaceOrb) {
  const auto device = make_spaceorb_device("spaceorb");
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->short_name(), "spaceorb");
  EXPECT_EQ(device->family(), Family::spaceorb);
  EXPECT_EQ(device->line_settings(), LineSettings::spaceorb_8n1_dtr_rts);
  EXPECT_EQ(make_spaceorb_device("magellan"), nullptr);
  EXPECT_EQ(make_spaceorb_device("avenger"), nullptr);
}

TEST(SpaceOrbDevice, PowerUpBannerComesAfterAShortDelayAndNamesTheModel) {
  SpaceOrbHost host;
  host.power_on();
  host.run_for(SpaceOrbDevice::kBannerDelay - kStep);
  EXPECT_TRUE(host.packets().empty());

  host.run_for(2 * kStep);
  // The CR terminator after the banner completes it at once (3.2).
  const auto& events = host.events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.type, EventType::reset);
  EXPECT_EQ(events[1].event.type, EventType::device);
  EXPECT_EQ(events[1].event.device.model, Model::spaceorb360);
  EXPECT_STREQ(events[1].event.device.firmware, "4.34");
  EXPECT_EQ(events[1].text, "Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996");
  // 3.3: the banner text goes out with bit 7 set.
  const auto banners = host.packets_with('R');
  ASSERT_EQ(banners.size(), 1u);
  for (std::size_t i = 1; i < banners[0].bytes.size(); ++i)
    EXPECT_NE(banners[0].bytes[i] & 0x80, 0);
  EXPECT_EQ(host.decoder().stats().errors, 0u);
}

TEST(SpaceOrbDevice, InfoQueryIdentifiesADeviceWhoseBannerWasMissed) {
  SpaceOrbHost host;
  host.power_on();
  host.run_for(2 * kSecond);
  host.forget();
  host.send_init_sequence();
  host.run_for(10 * kMillisecond);

  const auto devices = host.events_of(EventType::device);
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].event.device.model, Model::spaceorb360);
  EXPECT_STREQ(devices[0].event.device.firmware, "4.34");
  EXPECT_EQ(devices[0].text, "1 Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996");
  const auto echoes = host.events_of(EventType::echo);
  ASSERT_EQ(echoes.size(), 1u);
  EXPECT_EQ(echoes[0].text, "2 20.48N 0.5632Nm 8bit");
}

TEST(SpaceOrbDevice, NoMotionWhileTheBallIsAtRest) {
  SpaceOrbHost host;
  start(host);
  host.run_for(3 * kSecond);
  EXPECT_TRUE(host.events_of(EventType::motion).empty());
  EXPECT_EQ(host.decoder().stats().errors, 0u);
}

TEST(SpaceOrbDevice, MotionRoundTripsEveryPulse) {
  SpaceOrbHost host;
  start(host);
  const std::array<Axes, 3> states = {{
      {100, -200, 300, -400, 500, -511},
      {-512, 511, 3, -1, 1, 341},
      {0, 0, 7, 0, 0, 0},
  }};
  for (const Axes& raw : states) {
    host.clear();
    host.set_state(raw);
    host.run_for(kSecond);
    const auto motions = host.events_of(EventType::motion);
    // 3.6: one D per 33 ms pulse.
    ASSERT_GE(motions.size(), 29u);
    ASSERT_LE(motions.size(), 31u);
    for (const Decoded& motion : motions) {
      EXPECT_EQ(raw_of(motion.event), raw);
      EXPECT_EQ(axes_of(motion.event), raw);  // 5: the SpaceOrb frame is canonical as it is
    }
    for (std::size_t i = 1; i < motions.size(); ++i) {
      EXPECT_EQ(motions[i].at - motions[i - 1].at, 33 * kMillisecond);
    }
  }
  EXPECT_EQ(host.decoder().stats().errors, 0u);
}

TEST(SpaceOrbDevice, ValuesBeyondTenBitsAreClamped) {
  SpaceOrbHost host;
  start(host);
  host.set_state({600, -700, 32767, -32768, 512, -513});
  host.run_for(100 * kMillisecond);
  const auto motions = host.events_of(EventType::motion);
  ASSERT_FALSE(motions.empty());
  EXPECT_EQ(raw_of(motions.back().event), (Axes{511, -512, 511, -512, 511, -512}));
}

TEST(SpaceOrbDevice, ExactlyOneZeroPacketOnRelease) {
  SpaceOrbHost host;
  start(host);
  host.set_state({10, 0, 0, 0, 0, 0});
  host.run_for(200 * kMillisecond);
  host.clear();
  host.set_state({});
  host.run_for(3 * kSecond);
  const auto motions = host.events_of(EventType::motion);
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_EQ(raw_of(motions[0].event), Axes{});
  EXPECT_LE(motions[0].at, host.now() - 3 * kSecond + 33 * kMillisecond);
}

TEST(SpaceOrbDevice, BallRequestAtRestGivesOneMoreZeroPacket) {
  SpaceOrbHost host;
  start(host);
  host.send(query(spaceorb_encode_ball_request));
  host.run_for(2 * kSecond);
  const auto motions = host.events_of(EventType::motion);
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_EQ(zero_motions(motions), 1u);
}

TEST(SpaceOrbDevice, BallRequestWhileMovingAnswersAtOnce) {
  SpaceOrbHost host;
  start(host);
  host.send(period_command(0));
  host.set_state({1, 2, 3, 4, 5, 6});
  host.run_for(kSecond);
  EXPECT_TRUE(host.events_of(EventType::motion).empty());
  host.send(query(spaceorb_encode_ball_request));
  const auto motions = host.events_of(EventType::motion);
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_EQ(raw_of(motions[0].event), (Axes{1, 2, 3, 4, 5, 6}));
}

TEST(SpaceOrbDevice, ButtonChangesAreReportedAtOnceAndRepeatedInBallPackets) {
  SpaceOrbHost host;
  start(host);
  host.set_state({}, 0x41);  // button A and the rezero button
  auto buttons = host.events_of(EventType::buttons);
  ASSERT_EQ(buttons.size(), 1u);
  EXPECT_EQ(buttons[0].event.mask, 0x41);
  EXPECT_EQ(buttons[0].at, host.now());  // 3.3: a K on every change

  host.set_state({5, 0, 0, 0, 0, 0}, 0x41);
  host.run_for(200 * kMillisecond);
  const auto balls = host.packets_with('D');
  ASSERT_FALSE(balls.empty());
  for (const Packet& ball : balls)
    EXPECT_EQ(ball.bytes[1], 0x80 | 0x41);  // 3.4 step 5

  host.clear();
  host.set_state({5, 0, 0, 0, 0, 0}, 0x3F);  // buttons A-F
  host.set_state({5, 0, 0, 0, 0, 0}, 0);
  buttons = host.events_of(EventType::buttons);
  ASSERT_EQ(buttons.size(), 2u);
  EXPECT_EQ(buttons[0].event.mask, 0x3F);
  EXPECT_EQ(buttons[1].event.mask, 0);
  EXPECT_EQ(host.decoder().stats().errors, 0u);
}

TEST(SpaceOrbDevice, KeyPacketsComeEverySecondWithTheirPeriod) {
  SpaceOrbHost host;
  start(host);
  host.run_for(5 * kSecond);
  const auto keys = host.packets_with('K');
  ASSERT_EQ(keys.size(), 5u);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(keys[i].bytes.size(), 5u);
    EXPECT_EQ(keys[i].bytes[1], 0x80 | 100) << i;  // 3.3: ms/10 since the previous K
    if (i > 0) {
      EXPECT_EQ(keys[i].at - keys[i - 1].at, kSecond);
    }
  }
}

TEST(SpaceOrbDevice, KeyPeriodCountsFromThePreviousKey) {
  SpaceOrbHost host;
  start(host);
  host.run_for(2 * kSecond);
  const Micros last_key = host.packets_with('K').back().at;
  host.run_for(last_key + 300 * kMillisecond - host.now());
  host.clear();
  host.set_state({}, 0x01);
  const auto keys = host.packets_with('K');
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0].bytes[1], 0x80 | 30);
}

TEST(SpaceOrbDevice, PeriodCommandSetsThePulseAndZeroStopsSensing) {
  SpaceOrbHost host;
  start(host);
  host.send(period_command(100));
  host.set_state({1, 1, 1, 1, 1, 1});
  host.run_for(kSecond);
  auto motions = host.events_of(EventType::motion);
  ASSERT_EQ(motions.size(), 10u);
  for (std::size_t i = 1; i < motions.size(); ++i) {
    EXPECT_EQ(motions[i].at - motions[i - 1].at, 100 * kMillisecond);
  }

  host.send(period_command(0));
  host.clear();
  host.run_for(kSecond);
  EXPECT_TRUE(host.events_of(EventType::motion).empty());
  EXPECT_EQ(host.packets_with('K').size(), 1u);  // the device is still alive
}

TEST(SpaceOrbDevice, NullRegionIsAnsweredAndSet) {
  SpaceOrbHost host;
  start(host);
  host.send(query(spaceorb_encode_null_region_query));
  host.send(null_region_command(0x33));
  host.send(query(spaceorb_encode_null_region_query));
  host.run_for(kStep);
  const auto echoes = host.events_of(EventType::echo);
  ASSERT_EQ(echoes.size(), 3u);
  for (const Decoded& echo : echoes)
    EXPECT_EQ(echo.event.header, 'N');
  EXPECT_EQ(echoes[0].text, std::string(1, static_cast<char>(SpaceOrbDevice::kPowerUpNullRegion)));
  EXPECT_EQ(echoes[1].text, "\x33");
  EXPECT_EQ(echoes[2].text, "\x33");
}

TEST(SpaceOrbDevice, MalformedAndUnknownCommandsAreIgnored) {
  SpaceOrbHost host;
  start(host);
  host.send({'P', 0x80, '\r'});       // one data byte short
  host.send({'N', '\r'});             // no value
  host.send({'n', 0x81, '\r'});       // a query takes no data
  host.send({'x', '\r', 'B', 0x81});  // not a command; no beeper (3.6)
  host.send({'P', 0x80, 'd', '\r'});  // a header restarts the command: this is `d`
  host.set_state({2, 0, 0, 0, 0, 0});
  host.run_for(kSecond);
  EXPECT_TRUE(host.events_of(EventType::echo).empty());
  const auto motions = host.events_of(EventType::motion);
  ASSERT_EQ(motions.size(), 1u + 30u);  // the `d` answer, then the unchanged 33 ms pulse
  EXPECT_EQ(zero_motions(motions), 1u);
}

TEST(SpaceOrbDevice, SelfResetSendsTheBannerAndRestoresTheDefaults) {
  SpaceOrbHost host;
  start(host);
  host.send(period_command(200));
  host.send(null_region_command(0x55));
  host.set_state({9, 0, 0, 0, 0, 0});
  host.run_for(kSecond);
  host.clear();

  host.self_reset();
  host.run_for(kSecond);
  const auto& events = host.events();
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events[0].event.type, EventType::reset);
  EXPECT_EQ(events[1].event.type, EventType::device);
  EXPECT_EQ(events[1].event.device.model, Model::spaceorb360);
  // No set-up is needed: motion goes on at the default 33 ms pulse.
  const auto motions = host.events_of(EventType::motion);
  ASSERT_GE(motions.size(), 29u);
  EXPECT_EQ(motions[1].at - motions[0].at, 33 * kMillisecond);
  EXPECT_EQ(raw_of(motions.back().event), (Axes{9, 0, 0, 0, 0, 0}));

  host.clear();
  host.send(query(spaceorb_encode_null_region_query));
  const auto echoes = host.events_of(EventType::echo);
  ASSERT_EQ(echoes.size(), 1u);
  EXPECT_EQ(echoes[0].text, std::string(1, static_cast<char>(SpaceOrbDevice::kPowerUpNullRegion)));
}

TEST(SpaceOrbDevice, PoweredOffDeviceIsSilentAndDeaf) {
  SpaceOrbHost host;
  start(host);
  host.power_off();
  host.set_state({3, 0, 0, 0, 0, 0}, 0x01);
  host.send(query(spaceorb_encode_info_query));
  host.run_for(3 * kSecond);
  EXPECT_TRUE(host.packets().empty());
  EXPECT_TRUE(host.events().empty());

  host.power_on();
  host.send(query(spaceorb_encode_info_query));  // still starting up: not heard
  host.run_for(kAwake);
  host.run_for(kSecond);
  EXPECT_EQ(host.packets_with('R').size(), 1u);
  EXPECT_TRUE(host.packets_with('!').empty());
  EXPECT_EQ(host.events_of(EventType::reset).size(), 1u);
}

}  // namespace
}  // namespace ballmouse::emulator
