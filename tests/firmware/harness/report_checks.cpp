#include "report_checks.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace ballmouse::sim {

namespace {

bool matches(const AxisTriple& observed, const AxisTriple& expected) {
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] == 0 ? observed[i] != 0 : std::abs(observed[i] - expected[i]) > 1) {
      return false;
    }
  }
  return true;
}

AxisTriple half(const std::array<std::int16_t, kAxisCount>& hid, int first) {
  return {hid[static_cast<std::size_t>(first)], hid[static_cast<std::size_t>(first + 1)],
          hid[static_cast<std::size_t>(first + 2)]};
}

template <typename Value>
struct Timed {
  Cycles at;
  Value value;
};

// The shared part of check_motion and check_buttons: `expected` in time order, the state
// before the first entry being `rest`.
template <typename Value>
void check_stream(const std::string& what, const std::vector<Timed<Value>>& expected,
                  const std::vector<Timed<Value>>& observed, const Value& rest,
                  const std::function<bool(const Value&, const Value&)>& same,
                  const std::function<std::string(const Value&)>& show, Cycles from, Cycles until,
                  std::vector<std::string>& problems) {
  for (const Timed<Value>& report : observed) {
    if (report.at < from || report.at >= until) continue;
    const auto next = std::upper_bound(expected.begin(), expected.end(), report.at,
                                       [](Cycles at, const Timed<Value>& e) { return at < e.at; });
    const std::ptrdiff_t k = next - expected.begin() - 1;
    const Value& newest = k >= 0 ? expected[static_cast<std::size_t>(k)].value : rest;
    const Value& previous = k >= 1 ? expected[static_cast<std::size_t>(k - 1)].value : rest;
    if (!same(report.value, newest) && !same(report.value, previous)) {
      problems.push_back(what + " at " + at_ms(report.at) + " reads " + show(report.value) +
                         ", but the device's state then was " + show(newest) +
                         (k >= 1 ? " (before that " + show(previous) + ")" : ""));
    }
  }
  const Value* before = &rest;
  for (const Timed<Value>& change : expected) {
    const bool changed = !same(change.value, *before);
    before = &change.value;
    if (!changed || change.at < from || change.at + kMaxReportDelay >= until) continue;
    const auto shown = std::find_if(observed.begin(), observed.end(), [&](const Timed<Value>& r) {
      return r.at >= change.at && same(r.value, change.value);
    });
    if (shown == observed.end()) {
      problems.push_back("the device's " + show(change.value) + " at " + at_ms(change.at) +
                         " never appeared in " + what);
    } else if (shown->at - change.at > kMaxReportDelay) {
      problems.push_back("the device's " + show(change.value) + " at " + at_ms(change.at) +
                         " reached " + what + " only at " + at_ms(shown->at));
    }
  }
}

std::vector<Timed<AxisTriple>> expected_half(const ExpectedReports& expected, int first) {
  std::vector<Timed<AxisTriple>> states;
  for (const ExpectedMotion& motion : expected.motion) {
    states.push_back({motion.at, half(motion.hid, first)});
  }
  return states;
}

std::vector<Timed<AxisTriple>> observed(const std::vector<AxisReport>& reports) {
  std::vector<Timed<AxisTriple>> states;
  for (const AxisReport& report : reports)
    states.push_back({report.at, report.values});
  return states;
}

std::string hex_usages(std::uint32_t usages) {
  char text[24];
  std::snprintf(text, sizeof text, "buttons 0x%08X", usages);
  return text;
}

}  // namespace

std::string describe(const AxisTriple& values) {
  return "(" + std::to_string(values[0]) + ", " + std::to_string(values[1]) + ", " +
         std::to_string(values[2]) + ")";
}

std::string at_ms(Cycles cycle) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f ms", to_microseconds(cycle) / 1000.0);
  return text;
}

