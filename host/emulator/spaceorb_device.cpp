#include "spaceorb_device.h"

#include <algorithm>

#include "protocol/spaceorb_commands.h"
#include "protocol/spaceorb_packets.h"
#include "protocol/spaceorb_wire.h"

namespace ballmouse::emulator {

namespace {

// 3.3: the K period field counts 10 ms steps in 7 bits.
constexpr Micros kKeyPeriodUnit = 10 * kMillisecond;
constexpr Micros kLongestKeyPeriod = kSpaceOrbPayloadMask;
// 3.6: the longest command is P with two data bytes; anything longer is ignored at its CR, so
// keeping a few more bytes is enough to tell.
constexpr std::size_t kCommandCapacity = 8;
// 3.6: P `1000 pppp` `1ppp pppp`.
constexpr std::uint8_t kPeriodHighMask = 0x0F;
constexpr int kPeriodLowBits = 7;

}  // namespace

void SpaceOrbDevice::power_on(Micros now) {
  powered_ = true;
  start(now + kBannerDelay);
}

void SpaceOrbDevice::power_off(Micros now) {
  advance(now);
  powered_ = false;
  awake_ = false;
  command_.clear();
}

void SpaceOrbDevice::self_reset(Micros now) {
  if (!powered_) return;
  advance(now);
  start(now);
  advance(now);
}

void SpaceOrbDevice::start(Micros banner_time) {
  awake_ = false;
  banner_due_ = banner_time;
  period_ms_ = kSpaceOrbDefaultPeriodMs;
  null_region_ = kPowerUpNullRegion;
  last_ball_moving_ = false;
  command_.clear();
}

void SpaceOrbDevice::receive(std::uint8_t byte, Micros now) {
  advance(now);
  if (!awake_) return;
  // 3.6: a header (bit 7 clear) starts a command, data bytes have bit 7 set, CR ends it.
  if (byte == kSpaceOrbTerminator) {
    execute_command(now);
    command_.clear();
  } else if ((byte & kSpaceOrbDataBit) == 0) {
    command_.assign(1, static_cast<char>(byte));
  } else if (!command_.empty() && command_.size() < kCommandCapacity) {
    command_.push_back(static_cast<char>(byte));
  }
  end_burst();
}

void SpaceOrbDevice::set_state(const PhysicalState& state, Micros now) {
  advance(now);
  const std::uint8_t previous_status = status();
  state_.buttons = state.buttons;
  for (int axis = 0; axis < kAxisCount; ++axis) {
    state_.raw[axis] = std::clamp(state.raw[axis], kSpaceOrbMinValue, kSpaceOrbMaxValue);
  }
  // 3.3: a K on every button change, besides the 1 Hz ones.
  if (awake_ && status() != previous_status) send_keys(now);
  end_burst();
}

void SpaceOrbDevice::advance(Micros now) {
  if (!powered_) return;
  if (!awake_) {
    if (banner_due_ > now) return;
    send_banner(banner_due_);
    end_burst();
  }
  const Micros period = period_ms_ * kMillisecond;
  for (;;) {
    const bool pulse_first = sensing() && next_pulse_ <= next_key_;
    const Micros due = pulse_first ? next_pulse_ : next_key_;
    if (due > now) return;
    if (!pulse_first) {
      send_keys(due);
    } else if (moving() || last_ball_moving_) {
      pulse(due);
    } else {
      // At rest with the zero packet sent, pulses send nothing: skip to the first one after now.
      next_pulse_ += ((now - next_pulse_) / period + 1) * period;
    }
    end_burst();
  }
}

void SpaceOrbDevice::send_banner(Micros now) {
  awake_ = true;
  send_text(kSpaceOrbResetHeader, kBannerText);
  last_key_ = now;
  next_key_ = now + kKeyInterval;
  next_pulse_ = now + period_ms_ * kMillisecond;
}

void SpaceOrbDevice::pulse(Micros now) {
  send_ball();
  next_pulse_ = now + period_ms_ * kMillisecond;
}

void SpaceOrbDevice::execute_command(Micros now) {
  if (command_.empty()) return;
  const auto header = static_cast<std::uint8_t>(command_[0]);
  const std::size_t data_length = command_.size() - 1;
  const auto data = [this](std::size_t index) {
    return static_cast<std::uint8_t>(command_[index]);
  };
  switch (header) {
    case kSpaceOrbInfoQuery:
      if (data_length != 0) return;
      send_text(kSpaceOrbInfoHeader, kIdentityLine);
      send_text(kSpaceOrbInfoHeader, kRangeLine);
      return;
    case kSpaceOrbBallRequest:
      if (data_length == 0) send_ball();
      return;
    case kSpaceOrbNullRegionQuery:
      if (data_length == 0) send_null_region();
      return;
    case kSpaceOrbNullRegionCommand:
      if (data_length != 1) return;
      null_region_ = static_cast<std::uint8_t>(data(1) & kSpaceOrbPayloadMask);
      send_null_region();
      return;
    case kSpaceOrbPeriodCommand:
      if (data_length != 2) return;
      period_ms_ = static_cast<std::uint16_t>((data(1) & kPeriodHighMask) << kPeriodLowBits |
                                              (data(2) & kSpaceOrbPayloadMask));
      next_pulse_ = now + period_ms_ * kMillisecond;
      return;
    default:
      return;
  }
}

void SpaceOrbDevice::send_ball() {
  std::uint8_t packet[kSpaceOrbBallPacketLength];
  send_packet(packet,
              spaceorb_encode_ball_packet(status(), state_.raw.data(), packet, sizeof packet));
  last_ball_moving_ = moving();
}

void SpaceOrbDevice::send_keys(Micros now) {
  const Micros period = std::min((now - last_key_) / kKeyPeriodUnit, kLongestKeyPeriod);
  std::uint8_t packet[kSpaceOrbKeyPacketLength];
  send_packet(packet, spaceorb_encode_key_packet(static_cast<std::uint8_t>(period), status(),
                                                 packet, sizeof packet));
  last_key_ = now;
  next_key_ = now + kKeyInterval;
}

void SpaceOrbDevice::send_null_region() {
  std::uint8_t packet[kSpaceOrbNullRegionPacketLength];
  send_packet(packet, spaceorb_encode_null_region_packet(null_region_, packet, sizeof packet));
}

void SpaceOrbDevice::send_text(std::uint8_t header, std::string_view text) {
  std::uint8_t packet[kSpaceOrbMaxPacketLength];
  send_packet(packet,
              spaceorb_encode_text_packet(header, text.data(), text.size(), packet, sizeof packet));
}

void SpaceOrbDevice::send_packet(const std::uint8_t* bytes, std::size_t length) {
  send({reinterpret_cast<const char*>(bytes), length});
  burst_open_ = true;
}

void SpaceOrbDevice::end_burst() {
  if (!burst_open_) return;
  constexpr char kTerminator[] = {static_cast<char>(kSpaceOrbTerminator)};
  send({kTerminator, sizeof kTerminator});
  burst_open_ = false;
}

bool SpaceOrbDevice::moving() const {
  return std::any_of(state_.raw.begin(), state_.raw.end(), [](std::int16_t v) { return v != 0; });
}

std::uint8_t SpaceOrbDevice::status() const {
  // 6: mask bits 0-5 are buttons A-F, bit 6 the rezero button; the status byte carries them.
  return static_cast<std::uint8_t>(state_.buttons & kSpaceOrbPayloadMask);
}

std::unique_ptr<Device> make_spaceorb_device(std::string_view short_name) {
  if (short_name == "spaceorb") return std::make_unique<SpaceOrbDevice>();
  return nullptr;
}

}  // namespace ballmouse::emulator
