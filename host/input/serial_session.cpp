#include "serial_session.h"

#include <cstdio>

#include "protocol/magellan_commands.h"
#include "protocol/magellan_wire.h"
#include "protocol/names.h"
#include "protocol/spaceball_commands.h"
#include "protocol/spaceorb_commands.h"

namespace ballmouse::input {

namespace {

// A Spaceball banner is about 100 bytes; anything older than this is no use to the decoder.
constexpr std::size_t kMaxPhaseBytes = 512;
constexpr std::chrono::milliseconds kBusyTick{10};
constexpr std::chrono::milliseconds kIdleTick{100};

std::uint32_t milliseconds(Clock::time_point now) {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count());
}

bool reached(std::uint32_t now_ms, std::uint32_t deadline_ms) {
  return static_cast<std::int32_t>(now_ms - deadline_ms) >= 0;
}

LineSetting line_for(Family family) {
  switch (family) {
    case Family::magellan:
      return LineSetting::magellan_8n2_rtscts;
    case Family::spaceorb:
      return LineSetting::spaceorb_8n1_powered;
    case Family::spaceball:
    case Family::unknown:
      break;
  }
  return LineSetting::spaceball_8n1_xonxoff;
}

// Questions every family answers at once and that change nothing on the device.
std::string keep_alive_query(Family family) {
  std::uint8_t buffer[8];
  std::size_t length = 0;
  switch (family) {
    case Family::spaceball:
      length = spaceball_encode_request_buttons(buffer, sizeof buffer);
      break;
    case Family::magellan:
      length = magellan_encode_mode_query(buffer, sizeof buffer);
      break;
    case Family::spaceorb:
      length = spaceorb_encode_info_query(buffer, sizeof buffer);
      break;
    case Family::unknown:
      break;
  }
  return std::string(reinterpret_cast<const char*>(buffer), length);
}

// docs/protocols.md §2.3: the `m` reply's nibble is the mode; ours is translation + rotation.
bool magellan_left_3d_mode(const Event& echo) {
  if (echo.header != 'm' || echo.text_length < 1 || !magellan_is_nibble_char(echo.text[0])) {
    return false;
  }
  return magellan_nibble_value(echo.text[0]) != (kMagellanModeTranslation | kMagellanModeRotation);
}

std::string error_text(const Event& event) {
  std::string text = error_name(event.error);
  if (event.error_bits) {
    char code[16];
    std::snprintf(code, sizeof code, " (code 0x%04X)", event.error_bits);
    text += code;
  }
  switch (event.error) {
    case ErrorCode::device_error:
    case ErrorCode::bad_command:
    case ErrorCode::illegal_command:
    case ErrorCode::framing_error:
      return "the device reports: " + text;
    default:
      return text + "; packet dropped";
  }
}

}  // namespace

std::string serial_device_label(const DeviceInfo& info) {
  switch (info.model) {
    case Model::magellan:
      return "Magellan/SpaceMouse";
    case Model::spaceball5000:
      return "Spaceball 5000";
    case Model::cadman:
      return "CadMan";
    case Model::spaceorb360:
      return "SpaceOrb 360";
    case Model::avenger:
      return "SpaceBall Avenger";
    case Model::unknown:
      break;
    default:
      return std::string("Spaceball ") + model_name(info.model);
  }
  switch (info.family) {
    case Family::spaceball:
      return "Spaceball";
    case Family::magellan:
      return "Magellan-protocol device";
    case Family::spaceorb:
      return "SpaceOrb";
    case Family::unknown:
      break;
  }
  return "serial device";
}

SerialSession::SerialSession(std::string port, bool compressed)
    : port_(std::move(port)), compressed_(compressed) {}

void SerialSession::start(Clock::time_point now) {
  family_ = Family::unknown;
  connected_ = false;
  device_.clear();
  failed_rounds_ = 0;
  reported_not_found_ = false;
  axes_ = {};
  buttons_ = 0;
  start_round(milliseconds(now));
}

void SerialSession::start_round(std::uint32_t now_ms) {
  state_ = State::probing;
  phase_bytes_.clear();
  prober_.start(now_ms);
}

std::chrono::milliseconds SerialSession::tick() const {
  if (state_ == State::probing) return kBusyTick;
  if (state_ == State::streaming && !initializer_.initialised()) return kBusyTick;
  return kIdleTick;
}

InputEvent SerialSession::make_event(InputEvent::Kind kind, Clock::time_point now) const {
  InputEvent event;
  event.kind = kind;
  event.time = now;
  event.device = device_;
  return event;
}

