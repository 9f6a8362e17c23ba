#include "serial_session.h"

#include <cstdio>

#include "protocol/families.h"
#include "protocol/names.h"

namespace ballmouse::input {

namespace {

constexpr std::chrono::milliseconds kBusyTick{10};
constexpr std::chrono::milliseconds kIdleTick{100};

std::uint32_t milliseconds(Clock::time_point now) {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count());
}

// A noisy line or a flood of garbage gives a malformed packet every few bytes: the first is
// reported at once, then at most one a second with the count of those not shown, so that the
// events never outrun whoever reads them.
constexpr std::chrono::seconds kMalformedReportInterval{1};

bool reported_by_device(ErrorCode error) {
  switch (error) {
    case ErrorCode::device_error:
    case ErrorCode::bad_command:
    case ErrorCode::illegal_command:
    case ErrorCode::framing_error:
      return true;
    default:
      return false;
  }
}

std::string error_text(const Event& event) {
  std::string text = error_name(event.error);
  if (event.error_bits) {
    char code[16];
    std::snprintf(code, sizeof code, " (code 0x%04X)", event.error_bits);
    text += code;
  }
  return reported_by_device(event.error) ? "the device reports: " + text
                                         : text + "; packet dropped";
}

}  // namespace

std::string serial_device_label(const DeviceInfo& info) {
  if (const ModelRow* model = model_row(info.model)) return model->label;
  if (const FamilyRow* family = family_row(info.family)) return family->label;
  return "serial device";
}

SerialSession::SerialSession(std::string port, bool compressed)
    : port_(std::move(port)), compressed_(compressed) {}

void SerialSession::start(Clock::time_point now) {
  connected_ = false;
  device_.clear();
  reported_not_found_ = false;
  axes_ = {};
  buttons_ = 0;
  link_.start(compressed_, milliseconds(now));
}

std::chrono::milliseconds SerialSession::tick() const {
  // A moving device is watched closely, so that its silence is noticed in time.
  return link_.probing() || link_.moving() || link_.state() == SerialLink::State::initialising
             ? kBusyTick
             : kIdleTick;
}

InputEvent SerialSession::make_event(InputEvent::Kind kind, Clock::time_point now) const {
  InputEvent event;
  event.kind = kind;
  event.time = now;
  event.device = device_;
  return event;
}

void SerialSession::identify(const DeviceInfo& info) {
  info_ = info;
  device_ = serial_device_label(info_) + " on " + port_;
}

void SerialSession::receive(std::string_view bytes, Clock::time_point now,
                            std::vector<InputEvent>& events) {
  const std::uint32_t now_ms = milliseconds(now);
  for (const char character : bytes) {
    EventBuffer decoded;
    link_.on_byte(static_cast<std::uint8_t>(character), now_ms, decoded);
    // A device that is already streaming is taken by its packets, before update() says so.
    if (device_.empty() && link_.family() != Family::unknown) identify(link_.device());
    for (std::uint8_t i = 0; i < decoded.count; ++i)
      handle(decoded.events[i], now, events);
    link_.note_events(decoded, now_ms);
  }
}

void SerialSession::update(Clock::time_point now, std::vector<PortAction>& actions,
                           std::vector<InputEvent>& events) {
  const std::uint32_t now_ms = milliseconds(now);
  LinkStep step;
  for (;;) {
    switch (link_.next(now_ms, true, step)) {
      case LinkStep::Kind::wait:
        break;
      case LinkStep::Kind::set_line:
        actions.push_back({PortAction::Kind::set_line, step.line, {}});
        continue;
      case LinkStep::Kind::send:
        actions.push_back(
            {PortAction::Kind::send, {}, {reinterpret_cast<const char*>(step.bytes), step.length}});
        continue;
      case LinkStep::Kind::found:
        reported_not_found_ = false;
        if (device_.empty()) identify(link_.device());
        continue;
      case LinkStep::Kind::not_found:
        if (!reported_not_found_) {
          reported_not_found_ = true;
          InputEvent event = make_event(InputEvent::Kind::error, now);
          event.message =
              "no Spaceball, Magellan or SpaceOrb answers on " + port_ + "; still trying";
          events.push_back(std::move(event));
        }
        continue;
      case LinkStep::Kind::reinitialised: {
        InputEvent reset = make_event(InputEvent::Kind::error, now);
        reset.message = device_ + " left 3D mode (it reset itself); initialising it again";
        events.push_back(std::move(reset));
        continue;
      }
      case LinkStep::Kind::stopped:
        // Silent while moving (docs/protocols.md §8.5): whoever follows it must not run on.
        if (connected_ && axes_ != decltype(axes_){}) {
          axes_ = {};
          events.push_back(make_event(InputEvent::Kind::motion, now));
        }
        continue;
      case LinkStep::Kind::gone:
        lose_device("no answer for " + std::to_string(SerialLink::kGoneAfterMs / 1000) +
                        " s; searching again",
                    now, events);
        continue;
    }
    break;
  }
  if (!connected_ && link_.state() == SerialLink::State::ready) {
    connected_ = true;
    InputEvent event = make_event(InputEvent::Kind::connected, now);
    event.message = "initialised";
    if (info_.firmware[0]) event.message += std::string(", firmware ") + info_.firmware;
    events.push_back(std::move(event));
  }
}

void SerialSession::handle(const Event& event, Clock::time_point now,
                           std::vector<InputEvent>& events) {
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
      // Decoders report every key packet (8.1), the presence poll's answers included; a source
      // reports changes.
      if (event.mask != buttons_) {
        buttons_ = event.mask;
        InputEvent buttons = make_event(InputEvent::Kind::buttons, now);
        buttons.buttons = ButtonSet::from_mask(buttons_);
        events.push_back(std::move(buttons));
      }
      break;
    case EventType::device: {
      const std::string before = device_;
      identify(event.device);
      if (connected_ && device_ != before) {
        InputEvent identified = make_event(InputEvent::Kind::connected, now);
        identified.message = "identified";
        events.push_back(std::move(identified));
      }
      break;
    }
    case EventType::reset:
      // The link initialises the device again (protocol/serial_link.h).
      if (connected_) {
        InputEvent reset = make_event(InputEvent::Kind::error, now);
        reset.message = device_ + " reset itself; initialising it again";
        events.push_back(std::move(reset));
      }
      break;
    case EventType::error: {
      if (!reported_by_device(event.error)) {
        if (malformed_reported_ && now - last_malformed_report_ < kMalformedReportInterval) {
          ++unreported_malformed_;
          break;
        }
        malformed_reported_ = true;
        last_malformed_report_ = now;
      }
      InputEvent error = make_event(InputEvent::Kind::error, now);
      error.message = device_ + ": " + error_text(event);
      if (unreported_malformed_ > 0 && !reported_by_device(event.error)) {
        error.message += " (and " + std::to_string(unreported_malformed_) +
                         " more malformed packets since the last one shown)";
        unreported_malformed_ = 0;
      }
      events.push_back(std::move(error));
      break;
    }
    case EventType::echo:
      break;
  }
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
  device_.clear();
}

void SerialSession::port_lost(const std::string& reason, Clock::time_point now,
                              std::vector<InputEvent>& events) {
  lose_device(reason, now, events);
  link_.start(compressed_, milliseconds(now));
}

}  // namespace ballmouse::input
