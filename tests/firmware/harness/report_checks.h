// Checks of the input reports a host read against what the bridge must send (docs/bridge.md §5,
// docs/bridge.md §5), each returning a list of problems (empty: as required).
//
// An axis value matches an expected one exactly when the expected value is 0 (an axis at rest is
// never jiggled), and within 1 count otherwise (the keep-alive). A report is judged by the cycle
// its bank was released: it must carry the state of the last packet decoded by then, or of the
// one before (the firmware may still be working on the newest).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "protocol/hid_reports.h"
#include "reference_reports.h"
#include "usb_host.h"

namespace ballmouse::sim {

using AxisTriple = std::array<std::int16_t, 3>;

struct AxisReport {
  Cycles at;  // readable_at
  AxisTriple values;
};

struct ButtonReport {
  Cycles at;
  std::uint32_t usages;
};

struct ReportStreams {
  std::vector<AxisReport> translation;  // report 1
  std::vector<AxisReport> rotation;     // report 2
  std::vector<ButtonReport> buttons;    // report 3
  std::vector<std::string> problems;    // reports of unknown ID or wrong length
};

ReportStreams split_reports(const std::vector<InputReport>& reports, Personality personality);

// Longest time from a packet to the first report that shows its change: the changed report at
// once, the other half after the host's next poll has emptied the bank (docs/bridge.md §5).
constexpr Cycles kMaxReportDelay = milliseconds(3);

// Every report 1 and 2 carries a state the device was in, and every change of state the device
// sent is reported within kMaxReportDelay. Only reports released in [from, until) are judged.
std::vector<std::string> check_motion(const ExpectedReports& expected, const ReportStreams& streams,
                                      Cycles from, Cycles until);
// The same for report 3, which must also never repeat an unchanged state.
std::vector<std::string> check_buttons(const ExpectedReports& expected,
                                       const ReportStreams& streams, Cycles from, Cycles until);
// After every packet that brings the cap back to rest (all six HID values 0 after a state that
// was not), exactly three zero rounds follow, a zero report 1 and a zero report 2 each, and no
// non-zero report, until the next packet that moves it. Rests that begin before `from` or end
// after `until` are not judged.
std::vector<std::string> check_zero_rounds(const ExpectedReports& expected,
                                           const ReportStreams& streams, Cycles from, Cycles until);

std::string describe(const AxisTriple& values);
std::string at_ms(Cycles cycle);

}  // namespace ballmouse::sim
