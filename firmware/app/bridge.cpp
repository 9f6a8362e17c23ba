#include "firmware/app/bridge.h"

#include "firmware/app/settings_store.h"
#include "firmware/drivers/bootloader.h"
#include "firmware/drivers/eeprom_store.h"
#include "firmware/drivers/status_led.h"
#include "firmware/drivers/uart.h"
#include "firmware/drivers/watchdog.h"
#include "firmware/usb/hid_device.h"
#include "firmware/usb/usb_descriptors.h"
#include "firmware/usb/usb_types.h"
#include "firmware/usb/usbd.h"
#include "protocol/bridge_mapping.h"
#include "protocol/hid_descriptor.h"

namespace ballmouse {
namespace {

// Every identity has its own VID:PID (bridge_settings.h), so the IDs tell identities apart.
bool same_usb_id(UsbId a, UsbId b) {
  return a.vendor == b.vendor && a.product == b.product;
}

uint8_t count_bits(uint32_t bits) {
  uint8_t count = 0;
  for (; bits != 0; bits &= bits - 1)
    ++count;
  return count;
}

bool is_bootloader_request(const uint8_t* payload) {
  uint32_t value = 0;
  for (size_t i = kBootloaderRequestLength; i-- > 0;)
    value = value << 8 | payload[i];
  return value == kBootloaderRequestMagic;
}

bool is_malformed(ErrorCode error) {
  switch (error) {
    case ErrorCode::packet_too_long:
    case ErrorCode::bad_length:
    case ErrorCode::bad_escape:
    case ErrorCode::bad_nibble:
    case ErrorCode::bad_checksum:
    case ErrorCode::bad_xor:
      return true;
    default:
      return false;
  }
}

}  // namespace

void Bridge::init(uint32_t now_ms) {
  now_ms_ = now_ms;
  settings_ = settings_load();
  usb_descriptors_set_identity(settings_);
  pacer_.restart(now_ms);
  link_.start(now_ms);
  if (watchdog_caused_reset()) note_error(now_ms);
}

void Bridge::serial_task(uint32_t now_ms) {
  now_ms_ = now_ms;
  // A byte is stamped with the next whole millisecond: the waits the link counts from a byte
  // (the initializer's 5 s before the 4000's `M`, the 3 s presence rule) are then never short of
  // their length, wherever in its millisecond the byte fell. DeviceLink keeps its clock from
  // running behind its stamps.
  const uint32_t byte_ms = now_ms + 1;
  EventBuffer events;
  uint8_t byte;
  while (uart_read(&byte)) {
    // The decoder, fed this byte, gives the motion predicted for it: its report goes first, and
    // the decoder's own motion event needs no second mapping.
    const bool early = early_due_ && byte == early_byte_;
    if (early) {
      pacer_.on_motion(early_axes_);
      report_task(now_ms);
    }
    early_due_ = false;
    early_prepared_ = false;
    link_.on_byte(byte, byte_ms, events);
    if (events.count == 0) continue;
    for (uint8_t i = 0; i < events.count; ++i) {
      const Event& event = events.events[i];
      if (!(early && event.type == EventType::motion)) queue_reports(event);
    }
    report_task(now_ms);
    link_.note_events(events, byte_ms);
    for (uint8_t i = 0; i < events.count; ++i)
      note_event(events.events[i], now_ms);
    return;
  }
}

void Bridge::prepare_early_report() {
  if (early_prepared_ || uart_rx_available()) return;
  early_prepared_ = true;
  int16_t canonical[kAxisCount];
  if (!link_.predict_motion(&early_byte_, canonical)) return;
  map_motion(settings_, link_.family(), canonical, early_axes_);
  early_due_ = true;
}

void Bridge::queue_reports(const Event& event) {
  if (event.type == EventType::motion) {
    int16_t hid_axes[kAxisCount];
    map_motion(settings_, link_.family(), event.axes, hid_axes);
    pacer_.on_motion(hid_axes);
  } else if (event.type == EventType::buttons) {
    pacer_.on_buttons(map_buttons(usb_descriptors_profile(), link_.model(), event.mask));
  }
}

void Bridge::note_event(const Event& event, uint32_t now_ms) {
  if (event.type == EventType::buttons) {
    // The chord counts physical buttons: generic numbering, with the 3003's Right merged.
    chord_.on_buttons(count_bits(map_buttons(Personality::generic, link_.model(), event.mask)),
                      now_ms);
  } else if (event.type == EventType::error) {
    if (event.error == ErrorCode::device_error) {
      note_error(now_ms);
    } else if (is_malformed(event.error)) {
      note_malformed(now_ms);
    }
  }
}

void Bridge::report_task(uint32_t now_ms) {
  now_ms_ = now_ms;
  if (!hid_ready()) return;
  uint8_t report[kMaxInputReportLength];
  const uint8_t length =
      pacer_.take_report(settings_, usb_descriptors_profile(), repeat_allowed(), now_ms, report);
  if (length > 0) hid_report_send(report, length);
}

bool Bridge::report_waiting(uint32_t now_ms) const {
  return hid_active() && pacer_.report_due(settings_, repeat_allowed(), now_ms);
}

void Bridge::upkeep_task(uint32_t now_ms) {
  now_ms_ = now_ms;
  uart_task(now_ms);
  const DeviceLink::News news = link_.task(now_ms);
  if (news != DeviceLink::News::none) {
    early_due_ = false;
    // A silent or absent device: zero motion, and once gone no buttons (docs/bridge.md §5).
    const int16_t rest[kAxisCount] = {};
    pacer_.on_motion(rest);
  }
  if (news == DeviceLink::News::gone) {
    pacer_.on_buttons(0);
    chord_.on_device_lost();
  }
  if (!device_ready_seen_ && link_.state() == DeviceLink::State::ready) {
    device_ready_seen_ = true;
    chord_.on_device_ready(now_ms);
  }
  if (chord_.completed(now_ms)) {
    acknowledging_ = true;
    acknowledged_ms_ = now_ms;
    apply_settings(default_bridge_settings(), now_ms);
  }
  eeprom_store_task();
  reenumerate(now_ms);

  if (usbd_assert_failures() != assert_failures_seen_) {
    assert_failures_seen_ = usbd_assert_failures();
    note_error(now_ms);
  }
  if (error_shown_ && now_ms - last_error_ms_ >= kErrorShownMs) error_shown_ = false;
  if (acknowledging_ && now_ms - acknowledged_ms_ >= kAcknowledgeShownMs) acknowledging_ = false;
  status_led_set(status_led_lit(status(), now_ms));
}

BridgeStatus Bridge::status() const {
  if (usbd_suspended()) return BridgeStatus::suspended;
  if (acknowledging_) return BridgeStatus::acknowledged;
  if (error_shown_) return BridgeStatus::error;
  return link_.state() == DeviceLink::State::ready ? BridgeStatus::ready : BridgeStatus::searching;
}

void Bridge::note_error(uint32_t now_ms) {
  error_shown_ = true;
  last_error_ms_ = now_ms;
}

void Bridge::note_malformed(uint32_t now_ms) {
  if (malformed_count_ == 0 || now_ms - malformed_window_ms_ >= kMalformedWindowMs) {
    malformed_count_ = 0;
    malformed_window_ms_ = now_ms;
  }
  if (++malformed_count_ >= kMalformedBurst) {
    malformed_count_ = 0;
    note_error(now_ms);
  }
}

void Bridge::apply_settings(const BridgeSettings& settings, uint32_t now_ms) {
  settings_ = settings;
  early_prepared_ = false;  // mapped with the old settings
  early_due_ = false;
  settings_save(settings_);
  if (!same_usb_id(bridge_usb_id(settings_), usb_descriptors_usb_id()) &&
      reenumeration_ == Reenumeration::none) {
    reenumeration_ = Reenumeration::due;
    reenumeration_since_ms_ = now_ms;
  }
}

// After a change of identity: let the request's status stage finish, drop off the bus, and come
// back as the new device, so the host reads the new descriptors (docs/bridge.md §1). After the
// bootloader request, the bootloader takes the bus instead (docs/bridge.md §6.1).
void Bridge::reenumerate(uint32_t now_ms) {
  switch (reenumeration_) {
    case Reenumeration::none:
      return;
    case Reenumeration::due:
      if (usbd_busy() || now_ms - reenumeration_since_ms_ < kDetachDelayMs) return;
      usbd_disconnect();
      reenumeration_ = Reenumeration::detached;
      reenumeration_since_ms_ = now_ms;
      return;
    case Reenumeration::detached:
      if (now_ms - reenumeration_since_ms_ < kDetachedMs) return;
      if (bootloader_requested_) bootloader_enter();
      usb_descriptors_set_identity(settings_);
      pacer_.restart(now_ms);
      reenumeration_ = Reenumeration::none;
      usbd_connect();
      return;
  }
}

uint8_t Bridge::get_report(uint8_t report_type, uint8_t report_id, uint8_t* buffer,
                           uint8_t capacity) {
  const PersonalityProfile& profile = usb_descriptors_profile();
  if (capacity < kMaxInputReportLength) return 0;
  switch (report_type) {
    case kHidInputReport:
      return pacer_.current_report(report_id, profile, buffer);
    case kHidOutputReport:
      if (report_id != kLedReportId) return 0;
      encode_led_report(host_led_, buffer);
      return kLedReportLength;
    case kHidFeatureReport: {
      const size_t length = feature_report_length(profile, report_id);
      if (length == 0 || length + 1 > capacity) return 0;
      buffer[0] = report_id;
      if (report_id == kSettingsReportId) {
        encode_bridge_settings(settings_, buffer + 1);
      } else {
        // docs/bridge.md §2: the 3Dconnexion vendor features read as zeros.
        for (size_t i = 1; i <= length; ++i)
          buffer[i] = 0;
      }
      return static_cast<uint8_t>(length + 1);
    }
    default:
      return 0;
  }
}

bool Bridge::set_report(uint8_t report_type, uint8_t report_id, const uint8_t* data,
                        uint8_t length) {
  const PersonalityProfile& profile = usb_descriptors_profile();
  if (length == 0 || data[0] != report_id) return false;
  if (report_type == kHidOutputReport) {
    bool led_on = false;
    if (report_id != kLedReportId || length != kLedReportLength ||
        !decode_led_report(data, length, &led_on)) {
      return false;
    }
    host_led_ = led_on;
    link_.set_host_led(led_on);
    return true;
  }
  if (report_type != kHidFeatureReport) return false;
  const size_t expected = feature_report_length(profile, report_id);
  if (expected == 0 || length != expected + 1) return false;
  if (report_id == kBootloaderReportId) {
    if (!is_bootloader_request(data + 1)) return false;
    bootloader_requested_ = true;
    reenumeration_ = Reenumeration::due;
    reenumeration_since_ms_ = now_ms_;
    return true;
  }
  if (report_id != kSettingsReportId) return true;  // vendor features: accepted, ignored
  BridgeSettings settings = settings_;
  if (decode_bridge_settings(data + 1, expected, &settings) != SettingsError::none) return false;
  apply_settings(settings, now_ms_);
  return true;
}

void Bridge::host_configured() {
  pacer_.resend_state(now_ms_);
}

}  // namespace ballmouse
