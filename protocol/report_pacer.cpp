#include "report_pacer.h"

#include "bridge_mapping.h"

namespace ballmouse {
namespace {

constexpr int kAxesPerReport = 3;

// Index into the per-report arrays: 0 for report 1, 1 for report 2.
uint8_t motion_index(uint8_t report_id) {
  return report_id == kTranslationReportId ? 0 : 1;
}

uint8_t other_motion_report(uint8_t report_id) {
  return report_id == kTranslationReportId ? kRotationReportId : kTranslationReportId;
}

// Copies one report's three axes; true when any of them changed. `any` collects their bits.
bool take_axes(const int16_t* from, int16_t* to, int16_t& any) {
  bool changed = false;
  for (int i = 0; i < kAxesPerReport; ++i) {
    changed |= from[i] != to[i];
    to[i] = from[i];
    any = static_cast<int16_t>(any | from[i]);
  }
  return changed;
}

}  // namespace

void ReportPacer::restart(uint32_t now_ms) {
  *this = ReportPacer{};
  last_motion_report_ms_ = now_ms;
}

void ReportPacer::resend_state(uint32_t now_ms) {
  sent_usages_ = 0;
  due_count_ = 0;
  zero_repeats_left_ = 0;
  last_motion_report_ms_ = now_ms;
  if (usages_ != 0) make_due(kButtonReportId);
  changed_[0] = changed_[1] = moving_;
  if (moving_) {
    make_due(kTranslationReportId);
    make_due(kRotationReportId);
  }
}

void ReportPacer::make_due(uint8_t report_id) {
  for (uint8_t i = 0; i < due_count_; ++i) {
    if (due_[i] == report_id) return;
  }
  if (due_count_ < sizeof due_) due_[due_count_++] = report_id;
}

void ReportPacer::on_motion(const int16_t hid_axes[kAxisCount]) {
  const bool was_moving = moving_;
  int16_t any = 0;
  const bool translation_changed = take_axes(hid_axes + kHidX, axes_ + kHidX, any);
  const bool rotation_changed = take_axes(hid_axes + kHidRx, axes_ + kHidRx, any);
  moving_ = any != 0;
  if (translation_changed) {
    changed_[0] = true;
    make_due(kTranslationReportId);
  }
  if (rotation_changed) {
    changed_[1] = true;
    make_due(kRotationReportId);
  }
  if (moving_) {
    zero_repeats_left_ = 0;
  } else if (was_moving) {
    // The first zero round goes at once: the changed report first, then the other.
    make_due(kTranslationReportId);
    make_due(kRotationReportId);
    zero_repeats_left_ = kZeroRepeats;
  }
}

void ReportPacer::on_buttons(uint32_t usages) {
  usages_ = usages;
  if (usages_ != sent_usages_) make_due(kButtonReportId);
}

bool ReportPacer::repeat_due(const BridgeSettings& settings, bool repeat_allowed,
                             uint32_t now_ms) const {
  return repeating() && repeat_allowed &&
         now_ms - last_motion_report_ms_ >= settings.report_period_ms;
}

bool ReportPacer::report_due(const BridgeSettings& settings, bool repeat_allowed,
                             uint32_t now_ms) const {
  return due_count_ > 0 || repeat_due(settings, repeat_allowed, now_ms);
}

bool ReportPacer::next_repeat(const BridgeSettings& settings, uint32_t* at_ms) const {
  if (!repeating()) return false;
  *at_ms = last_motion_report_ms_ + settings.report_period_ms;
  return true;
}

uint8_t ReportPacer::take_report(const BridgeSettings& settings, const PersonalityProfile& profile,
                                 bool repeat_allowed, uint32_t now_ms,
                                 uint8_t report[kMaxInputReportLength]) {
  uint8_t report_id;
  if (due_count_ > 0) {
    report_id = due_[0];
    --due_count_;
    for (uint8_t i = 0; i < due_count_; ++i)
      due_[i] = due_[i + 1];
    if (report_id == kButtonReportId) {
      sent_usages_ = usages_;
      return static_cast<uint8_t>(encode_button_report(profile, usages_, report));
    }
  } else {
    if (!repeat_due(settings, repeat_allowed, now_ms)) return 0;
    if (!moving_) --zero_repeats_left_;
    report_id = next_repeat_id_;
  }
  last_motion_report_ms_ = now_ms;
  return build_motion_report(report_id, settings.keep_alive, report);
}

uint8_t ReportPacer::build_motion_report(uint8_t report_id, bool keep_alive,
                                         uint8_t report[kMaxInputReportLength]) {
  const uint8_t index = motion_index(report_id);
  next_repeat_id_ = other_motion_report(report_id);
  const int16_t* values = axes_;
  int16_t kept_alive[kAxisCount];
  if (changed_[index]) {
    changed_[index] = false;
    keep_alive_next_[index] = true;
  } else {
    if (keep_alive && keep_alive_next_[index]) {
      for (int i = 0; i < kAxisCount; ++i)
        kept_alive[i] = axes_[i];
      apply_keep_alive(kept_alive);
      values = kept_alive;
    }
    keep_alive_next_[index] = !keep_alive_next_[index];
  }
  if (report_id == kTranslationReportId) {
    encode_translation_report(values, report);
  } else {
    encode_rotation_report(values, report);
  }
  return kAxisReportLength;
}

uint8_t ReportPacer::current_report(uint8_t report_id, const PersonalityProfile& profile,
                                    uint8_t report[kMaxInputReportLength]) const {
  switch (report_id) {
    case kTranslationReportId:
      encode_translation_report(axes_, report);
      return kAxisReportLength;
    case kRotationReportId:
      encode_rotation_report(axes_, report);
      return kAxisReportLength;
    case kButtonReportId:
      return static_cast<uint8_t>(encode_button_report(profile, usages_, report));
    default:
      return 0;
  }
}

}  // namespace ballmouse
