// The emulated Spaceballs, end to end in simulated time: a small host built from the project's
// encoders resets, identifies and initialises each model (docs/protocols.md §1.6), and
// everything the device sends goes through the project's decoder. The behaviours checked are
// those of docs/protocols.md §1.4 to §1.7 and §10.
#include "host/emulator/spaceball_device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "protocol/spaceball_commands.h"
#include "protocol/spaceball_decoder.h"

namespace ballmouse::emulator {
namespace {

using Raw = std::array<std::int16_t, kAxisCount>;

struct Received {
  Micros at;
  Event event;
  std::string text;
};

// The host side: sends commands, steps time in 1 ms ticks, decodes what comes back.
class Host {
 public:
  explicit Host(std::unique_ptr<Device> device) : device_(std::move(device)) {}

  Device& device() { return *device_; }
  const SpaceballDecoder& decoder() const { return decoder_; }
  Micros now() const { return now_; }
  const std::string& wire() const { return wire_; }
  const std::vector<Received>& received() const { return received_; }

  void power_on() {
    device_->power_on(now_);
    collect();
  }

  void wait(Micros duration) {
    for (const Micros until = now_ + duration; now_ < until;) {
      now_ += kMillisecond;
      device_->advance(now_);
      collect();
    }
  }

  void send(std::string_view bytes) {
    for (const char byte : bytes)
      device_->receive(static_cast<std::uint8_t>(byte), now_);
    collect();
  }

  template <typename Encoder>
  void command(Encoder encoder) {
    std::uint8_t buffer[32];
    const std::size_t length = encoder(buffer, sizeof buffer);
    ASSERT_GT(length, 0u);
    send(std::string_view(reinterpret_cast<const char*>(buffer), length));
  }

  void set(const Raw& raw, std::uint16_t buttons = 0) {
    PhysicalState state;
    state.raw = raw;
    state.buttons = buttons;
    device_->set_state(state, now_);
    collect();
  }

  // Power-up, the prober's reset, the model query, then the init of 1.6 for the model the
  // decoder found, with a pause after each command as a host waiting for its echo would make.
  void initialise() {
    power_on();
    wait(3 * kSecond);
    command(spaceball_encode_probe_reset);
    wait(100 * kMillisecond);
    command(spaceball_encode_request_model);
    wait(100 * kMillisecond);
    const Model model = decoder_.device().model;
    for (std::uint8_t index = 0;; ++index) {
      std::uint8_t buffer[32];
      const std::size_t length = spaceball_init_command(model, index, buffer, sizeof buffer);
      if (length == 0) break;
      send(std::string_view(reinterpret_cast<const char*>(buffer), length));
      wait(30 * kMillisecond);
    }
    wait(200 * kMillisecond);
    mark();
  }

  // Forget what was received so far: later checks look at what follows.
  void mark() {
    received_.clear();
    wire_.clear();
  }

  std::vector<Received> of_type(EventType type) const {
    std::vector<Received> result;
    for (const Received& r : received_) {
      if (r.event.type == type) result.push_back(r);
    }
    return result;
  }

 private:
  void collect() {
    const std::string output = device_->take_output();
    wire_ += output;
    for (const char byte : output) {
      EventBuffer events;
      decoder_.feed(static_cast<std::uint8_t>(byte), events);
      for (std::uint8_t i = 0; i < events.count; ++i) {
        const Event& event = events.events[i];
        received_.push_back(
            {now_, event,
             std::string(reinterpret_cast<const char*>(event.text), event.text_length)});
      }
    }
  }