void SerialSession::receive(std::string_view bytes, Clock::time_point now,
                            std::vector<InputEvent>& events) {
  const std::uint32_t now_ms = milliseconds(now);
  for (const char character : bytes) {
    const auto byte = static_cast<std::uint8_t>(character);
    last_byte_ms_ = now_ms;
    query_sent_ms_.reset();
    // A device that speaks up while the prober waits to retry has just been plugged in or
    // switched on: probe it now rather than after the back-off.
    if (state_ == State::waiting_to_retry) start_round(now_ms);
    if (state_ == State::probing) {
      prober_.on_byte(byte, now_ms);
      phase_bytes_.push_back(character);
      if (phase_bytes_.size() > kMaxPhaseBytes) phase_bytes_.erase(0, 1);
    } else {
      decode(byte, now_ms, now, events);
    }
  }
}

void SerialSession::update(Clock::time_point now, std::vector<PortAction>& actions,
                           std::vector<InputEvent>& events) {
  const std::uint32_t now_ms = milliseconds(now);
  if (state_ == State::waiting_to_retry && reached(now_ms, retry_at_ms_)) start_round(now_ms);
  if (state_ == State::probing) run_prober(now_ms, actions, events, now);
  if (state_ != State::streaming) return;

  keep_alive(now_ms, actions, events, now);
  if (state_ != State::streaming) return;
  std::uint8_t command[32];
  while (const std::size_t length = initializer_.next(now_ms, command, sizeof command)) {
    actions.push_back({PortAction::Kind::send, {}, {reinterpret_cast<char*>(command), length}});
  }
  if (!connected_ && initializer_.initialised()) {
    connected_ = true;
    InputEvent event = make_event(InputEvent::Kind::connected, now);
    event.message = "initialised";
    if (info_.firmware[0]) event.message += std::string(", firmware ") + info_.firmware;
    events.push_back(std::move(event));
  }
}

void SerialSession::run_prober(std::uint32_t now_ms, std::vector<PortAction>& actions,
                               std::vector<InputEvent>& events, Clock::time_point now) {
  for (;;) {
    const ProbeStep step = prober_.next(now_ms);
    switch (step.kind) {
      case ProbeStep::Kind::wait:
        return;
      case ProbeStep::Kind::set_line:
        actions.push_back({PortAction::Kind::set_line, step.line, {}});
        phase_bytes_.clear();
        break;
      case ProbeStep::Kind::send:
        actions.push_back(
            {PortAction::Kind::send, {}, {reinterpret_cast<const char*>(step.bytes), step.length}});
        break;
      case ProbeStep::Kind::found:
        found(step.family, now_ms, actions, events, now);
        return;
      case ProbeStep::Kind::not_found:
        state_ = State::waiting_to_retry;
        retry_at_ms_ = now_ms + Prober::retry_delay_ms(failed_rounds_);
        if (failed_rounds_ < 255) ++failed_rounds_;
        if (!reported_not_found_) {
          reported_not_found_ = true;
          InputEvent event = make_event(InputEvent::Kind::error, now);
          event.message =
              "no Spaceball, Magellan or SpaceOrb answers on " + port_ + "; still trying";
          events.push_back(std::move(event));
        }
        return;
    }
  }
}

void SerialSession::found(Family family, std::uint32_t now_ms, std::vector<PortAction>& actions,
                          std::vector<InputEvent>& events, Clock::time_point now) {
  state_ = State::streaming;
  family_ = family;
  actions.push_back({PortAction::Kind::set_line, line_for(family), {}});
  switch (family) {
    case Family::magellan:
      decoder_.emplace<MagellanDecoder>();
      break;
    case Family::spaceorb:
      decoder_.emplace<SpaceOrbDecoder>();
      break;
    case Family::spaceball:
    case Family::unknown:
      decoder_.emplace<SpaceballDecoder>();
      break;
  }
  // The prober found a Spaceball by its reset banner (sent or unsolicited): the init waits for
  // the banner's end (docs/protocols.md §1.6).
  initializer_.start(family, compressed_, family == Family::spaceball, now_ms);
  info_ = DeviceInfo{family, Model::unknown, Lefty::unknown, {}};
  device_ = serial_device_label(info_) + " on " + port_;
  last_byte_ms_ = now_ms;
  query_sent_ms_.reset();
  reported_not_found_ = false;
  failed_rounds_ = 0;
  // What answered the probe (the banner, the version text) is the device's first packets.
  const std::string answered = std::move(phase_bytes_);
  phase_bytes_.clear();
  for (const char byte : answered) {
    decode(static_cast<std::uint8_t>(byte), now_ms, now, events);
  }
}

void SerialSession::decode(std::uint8_t byte, std::uint32_t now_ms, Clock::time_point now,
                           std::vector<InputEvent>& events) {
  std::visit(
      [&](auto& decoder) {
        EventBuffer decoded;
        decoder.feed(byte, decoded);
        for (std::uint8_t i = 0; i < decoded.count; ++i) {
          handle(decoded.events[i], now_ms, now, events);
        }
      },
      decoder_);
}

