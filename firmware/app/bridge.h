// The bridge application: the serial device's events through protocol/bridge_mapping.h into
// the report pacer, the HID reports the host reads and writes (LED, settings, vendor features),
// the settings and their EEPROM copy, re-enumeration when the USB identity changes, the
// bootloader request, the default-restore chord and the board LED. main.cpp runs its tasks in a
// loop.
#pragma once

#include <stdint.h>

#include "firmware/app/defaults_chord.h"
#include "firmware/app/device_link.h"
#include "firmware/app/status_pattern.h"
#include "protocol/bridge_settings.h"
#include "protocol/report_pacer.h"

namespace ballmouse {

class Bridge {
 public:
  // Loads the settings and sets the USB identity; the caller then starts USB.
  void init(uint32_t now_ms);

  // Decodes the bytes the device has sent, up to the first that yields events; a report those
  // make due goes into the IN bank before anything else is done about them.
  void serial_task(uint32_t now_ms);
  // Puts the report that is due into the IN bank, if the bank is free.
  void report_task(uint32_t now_ms);
  // While the line is idle after a byte: the report the packet's completing byte would make due,
  // worked out ahead (DeviceLink::predict_motion), so that when that byte comes its report goes
  // into the bank before the packet is even decoded.
  void prepare_early_report();
  // Probing and device upkeep, the chord, the EEPROM writer, re-enumeration, the LED.
  void upkeep_task(uint32_t now_ms);
  // A report is due but the IN bank is still full: the main loop waits for the host's poll.
  bool report_waiting(uint32_t now_ms) const;

  // HID class callbacks (usb/hid_device.h).
  uint8_t get_report(uint8_t report_type, uint8_t report_id, uint8_t* buffer, uint8_t capacity);
  bool set_report(uint8_t report_type, uint8_t report_id, const uint8_t* data, uint8_t length);
  void host_configured();

  // Delays of the re-enumeration after a change of USB identity (docs/bridge.md §6).
  static constexpr uint32_t kDetachDelayMs = 20;
  static constexpr uint32_t kDetachedMs = 250;
  // What counts as an error on the LED, and for how long it shows.
  static constexpr uint32_t kErrorShownMs = 5000;
  static constexpr uint8_t kMalformedBurst = 4;
  static constexpr uint32_t kMalformedWindowMs = 1000;
  static constexpr uint32_t kAcknowledgeShownMs = 2000;

 private:
  enum class Reenumeration : uint8_t { none, due, detached };

  // What an event means for the reports (first, for latency), and for the rest of the bridge.
  void queue_reports(const Event& event);
  void note_event(const Event& event, uint32_t now_ms);
  void apply_settings(const BridgeSettings& settings, uint32_t now_ms);
  void note_error(uint32_t now_ms);
  void note_malformed(uint32_t now_ms);
  void reenumerate(uint32_t now_ms);
  BridgeStatus status() const;
  bool repeat_allowed() const { return early_prepared_ && !early_due_; }

  BridgeSettings settings_ = default_bridge_settings();
  DeviceLink link_;
  ReportPacer pacer_;
  DefaultsChord chord_;
  uint32_t now_ms_ = 0;          // of the task that runs the HID callbacks
  bool early_due_ = false;       // early_axes_ hold the motion that early_byte_ would bring
  bool early_prepared_ = false;  // predicted since the last byte
  uint8_t early_byte_ = 0;
  int16_t early_axes_[kAxisCount] = {};
  bool host_led_ = false;
  bool device_ready_seen_ = false;
  Reenumeration reenumeration_ = Reenumeration::none;
  bool bootloader_requested_ = false;  // the detach ends in the bootloader, not a new attach
  uint32_t reenumeration_since_ms_ = 0;
  bool error_shown_ = false;
  uint32_t last_error_ms_ = 0;
  uint8_t malformed_count_ = 0;
  uint32_t malformed_window_ms_ = 0;
  uint16_t assert_failures_seen_ = 0;
  bool acknowledging_ = false;
  uint32_t acknowledged_ms_ = 0;
};

}  // namespace ballmouse