  std::unique_ptr<Device> device_;
  SpaceballDecoder decoder_;
  Micros now_ = 0;
  std::string wire_;
  std::vector<Received> received_;
};

Raw raw_of(const Event& event) {
  Raw raw;
  std::copy(event.raw, event.raw + kAxisCount, raw.begin());
  return raw;
}

Raw axes_of(const Event& event) {
  Raw axes;
  std::copy(event.axes, event.axes + kAxisCount, axes.begin());
  return axes;
}

struct ModelCase {
  const char* name;
  Model model;        // once identified
  Model provisional;  // from the `@2` firmware alone (7)
  const char* firmware;
  Micros start_up_delay;
  bool flx;
};

class EverySpaceball : public testing::TestWithParam<ModelCase> {
 protected:
  Host host_{make_spaceball_device(GetParam().name)};
};

TEST_P(EverySpaceball, PowerUpBannerComesAfterTheStartUpDelay) {
  const ModelCase& model = GetParam();
  host_.power_on();
  host_.wait(model.start_up_delay - kMillisecond);
  EXPECT_TRUE(host_.wire().empty());
  host_.wait(kMillisecond);
  // 1.4: XON then CR (alpha-3 adds LF), then the two banner lines.
  const std::string marker = model.flx ? "\x11\r" : "\x11\r\n";
  EXPECT_EQ(host_.wire().substr(0, marker.size()), marker);
  const auto& received = host_.received();
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0].event.type, EventType::reset);
  EXPECT_EQ(received[0].text, "1 Spaceball alive and well after a poweron reset.");
  EXPECT_EQ(received[1].event.type, EventType::device);
  EXPECT_STREQ(received[1].event.device.firmware, model.firmware);
  EXPECT_EQ(received[1].event.device.model, model.provisional);
}

TEST_P(EverySpaceball, CommandsBeforeTheBannerAreIgnored) {
  host_.power_on();
  host_.wait(500 * kMillisecond);
  host_.command(spaceball_encode_probe_reset);
  host_.wait(3 * kSecond);
  // Only the power-up banner: the early reset was never seen.
  EXPECT_EQ(host_.of_type(EventType::reset).size(), 1u);
  EXPECT_EQ(host_.wire().find('\x13'), std::string::npos);
}

TEST_P(EverySpaceball, ResetAnswersWithXoffAndTheBannerAtOnce) {
  host_.power_on();
  host_.wait(3 * kSecond);
  host_.mark();
  const Model model = GetParam().model;
  host_.command(
      [model](std::uint8_t* out, std::size_t n) { return spaceball_encode_reset(model, out, n); });
  // 1.5: XOFF, then the same sequence without the delay.
  EXPECT_EQ(host_.wire()[0], '\x13');
  const auto& received = host_.received();
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0].event.type, EventType::reset);
  EXPECT_EQ(received[0].text, "1 Spaceball alive and well after a software reset.");
  EXPECT_EQ(received[1].event.type, EventType::device);
  EXPECT_STREQ(received[1].event.device.firmware, GetParam().firmware);
}

TEST_P(EverySpaceball, InitIdentifiesTheModel) {
  host_.initialise();
  EXPECT_EQ(host_.decoder().device().model, GetParam().model);
  EXPECT_STREQ(host_.decoder().device().firmware, GetParam().firmware);
  EXPECT_EQ(host_.decoder().stats().errors, 0u);
}

TEST_P(EverySpaceball, NoMotionBeforeTheModeCommand) {
  host_.power_on();
  host_.wait(3 * kSecond);
  host_.command(spaceball_encode_probe_reset);
  host_.set({500, 0, 0, 0, 0, 0});
  host_.wait(2 * kSecond);
  EXPECT_TRUE(host_.of_type(EventType::motion).empty());
}

TEST_P(EverySpaceball, MotionRoundTripWithOneZeroPacketAtRelease) {
  host_.initialise();
  const Raw pushed = {1200, -3400, 5600, -780, 900, -1000};
  host_.set(pushed);
  host_.wait(300 * kMillisecond);
  host_.set({});
  host_.wait(2 * kSecond);

  const auto motion = host_.of_type(EventType::motion);
  ASSERT_GE(motion.size(), 2u);
  for (std::size_t i = 0; i + 1 < motion.size(); ++i) {
    EXPECT_EQ(raw_of(motion[i].event), pushed);
    EXPECT_EQ(axes_of(motion[i].event), pushed);  // 5: the Spaceball frame is canonical
  }
  // 10: exactly one all-zero packet, the last one.
  EXPECT_EQ(raw_of(motion.back().event), Raw{});
  EXPECT_EQ(std::count_if(motion.begin(), motion.end(),
                          [](const Received& r) { return raw_of(r.event) == Raw{}; }),
            1);
}