void SerialSession::handle(const Event& event, std::uint32_t now_ms, Clock::time_point now,
                           std::vector<InputEvent>& events) {
  initializer_.on_event(event, now_ms);
  // Until the init has rezeroed the device (docs/protocols.md §1.6, §2.7), its values are
  // relative to a stale zero; the init's key query reports the buttons once it is done.
  const bool input = event.type == EventType::motion || event.type == EventType::buttons;
  if (input && !connected_) return;
  switch (event.type) {
    case EventType::motion: {
      InputEvent motion = make_event(InputEvent::Kind::motion, now);
      std::copy(event.axes, event.axes + kAxisCount, motion.axes.begin());
      // 1/16 ms: 62 500 ns each.
      if (event.has_period) motion.period = std::chrono::nanoseconds(event.period * 62'500LL);
      axes_ = motion.axes;
      events.push_back(std::move(motion));
      break;
    }
    case EventType::buttons:
      // Decoders report every key packet (8.1), the keep-alive query's answers included; a
      // source reports changes.
      if (event.mask != buttons_) {
        buttons_ = event.mask;
        InputEvent buttons = make_event(InputEvent::Kind::buttons, now);
        buttons.buttons = ButtonSet::from_mask(buttons_);
        events.push_back(std::move(buttons));
      }
      break;
    case EventType::device: {
      info_ = event.device;
      std::string device = serial_device_label(info_) + " on " + port_;
      if (connected_ && device != device_) {
        device_ = std::move(device);
        InputEvent identified = make_event(InputEvent::Kind::connected, now);
        identified.message = "identified";
        events.push_back(std::move(identified));
      }
      device_ = std::move(device);
      break;
    }
    case EventType::reset:
      // The Spaceball initializer restarts by itself on `@1`; a SpaceOrb `R` needs a new start.
      if (family_ == Family::spaceorb) initializer_.start(family_, compressed_, false, now_ms);
      if (connected_) {
        InputEvent reset = make_event(InputEvent::Kind::error, now);
        reset.message = device_ + " reset itself; initialising it again";
        events.push_back(std::move(reset));
      }
      break;
    case EventType::error: {
      InputEvent error = make_event(InputEvent::Kind::error, now);
      error.message = device_ + ": " + error_text(event);
      events.push_back(std::move(error));
      break;
    }
    case EventType::echo:
      if (family_ == Family::magellan && initializer_.initialised() &&
          magellan_left_3d_mode(event)) {
        initializer_.start(family_, compressed_, false, now_ms);
        InputEvent reset = make_event(InputEvent::Kind::error, now);
        reset.message = device_ + " left 3D mode (it reset itself); initialising it again";
        events.push_back(std::move(reset));
      }
      break;
  }
}

void SerialSession::keep_alive(std::uint32_t now_ms, std::vector<PortAction>& actions,
                               std::vector<InputEvent>& events, Clock::time_point now) {
  if (!initializer_.initialised()) return;
  if (query_sent_ms_) {
    if (!reached(now_ms, *query_sent_ms_ + kAnswerMs)) return;
    lose_device(
        "no answer for " + std::to_string((kSilenceMs + kAnswerMs) / 1000) + " s; searching again",
        now, events);
    start_round(now_ms);
    return;
  }
  if (!reached(now_ms, last_byte_ms_ + kSilenceMs)) return;
  actions.push_back({PortAction::Kind::send, {}, keep_alive_query(family_)});
  query_sent_ms_ = now_ms;
}

void SerialSession::lose_device(const std::string& reason, Clock::time_point now,
                                std::vector<InputEvent>& events) {
  // Whoever holds the device's last state must not keep moving or keep a button down.
  if (axes_ != decltype(axes_){}) events.push_back(make_event(InputEvent::Kind::motion, now));
  if (buttons_ != 0) events.push_back(make_event(InputEvent::Kind::buttons, now));
  InputEvent lost =
      make_event(connected_ ? InputEvent::Kind::disconnected : InputEvent::Kind::error, now);
  lost.message = connected_ ? reason : port_ + ": " + reason;
  events.push_back(std::move(lost));
  axes_ = {};
  buttons_ = 0;
  connected_ = false;
  // The loss was the news; probes that find nothing while it stays away are not.
  reported_not_found_ = true;
  family_ = Family::unknown;
  device_.clear();
  query_sent_ms_.reset();
}

void SerialSession::port_lost(const std::string& reason, Clock::time_point now,
                              std::vector<InputEvent>& events) {
  lose_device(reason, now, events);
  state_ = State::probing;
}

}  // namespace ballmouse::input
