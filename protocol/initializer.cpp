#include "initializer.h"

#include "families.h"
#include "spaceball_commands.h"

namespace ballmouse {

namespace {

bool is_4000_class(Model model) {
  return model == Model::sb4000flx || model == Model::sb5000flxa;
}

// While waiting for the answer to `hm`, a device event naming a model is that answer (the `@2`
// banner came before the query was sent).
bool identifies_model(const Event& event) {
  return event.type == EventType::device && event.device.model != Model::unknown;
}

}  // namespace

void Initializer::start(Family family, bool compressed, bool after_reset_banner, uint32_t now_ms) {
  family_ = family;
  compressed_ = compressed;
  model_ = Model::unknown;
  last_motion_ms_ = now_ms;
  if (family == Family::spaceball) {
    enter(after_reset_banner ? State::wait_banner : State::identify, now_ms);
  } else {
    enter(State::sending, now_ms);
  }
}

void Initializer::enter(State state, uint32_t now_ms) {
  state_ = state;
  since_ms_ = now_ms;
  command_index_ = 0;
}

void Initializer::on_event(const Event& event, uint32_t now_ms) {
  if (event.type == EventType::motion) last_motion_ms_ = now_ms;
  if (event.type == EventType::device && event.device.model != Model::unknown) {
    model_ = event.device.model;
  }
  if (family_ != Family::spaceball) return;

  if (event.type == EventType::reset) {
    // 1.6: never answer `@1` with another reset; wait for `@2` and continue after the reset.
    ++resets_seen_;
    enter(State::wait_banner, now_ms);
    return;
  }
  if (state_ == State::wait_banner && event.type == EventType::device && event.device.firmware[0]) {
    enter(State::identify, now_ms);
  } else if (state_ == State::wait_identity && identifies_model(event)) {
    enter(State::sending, now_ms);
  }
}

size_t Initializer::next_command(uint8_t* out, size_t capacity) {
  const FamilyRow* row = family_row(family_);
  if (row == nullptr) return 0;
  return flash_read(&row->encode_init_command)(model_, compressed_, command_index_, out, capacity);
}

size_t Initializer::next(uint32_t now_ms, uint8_t* out, size_t capacity) {
  if (capacity < kMaxCommandLength) return 0;
  switch (state_) {
    case State::idle:
      return 0;
    case State::wait_banner:
      if (!due(now_ms, kBannerWaitMs)) return 0;
      enter(State::identify, now_ms);
      return next(now_ms, out, capacity);
    case State::identify: {
      const size_t length = spaceball_encode_request_model(out, capacity);
      if (length) enter(State::wait_identity, now_ms);
      return length;
    }
    case State::wait_identity:
      if (!due(now_ms, kIdentifyWaitMs)) return 0;
      enter(State::sending, now_ms);
      return next(now_ms, out, capacity);
    case State::sending: {
      if (command_index_ > 0 && !due(now_ms, kCommandGapMs)) return 0;
      const size_t length = next_command(out, capacity);
      if (length == 0) {
        state_ = State::streaming;
        last_motion_ms_ = now_ms;
        return 0;
      }
      ++command_index_;
      since_ms_ = now_ms;
      return length;
    }
    case State::streaming:
      if (family_ == Family::spaceball && is_4000_class(model_) &&
          now_ms - last_motion_ms_ >= kModeRefreshMs) {
        last_motion_ms_ = now_ms;
        return spaceball_encode_ball_mode(model_, true, out, capacity);
      }
      return 0;
  }
  return 0;
}

}  // namespace ballmouse