ReportStreams split_reports(const std::vector<InputReport>& reports, Personality personality) {
  ReportStreams streams;
  for (const InputReport& report : reports) {
    const std::vector<std::uint8_t>& bytes = report.bytes;
    const std::uint8_t id = bytes.empty() ? 0 : bytes[0];
    if (id == kTranslationReportId || id == kRotationReportId) {
      std::int16_t axes[kAxisCount] = {};
      if (bytes.size() != kAxisReportLength ||
          !decode_axis_report(bytes.data(), bytes.size(), axes)) {
        streams.problems.push_back("report " + std::to_string(id) + " at " +
                                   at_ms(report.readable_at) + " has " +
                                   std::to_string(bytes.size()) + " bytes");
        continue;
      }
      const int first = id == kTranslationReportId ? kHidX : kHidRx;
      auto& stream = id == kTranslationReportId ? streams.translation : streams.rotation;
      stream.push_back({report.readable_at, {axes[first], axes[first + 1], axes[first + 2]}});
    } else if (id == kButtonReportId) {
      std::uint32_t usages = 0;
      if (bytes.size() != button_report_length(personality) ||
          !decode_button_report(personality, bytes.data(), bytes.size(), &usages)) {
        streams.problems.push_back("report 3 at " + at_ms(report.readable_at) + " has " +
                                   std::to_string(bytes.size()) + " bytes");
        continue;
      }
      streams.buttons.push_back({report.readable_at, usages});
    } else {
      streams.problems.push_back("input report with ID " + std::to_string(id) + " at " +
                                 at_ms(report.readable_at));
    }
  }
  return streams;
}

std::vector<std::string> check_motion(const ExpectedReports& expected, const ReportStreams& streams,
                                      Cycles from, Cycles until) {
  std::vector<std::string> problems;
  const auto same = [](const AxisTriple& a, const AxisTriple& b) { return matches(a, b); };
  const auto show = [](const AxisTriple& v) { return describe(v); };
  check_stream<AxisTriple>("report 1", expected_half(expected, kHidX),
                           observed(streams.translation), AxisTriple{}, same, show, from, until,
                           problems);
  check_stream<AxisTriple>("report 2", expected_half(expected, kHidRx), observed(streams.rotation),
                           AxisTriple{}, same, show, from, until, problems);
  return problems;
}

std::vector<std::string> check_buttons(const ExpectedReports& expected,
                                       const ReportStreams& streams, Cycles from, Cycles until) {
  std::vector<std::string> problems;
  std::vector<Timed<std::uint32_t>> wanted;
  for (const ExpectedButtons& buttons : expected.buttons) {
    wanted.push_back({buttons.at, buttons.usages});
  }
  std::vector<Timed<std::uint32_t>> seen;
  for (const ButtonReport& report : streams.buttons) {
    if (report.at < from || report.at >= until) continue;
    if (!seen.empty() && seen.back().value == report.usages) {
      problems.push_back("report 3 at " + at_ms(report.at) + " repeats " +
                         hex_usages(report.usages) + " unchanged");
    }
    seen.push_back({report.at, report.usages});
  }
  check_stream<std::uint32_t>(
      "report 3", wanted, seen, 0u, [](std::uint32_t a, std::uint32_t b) { return a == b; },
      hex_usages, from, until, problems);
  return problems;
}

std::vector<std::string> check_zero_rounds(const ExpectedReports& expected,
                                           const ReportStreams& streams, Cycles from,
                                           Cycles until) {
  std::vector<std::string> problems;
  const auto at_rest = [](const std::array<std::int16_t, kAxisCount>& hid) {
    return std::all_of(hid.begin(), hid.end(), [](std::int16_t v) { return v == 0; });
  };
  bool moving = false;
  for (std::size_t k = 0; k < expected.motion.size(); ++k) {
    const bool rest = at_rest(expected.motion[k].hid);
    const bool returned = moving && rest;
    moving = !rest;
    if (!returned) continue;
    const Cycles begin = expected.motion[k].at;
    Cycles end = until;
    for (std::size_t next = k + 1; next < expected.motion.size(); ++next) {
      if (!at_rest(expected.motion[next].hid)) {
        end = expected.motion[next].at;
        break;
      }
    }
    if (begin < from || end > until) continue;
    int zero_reports[2] = {0, 0};
    const std::vector<AxisReport>* halves[2] = {&streams.translation, &streams.rotation};
    for (int half = 0; half < 2; ++half) {
      for (const AxisReport& report : *halves[half]) {
        if (report.at < begin || report.at >= end) continue;
        if (report.values == AxisTriple{}) {
          ++zero_reports[half];
        } else {
          problems.push_back("report " + std::to_string(half + 1) + " at " + at_ms(report.at) +
                             " reads " + describe(report.values) +
                             " after the device's zero packet at " + at_ms(begin));
        }
      }
    }
    if (zero_reports[0] != 3 || zero_reports[1] != 3) {
      problems.push_back("after the zero packet at " + at_ms(begin) + ": " +
                         std::to_string(zero_reports[0]) + " zero reports 1 and " +
                         std::to_string(zero_reports[1]) + " zero reports 2, not 3 and 3");
    }
  }
  return problems;
}

}  // namespace ballmouse::sim