TEST_P(EverySpaceball, EscapedValuesSurviveTheWire) {
  host_.initialise();
  // Every byte that needs an escape (1.2), high and low.
  const Raw tricky = {0x1111, 0x1313, 0x0D0D, 0x5E5E, 0x115E, 0x0D13};
  host_.set(tricky);
  host_.wait(100 * kMillisecond);
  const auto motion = host_.of_type(EventType::motion);
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(raw_of(motion.front().event), tricky);
  EXPECT_NE(host_.wire().find("^Q^Q^S^S^M^M^^^^^Q^^^M^S"), std::string::npos);
  EXPECT_EQ(host_.wire().find('\x11'), std::string::npos);
  EXPECT_EQ(host_.wire().find('\x13'), std::string::npos);
}

TEST_P(EverySpaceball, ButtonsRoundTrip) {
  host_.initialise();
  for (const std::uint16_t mask : std::array<std::uint16_t, 4>{0x0001, 0x0003, 0x0040, 0x0000}) {
    host_.mark();
    host_.set({}, mask);
    const auto buttons = host_.of_type(EventType::buttons);
    ASSERT_EQ(buttons.size(), 1u) << mask;
    EXPECT_EQ(buttons[0].event.mask, mask);
  }
}

TEST_P(EverySpaceball, ButtonRequestAnswersTheCurrentState) {
  host_.initialise();
  host_.set({}, 0x0005);
  host_.mark();
  host_.command(spaceball_encode_request_buttons);
  const auto buttons = host_.of_type(EventType::buttons);
  ASSERT_EQ(buttons.size(), 1u);
  EXPECT_EQ(buttons[0].event.mask, 0x0005);
  // 1.4: the 4000 answers `k` with both packets.
  EXPECT_EQ(host_.wire().find(".") != std::string::npos, GetParam().flx);
  EXPECT_EQ(host_.wire()[0], 'K');
}

TEST_P(EverySpaceball, EchoComesBack) {
  host_.initialise();
  host_.command(
      [](std::uint8_t* out, std::size_t n) { return spaceball_encode_echo("ping", out, n); });
  const auto echoes = host_.of_type(EventType::echo);
  ASSERT_EQ(echoes.size(), 1u);
  // 1.4: alpha-3 replaces the `%` with a space; the 4000 echoes it unchanged.
  EXPECT_EQ(echoes[0].event.header, GetParam().flx ? '%' : ' ');
  EXPECT_EQ(echoes[0].text, "ping");
}

TEST_P(EverySpaceball, NullRegionAndZeroDataRequests) {
  host_.initialise();
  host_.command(
      [](std::uint8_t* out, std::size_t n) { return spaceball_encode_null_region(0x10, out, n); });
  host_.mark();
  host_.command(spaceball_encode_request_null_region);
  host_.command(spaceball_encode_request_zero_data);
  const auto echoes = host_.of_type(EventType::echo);
  ASSERT_EQ(echoes.size(), 2u);
  EXPECT_EQ(echoes[0].event.header, 'N');
  EXPECT_EQ(echoes[0].text, "P!");  // 1.6: N<nr>!
  EXPECT_EQ(echoes[1].event.header, 'Z');
  EXPECT_EQ(echoes[1].text.size(), 12u);
}

