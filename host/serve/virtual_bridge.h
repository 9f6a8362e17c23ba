// The bridge of firmware/app/bridge.h without its hardware, for `ballmouse serve`: the serial
// device's events through the same mapping (protocol/bridge_mapping.h) into the same report
// pacer (protocol/report_pacer.h), and the same answers to the host's reports: the input reports
// by GET_REPORT, the LED output report, feature report 0x42 with the settings, and the vendor
// features read as zeros. What the bridge keeps in EEPROM the caller keeps in a file, and what
// re-enumeration does on USB the caller does by creating the uhid device again.
//
// There is no single IN bank to keep free here (a uhid write never waits for a poll), so repeats
// are never held back for a packet's report (docs/bridge.md §5).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "host/input/source.h"
#include "host/serve/uhid_events.h"
#include "protocol/bridge_settings.h"
#include "protocol/personality_profile.h"
#include "protocol/report_pacer.h"

namespace ballmouse::serve {

class VirtualBridge {
 public:
  VirtualBridge(const BridgeSettings& settings, std::uint32_t now_ms);

  const BridgeSettings& settings() const { return settings_; }
  // The personality's row for the current settings: what the device is created with.
  const PersonalityProfile& profile() const { return profile_; }
  bool host_led() const { return host_led_; }

  // A motion or buttons event of the serial session, with what its decoders know.
  void on_event(const input::InputEvent& event, Family family, Model model);
  // No device: zero motion and no buttons (docs/bridge.md §5).
  void on_device_lost();
  // The device was (re)created, or a reader opened it: what is not at rest is due again.
  void on_host_opened(std::uint32_t now_ms);

  // The input report due now, report ID first, or an empty one.
  std::vector<std::uint8_t> take_report(std::uint32_t now_ms);
  // How long until take_report may have a report without a new event; nothing when it will not.
  std::optional<std::uint32_t> next_report_in_ms(std::uint32_t now_ms) const;

  // GET_REPORT: the report with its ID first, or nothing when the descriptor has no such report.
  std::optional<std::vector<std::uint8_t>> get_report(UhidReportType type,
                                                      std::uint8_t report_id) const;
  enum class SetReport { refused, accepted, new_settings };
  // SET_REPORT, or an output report: the LED takes effect at once; valid settings come back in
  // `settings` for the caller to keep (in a file, as the bridge keeps them in EEPROM) and then
  // apply_settings().
  SetReport set_report(UhidReportType type, std::span<const std::uint8_t> report,
                       BridgeSettings& settings);
  void apply_settings(const BridgeSettings& settings);

 private:
  BridgeSettings settings_;
  PersonalityProfile profile_;
  ReportPacer pacer_;
  bool host_led_ = false;
};

}  // namespace ballmouse::serve
