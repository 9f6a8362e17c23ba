// When each input report goes to the host (docs/bridge.md §5):
// - a report whose values changed is due at once, in the order the changes came (a rotation-only
//   change makes report 2 due alone); the main loop puts a due report into the IN bank as soon
//   as the bank is free;
// - while any axis is off-centre, reports 1 and 2 repeat alternately, one every report period
//   counted from the last motion report, but not while the next byte from the device could
//   complete a motion packet (see report_due), so that a repeat never holds the single IN bank
//   when a packet's report falls due;
// - a repeat whose values have not changed carries the keep-alive change (apply_keep_alive) every
//   other time, per report ID, when keep-alive is on; a changed report always goes out exact;
// - the return to centre gives three zero rounds (reports 1 and 2 each): the first at once, the
//   other two at the report period; then motion reports stop;
// - report 3 when the buttons change.
// Reports are built when they go into the bank, from the latest state, so nothing older than the
// last decoded packet is ever sent.
//
// Freestanding C++14: shared by the bridge firmware and the host (`ballmouse serve`).
#pragma once

#include <stdint.h>

#include "bridge_settings.h"
#include "event.h"
#include "hid_reports.h"
#include "personality_profile.h"

namespace ballmouse {

class ReportPacer {
 public:
  // All zero, nothing due: no device yet, or a new enumeration.
  void restart(uint32_t now_ms);
  // The host has just configured the device and knows nothing: what is not at rest is due again.
  void resend_state(uint32_t now_ms);

  // Mapped HID-frame axes (bridge_mapping.h) from a motion packet.
  void on_motion(const int16_t hid_axes[kAxisCount]);
  // Button usages (bit n - 1 = usage n) from a buttons packet.
  void on_buttons(uint32_t usages);

  // True when a report should go into the bank now. `repeat_allowed`: the next byte from the
  // device cannot complete a motion packet (DeviceLink::predict_motion); repeats wait for it.
  // A report in the bank is taken by the host's next 1 ms poll, and a byte comes at least one
  // byte time (1.04 ms at 9600 baud) after the one before, so a repeat put in then is gone
  // before the byte after next: the bank is free when a packet's report falls due.
  bool report_due(const BridgeSettings& settings, bool repeat_allowed, uint32_t now_ms) const;
  // The report to put into the bank now (report ID first) and its length, or 0 when none is due.
  uint8_t take_report(const BridgeSettings& settings, const PersonalityProfile& profile,
                      bool repeat_allowed, uint32_t now_ms, uint8_t report[kMaxInputReportLength]);
  // While reports repeat, the time of the next repeat, into *at_ms; false when none will come
  // without a new event (a host that never has to wait for a free bank sleeps until then).
  bool next_repeat(const BridgeSettings& settings, uint32_t* at_ms) const;
  // Report 1, 2 or 3 with the current values (GET_REPORT); 0 for another ID.
  uint8_t current_report(uint8_t report_id, const PersonalityProfile& profile,
                         uint8_t report[kMaxInputReportLength]) const;

 private:
  static constexpr uint8_t kZeroRepeats = 4;  // rounds two and three of the return to centre

  bool repeating() const { return moving_ || zero_repeats_left_ > 0; }
  bool repeat_due(const BridgeSettings& settings, bool repeat_allowed, uint32_t now_ms) const;
  void make_due(uint8_t report_id);
  uint8_t build_motion_report(uint8_t report_id, bool keep_alive,
                              uint8_t report[kMaxInputReportLength]);

  int16_t axes_[kAxisCount] = {};
  bool moving_ = false;   // some axis is not 0
  bool changed_[2] = {};  // per motion report: values changed since it was sent
  uint32_t usages_ = 0;
  uint32_t sent_usages_ = 0;
  uint8_t due_[3] = {};  // report IDs, oldest first
  uint8_t due_count_ = 0;
  bool keep_alive_next_[2] = {};  // per motion report: the next unchanged repeat is changed
  uint8_t zero_repeats_left_ = 0;
  uint8_t next_repeat_id_ = kTranslationReportId;
  uint32_t last_motion_report_ms_ = 0;
};

}  // namespace ballmouse