TEST_P(EverySpaceball, SelfResetSendsTheBannerThenStaysSilent) {
  host_.initialise();
  host_.device().self_reset(host_.now());
  host_.set({700, 0, 0, 0, 0, 0});
  host_.wait(2 * kSecond);
  ASSERT_EQ(host_.of_type(EventType::reset).size(), 1u);
  EXPECT_EQ(host_.of_type(EventType::reset)[0].text,
            "1 Spaceball alive and well after a watchdog reset.");
  EXPECT_TRUE(host_.of_type(EventType::motion).empty());
  // Re-initialised (1.6, from the step after the reset), it streams again.
  const Model model = GetParam().model;
  host_.command([model](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_ball_mode(model, true, out, n);
  });
  host_.wait(100 * kMillisecond);
  const auto motion = host_.of_type(EventType::motion);
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(raw_of(motion.front().event), (Raw{700, 0, 0, 0, 0, 0}));
}

TEST_P(EverySpaceball, HostXoffHoldsOutputForOneAndAHalfSeconds) {
  host_.initialise();
  host_.send("\x13");
  const Micros held_at = host_.now();
  host_.set({300, 0, 0, 0, 0, 0});
  host_.wait(1499 * kMillisecond);
  EXPECT_TRUE(host_.wire().empty());
  host_.wait(kMillisecond);
  // 1.1: it resumes by itself, with everything it held back.
  const auto motion = host_.of_type(EventType::motion);
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(motion.front().at, held_at + 1500 * kMillisecond);
  EXPECT_EQ(raw_of(motion.front().event), (Raw{300, 0, 0, 0, 0, 0}));
}

TEST_P(EverySpaceball, HostXonResumesAtOnce) {
  host_.initialise();
  host_.send("\x13");
  host_.set({300, 0, 0, 0, 0, 0});
  host_.wait(200 * kMillisecond);
  EXPECT_TRUE(host_.wire().empty());
  host_.send("\x11");
  EXPECT_FALSE(host_.of_type(EventType::motion).empty());
}

TEST_P(EverySpaceball, LongCommandGetsXoffsThenOverflowError) {
  host_.initialise();
  host_.send(std::string(15, 'x'));
  EXPECT_TRUE(host_.wire().empty());
  // 1.1: XOFF at the 16th character and each one after, 4 fit, the next overflows.
  host_.send(std::string(4, 'x'));
  EXPECT_EQ(host_.wire(), std::string(4, '\x13'));
  host_.send("x");
  const auto errors = host_.of_type(EventType::error);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].event.error, ErrorCode::device_error);
  // Alpha-3 letter E, or the 4000's E5: both "receive overflow".
  EXPECT_EQ(errors[0].event.error_bits, GetParam().flx ? 1u << 4 : 1u << 5);
  // The overflowed command is dropped at its CR; the next one works.
  host_.mark();
  host_.send("\r");
  host_.command(spaceball_encode_request_buttons);
  EXPECT_EQ(host_.of_type(EventType::buttons).size(), 1u);
  EXPECT_TRUE(host_.of_type(EventType::error).empty());
}

TEST_P(EverySpaceball, UnknownCommandIsRejected) {
  host_.initialise();
  host_.send("Q\r");
  const auto errors = host_.of_type(EventType::error);
  ASSERT_EQ(errors.size(), 1u);
  if (GetParam().flx) {
    EXPECT_EQ(errors[0].event.error, ErrorCode::device_error);
    EXPECT_EQ(errors[0].event.error_bits, 1u << 9);  // E10 command unrecognised
  } else {
    EXPECT_EQ(errors[0].event.error, ErrorCode::bad_command);
  }
}

TEST_P(EverySpaceball, MinPulseSpacesThePackets) {
  host_.power_on();
  host_.wait(3 * kSecond);
  // Without a P command the default 40 ms MinPulse applies (1.5).
  const Model model = GetParam().model;
  host_.command([model](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_ball_mode(model, true, out, n);
  });
  host_.wait(100 * kMillisecond);
  host_.mark();
  for (std::int16_t value = 1; value <= 40; ++value) {
    host_.set({value, 0, 0, 0, 0, 0});
    host_.wait(10 * kMillisecond);
  }
  const auto motion = host_.of_type(EventType::motion);
  ASSERT_GE(motion.size(), 8u);
  for (std::size_t i = 1; i < motion.size(); ++i) {
    EXPECT_EQ(motion[i].at - motion[i - 1].at, 40 * kMillisecond);
    EXPECT_EQ(motion[i].event.period, 40 * 16);  // 1/16 ms
  }
}

