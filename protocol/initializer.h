// Brings a detected device into the state where it streams motion, and keeps it there
// (docs/protocols.md §1.6, §2.7, §3.6, §11): the recommended init per family and model, a restart
// of the init after every reset banner without sending another reset, and the 4000's mode
// command again after 5 s without motion data. Shared by the bridge firmware and the host.
//
// No I/O: feed it the decoder's events and ask it what to send.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"

namespace ballmouse {

class Initializer {
 public:
  // `family` as the prober found it. `compressed` asks a Magellan for the compressed format.
  // `after_reset_banner`: the device has just sent (or is sending) its reset banner, as after
  // the prober's `@RESET`; otherwise the init starts at once.
  void start(Family family, bool compressed, bool after_reset_banner, uint32_t now_ms);
  void on_event(const Event& event, uint32_t now_ms);
  // Writes the next command due at `now_ms` into out and returns its length; 0 when nothing is
  // due. A buffer smaller than kMaxCommandLength gets nothing, and nothing is skipped.
  size_t next(uint32_t now_ms, uint8_t* out, size_t capacity);

  // No command may be longer: a Spaceball takes at most 15 characters before the CR
  // (docs/protocols.md §1.1), and every other family's commands are shorter.
  static constexpr size_t kMaxCommandLength = 16;

  bool initialised() const { return state_ == State::streaming; }
  Model model() const { return model_; }
  uint16_t resets_seen() const { return resets_seen_; }

  // A Spaceball sends `@2` right after `@1`; a banner that never completes still gets an init.
  static constexpr uint32_t kBannerWaitMs = 1000;
  // The model query is answered within a few packet times; a ball that does not answer it is
  // initialised by the generic list.
  static constexpr uint32_t kIdentifyWaitMs = 300;
  // Gap between commands, so a ball never sees more than one command in its 16-character
  // input buffer, and a Magellan gets its echo out before the next command (2.1 pacing).
  static constexpr uint32_t kCommandGapMs = 30;
  // [ARP], docs/protocols.md §1.6: a 4000 that reset by itself streams again after `M`.
  static constexpr uint32_t kModeRefreshMs = 5000;

 private:
  enum class State : uint8_t { idle, wait_banner, identify, wait_identity, sending, streaming };

  bool due(uint32_t now_ms, uint32_t wait_ms) const { return now_ms - since_ms_ >= wait_ms; }
  void enter(State state, uint32_t now_ms);
  size_t next_command(uint8_t* out, size_t capacity);

  Family family_ = Family::unknown;
  Model model_ = Model::unknown;
  bool compressed_ = false;
  State state_ = State::idle;
  uint32_t since_ms_ = 0;
  uint32_t last_motion_ms_ = 0;
  uint8_t command_index_ = 0;
  uint16_t resets_seen_ = 0;
};

}  // namespace ballmouse