TEST_P(EverySpaceball, PulseCommandSetsThePeriod) {
  host_.initialise();
  host_.command(
      [](std::uint8_t* out, std::size_t n) { return spaceball_encode_pulse(50, 50, out, n); });
  host_.set({1000, 0, 0, 0, 0, 0});
  host_.wait(500 * kMillisecond);
  const auto motion = host_.of_type(EventType::motion);
  ASSERT_GE(motion.size(), 9u);
  for (std::size_t i = 1; i < motion.size(); ++i) {
    EXPECT_EQ(motion[i].at - motion[i - 1].at, 50 * kMillisecond);
    EXPECT_EQ(motion[i].event.period, 50 * 16);
  }
}

TEST_P(EverySpaceball, MotionRequestWaitsForMinPulse) {
  host_.initialise();
  host_.command(
      [](std::uint8_t* out, std::size_t n) { return spaceball_encode_pulse(1000, 100, out, n); });
  host_.set({100, 0, 0, 0, 0, 0});
  host_.wait(5 * kMillisecond);
  host_.set({});
  host_.wait(300 * kMillisecond);
  const auto before = host_.of_type(EventType::motion);
  ASSERT_FALSE(before.empty());
  host_.mark();
  const Micros last = before.back().at;
  const Micros asked = host_.now();
  // The first request comes long after the last packet and is answered at once; the second,
  // right after that answer, waits out MinPulse.
  host_.command(spaceball_encode_request_motion);
  host_.command(spaceball_encode_request_motion);
  host_.wait(200 * kMillisecond);
  const auto answers = host_.of_type(EventType::motion);
  ASSERT_EQ(answers.size(), 2u);
  EXPECT_EQ(raw_of(answers[0].event), Raw{});
  EXPECT_EQ(answers[0].at, asked);
  EXPECT_EQ(answers[0].event.period, (asked - last) * 16 / kMillisecond);
  EXPECT_EQ(answers[1].at - answers[0].at, 100 * kMillisecond);
  EXPECT_EQ(answers[1].event.period, 100 * 16);
}

TEST_P(EverySpaceball, PrintableModeRoundTrip) {
  host_.initialise();
  host_.command([](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_communications_mode(SpaceballCommMode::printable_crlf, out, n);
  });
  host_.mark();
  const Raw pushed = {0x1111, -2, 0x0D0D, 0x5E5E, -32768, 32767};
  host_.set(pushed, 0x0002);
  host_.wait(100 * kMillisecond);
  const auto motion = host_.of_type(EventType::motion);
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(raw_of(motion.front().event), pushed);
  ASSERT_FALSE(host_.of_type(EventType::buttons).empty());
  EXPECT_EQ(host_.of_type(EventType::buttons).back().event.mask, 0x0002);
  EXPECT_EQ(host_.decoder().stats().errors, 0u);
  // 1.3: nothing but printable characters and the CR LF terminators.
  for (const char c : host_.wire()) {
    const auto byte = static_cast<std::uint8_t>(c);
    EXPECT_TRUE(byte == '\r' || byte == '\n' || (byte >= 0x20 && byte < 0x7F)) << int{byte};
  }
}

TEST_P(EverySpaceball, SettingCommandsAreEchoedAndRequestsAnswered) {
  host_.initialise();  // includes `P@r@r` on the alpha-3 balls
  host_.command(
      [](std::uint8_t* out, std::size_t n) { return spaceball_encode_pulse(1500, 40, out, n); });
  host_.command([](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_feel(SpaceballFeelAxes::translation, kSpaceballFeelDefault, out, n);
  });
  host_.send("c\rp\r");
  const auto echoes = host_.of_type(EventType::echo);
  ASSERT_EQ(echoes.size(), 4u);
  EXPECT_EQ(echoes[0].event.header, 'P');
  EXPECT_EQ(echoes[0].text, "W\\@h");
  EXPECT_EQ(echoes[1].event.header, 'F');
  EXPECT_EQ(echoes[1].text, "Tp");
  EXPECT_EQ(echoes[2].event.header, 'C');  // `c`: the communications mode
  EXPECT_EQ(echoes[2].text, "B");
  EXPECT_EQ(echoes[3].event.header, 'P');  // `p`: the pulse setting
  EXPECT_EQ(echoes[3].text, "W\\@h");
}

TEST_P(EverySpaceball, XoffTimeOutFollowsTheCommunicationsCommand) {
  host_.initialise();
  // 1.6: `CB` with t = 5 (0.5 s); the top two bits of `E` (45) are ignored.
  host_.send("CBE\r\x13");
  const Micros held_at = host_.now();
  host_.command(spaceball_encode_request_buttons);
  host_.wait(600 * kMillisecond);
  const auto resumed = host_.of_type(EventType::buttons);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].at, held_at + 500 * kMillisecond);

  // t = 0 disables the time-out: only XON releases the output.
  host_.send("CB@\r\x13");
  host_.mark();
  host_.command(spaceball_encode_request_buttons);
  host_.wait(5 * kSecond);
  EXPECT_TRUE(host_.wire().empty());
  host_.send("\x11");
  EXPECT_EQ(host_.of_type(EventType::buttons).size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(
    Spaceball, EverySpaceball,
    testing::Values(ModelCase{"2003", Model::sb2003c, Model::sb2003, "2.15", kSecond, false},
                    ModelCase{"3003", Model::sb3003c, Model::sb3003, "2.63", kSecond, false},
                    // 1.8: the 4000's 2.42 banner reads as a 2003 until the ball answers.
                    ModelCase{"4000flx", Model::sb4000flx, Model::sb2003, "2.42", 2 * kSecond,
                              true}),
    [](const testing::TestParamInfo<ModelCase>& model_info) {
      return std::string("m") + model_info.param.name;
    });

TEST(SpaceballDevice, FactoryKnowsItsNames) {
  for (const char* name : {"2003", "3003", "4000flx"}) {
    const auto device = make_spaceball_device(name);
    ASSERT_NE(device, nullptr) << name;
    EXPECT_EQ(device->short_name(), name);
    EXPECT_EQ(device->family(), Family::spaceball);
    EXPECT_EQ(device->line_settings(), LineSettings::spaceball_8n1_xonxoff);
  }
  EXPECT_EQ(make_spaceball_device("magellan"), nullptr);
  EXPECT_EQ(make_spaceball_device("4000"), nullptr);
}

TEST(SpaceballDevice, ThreeThousandThreeRightButtonAlsoSetsPick) {
  Host host(make_spaceball_device("3003"));
  host.initialise();
  host.set({}, 1u << 10);  // Right
  host.set({}, 1u << 9);   // Left
  host.set({}, 1u << 11);  // rezero
  const auto buttons = host.of_type(EventType::buttons);
  ASSERT_EQ(buttons.size(), 3u);
  EXPECT_EQ(buttons[0].event.mask, (1u << 10) | (1u << 7));  // 6: buttons 11 and 8
  EXPECT_EQ(buttons[1].event.mask, 1u << 9);
  EXPECT_EQ(buttons[2].event.mask, 1u << 11);
}

TEST(SpaceballDevice, FourThousandSendsKAndDotForEveryChange) {
  Host host(make_spaceball_device("4000flx"));
  host.initialise();
  host.set({}, 1u << 11);  // button C, only in the `.` packet
  // `K` (buttons 1-8 only: idle here) and `.`: b1 bit 4 for C, bit 5 right-handed.
  EXPECT_EQ(host.wire(), "K@@\r.p@\r");
  const auto buttons = host.of_type(EventType::buttons);
  ASSERT_EQ(buttons.size(), 1u);  // 1.7: K is ignored once `.` is seen
  EXPECT_EQ(buttons[0].event.mask, 1u << 11);
  host.mark();
  host.set({}, 1u << 7);  // button 8, in both packets
  EXPECT_EQ(host.wire(), "KP@\r.a@\r");
}

TEST(SpaceballDevice, FourThousandSendsOneNullPacketAfterM) {
  Host host(make_spaceball_device("4000flx"));
  host.power_on();
  host.wait(3 * kSecond);
  host.mark();
  host.command([](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_ball_mode(Model::sb4000flx, true, out, n);
  });
  host.wait(2 * kSecond);
  const auto motion = host.of_type(EventType::motion);
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(raw_of(motion[0].event), Raw{});
  // `M` echoed first (1.6, [LINUX] waits for it).
  ASSERT_FALSE(host.of_type(EventType::echo).empty());
  EXPECT_EQ(host.of_type(EventType::echo)[0].event.header, 'M');
}

TEST(SpaceballDevice, FourThousandDashStopsMotion) {
  Host host(make_spaceball_device("4000flx"));
  host.initialise();
  host.set({100, 0, 0, 0, 0, 0});
  host.wait(100 * kMillisecond);
  EXPECT_FALSE(host.of_type(EventType::motion).empty());
  host.command([](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_ball_mode(Model::sb4000flx, false, out, n);
  });
  host.mark();
  host.set({200, 0, 0, 0, 0, 0});
  host.wait(2 * kSecond);
  EXPECT_TRUE(host.of_type(EventType::motion).empty());
}

TEST(SpaceballDevice, FourThousandDescriptorAndHandedness) {
  for (const bool left_handed : {false, true}) {
    Host host(make_spaceball_device(SpaceballOptions{SpaceballModel::sb4000flx, left_handed}));
    host.initialise();  // sends `"`
    EXPECT_EQ(host.decoder().device().model, Model::sb4000flx);
    EXPECT_EQ(host.decoder().device().lefty,
              left_handed ? Lefty::left_handed : Lefty::right_handed);
    host.mark();
    host.set({}, 1);
    // 1.7: the orientation bit is set for a right-handed ball.
    EXPECT_EQ(host.wire(), left_handed ? "K@A\r.@A\r" : "K@A\r.`A\r");
    const auto buttons = host.of_type(EventType::buttons);
    ASSERT_EQ(buttons.size(), 1u);
    EXPECT_EQ(buttons[0].event.mask, 1u);
  }
}

TEST(SpaceballDevice, FourThousandDescriptorLines) {
  Host host(make_spaceball_device("4000flx"));
  host.power_on();
  host.wait(3 * kSecond);
  host.command([](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_sensitivity(SpaceballSensitivity::cubic, out, n);
  });
  host.mark();
  host.command(spaceball_encode_request_descriptor);
  const std::string expected =
      "\"1 Spaceball 4000 FLX\r"
      "\"2 B:12 R PnP:0 Az:0 Sns:C 2710 06\r"
      "\"3 V2.42 created on Oct-24-1997\r"
      "\"4 Copyright(C) 1997 Spacetec IMC Corporation\r";
  EXPECT_EQ(host.wire(), expected);
  EXPECT_EQ(host.decoder().device().model, Model::sb4000flx);
}

TEST(SpaceballDevice, FourThousandAnswersHelpAndRezero) {
  Host host(make_spaceball_device("4000flx"));
  host.power_on();
  host.wait(3 * kSecond);
  host.mark();
  host.command(spaceball_encode_request_help);
  host.command(spaceball_encode_rezero);
  host.command(spaceball_encode_single_beep);
  EXPECT_EQ(host.wire(),
            "HvFirmware version 2.42 created on 24-Oct-1997\r"
            "Z" +
                std::string(12, '\0') +
                "\r"
                "S\r");
}

TEST(SpaceballDevice, FourThousandAutoZeroParametersApplyAtTheNextReset) {
  Host host(make_spaceball_device("4000flx"));
  host.power_on();
  host.wait(3 * kSecond);
  host.mark();
  // 1.6: `A E` / `A D` answer a<period><window><E|D>; `Aooooww` waits for the next reset.
  host.send("AE\rA13880A\rA D\r");
  EXPECT_EQ(host.wire(), "a271006E\rA13880A\ra271006D\r");
  host.command([](std::uint8_t* out, std::size_t n) {
    return spaceball_encode_reset(Model::sb4000flx, out, n);
  });
  host.mark();
  host.command(spaceball_encode_request_descriptor);
  EXPECT_NE(host.wire().find("\"2 B:12 R PnP:0 Az:0 Sns:S 1388 0A\r"), std::string::npos);
}

TEST(SpaceballDevice, FourThousandAlsoTakesTheClassicModeCommand) {
  // spacenavd sends `\rCB\rMSSV\rk\r` to every Spaceball (docs/testing.md §7.2).
  Host host(make_spaceball_device("4000flx"));
  host.power_on();
  host.wait(3 * kSecond);
  host.send("\rCB\rMSSV\rk\r");
  host.mark();
  host.set({100, 0, 0, 0, 0, 0});
  host.wait(100 * kMillisecond);
  const auto motion = host.of_type(EventType::motion);
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(raw_of(motion.front().event), (Raw{100, 0, 0, 0, 0, 0}));
}

TEST(SpaceballDevice, Alpha3ModeWithNoAxesStopsMotion) {
  Host host(make_spaceball_device("2003"));
  host.initialise();
  host.send("MNN\r");
  ASSERT_FALSE(host.of_type(EventType::echo).empty());
  EXPECT_EQ(host.of_type(EventType::echo).back().text, "NN");
  host.mark();
  host.set({100, 0, 0, 0, 0, 0});
  host.wait(2 * kSecond);
  EXPECT_TRUE(host.of_type(EventType::motion).empty());
  host.send("MSS\r");
  host.wait(100 * kMillisecond);
  EXPECT_FALSE(host.of_type(EventType::motion).empty());
}

TEST(SpaceballDevice, Alpha3RezeroIsSilentAndVersionIsShort) {
  Host host(make_spaceball_device("3003"));
  host.power_on();
  host.wait(2 * kSecond);
  host.mark();
  host.command(spaceball_encode_rezero);
  EXPECT_TRUE(host.wire().empty());
  host.command(spaceball_encode_request_version);
  EXPECT_EQ(host.wire(), "HvV2.63 19-Mar-96\r");
  EXPECT_STREQ(host.decoder().device().firmware, "2.63");
}

TEST(SpaceballDevice, BeepQueueAcknowledgesWithB) {
  Host host(make_spaceball_device("2003"));
  host.power_on();
  host.wait(3 * kSecond);  // the power-up beeps have played
  host.mark();
  host.command(
      [](std::uint8_t* out, std::size_t n) { return spaceball_encode_beep("cC`", out, n); });
  host.command([](std::uint8_t* out, std::size_t n) { return spaceball_encode_beep("", out, n); });
  // `B` alone returns the rest of the queue.
  EXPECT_EQ(host.wire(), "BcC`\r");
  host.mark();
  // c and C last 3/30 s each; then the `` ` `` reaches the head and the ball sends `B`.
  host.wait(199 * kMillisecond);
  EXPECT_TRUE(host.wire().empty());
  host.wait(kMillisecond);
  EXPECT_EQ(host.wire(), "B\r");
}

TEST(SpaceballDevice, PowerOffSilencesTheBall) {
  Host host(make_spaceball_device("2003"));
  host.initialise();
  host.device().power_off(host.now());
  host.set({100, 0, 0, 0, 0, 0}, 1);
  host.send("k\r");
  host.wait(2 * kSecond);
  EXPECT_TRUE(host.wire().empty());
  host.power_on();
  host.wait(kSecond);
  EXPECT_EQ(host.of_type(EventType::reset).size(), 1u);
  EXPECT_TRUE(host.of_type(EventType::motion).empty());
}

}  // namespace
}  // namespace ballmouse::emulator
