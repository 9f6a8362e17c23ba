// Motion latency of the real firmware in simulation (issue 3, "Done when"): simulated cycles from
// the stop bit of the byte that ends a motion packet (the final CR; a SpaceOrb `D` has none, its
// last byte ends it) to the first report whose values changed being readable on the IN
// endpoint, over a long run with the cap always moving, so the device sends at its full rate.
//
// The host polls the IN endpoint after every instruction, so the wait for a real host's next
// 1 ms poll is left out, as the issue asks; the time a changed report waits for the bank to empty
// counts. simavr charges no interrupt response or wake-up cycles (docs/testing.md §5.6.11), so the
// figures are 4 to 8 cycles (0.25-0.5 us) better than silicon.
//
// Every changed packet the device sent in the run counts: the run goes on for a moment with the
// cap held, so the last packets' reports can appear, and a changed packet whose report never
// appears is named and fails the run.
//
// Usage: bridge_latency_bench [--seconds N] [model ...]   (default: every model, 20 s each)
// Exits 1 when a worst case exceeds the 100 us, or a changed packet has no report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "tests/firmware/harness/reference_reports.h"
#include "tests/firmware/harness/sessions.h"
#include "tests/firmware/harness/simulated_bridge.h"

namespace ballmouse::sim {
namespace {

constexpr double kLimitMicroseconds = 100.0;
constexpr Cycles kReadyWithin = milliseconds(12000);
constexpr Cycles kStateStep = milliseconds(1);
// Long enough for the reports of the run's last packet: a packet takes under 20 ms at 9600 baud.
constexpr Cycles kDrain = milliseconds(50);

// The cap's motion: for one second only the translation moves, for one second only the
// rotation, then both, so that each report is sometimes the only one that changed.
emulator::PhysicalState moving_state(Family family, Cycles now) {
  const double t = to_microseconds(now) / 1e6;
  const double amplitude = family == Family::spaceball ? 6000 : 350;
  const int phase = static_cast<int>(t) % 3;
  const double frozen = std::floor(t);
  emulator::PhysicalState state;
  for (int i = 0; i < kAxisCount; ++i) {
    const bool translation = i < 3;
    const bool moves = phase == 2 || (phase == 0) == translation;
    const double at = moves ? t : frozen;
    const double period = 0.7 + 0.23 * i;
    const double scale =
        translation ? amplitude : amplitude / (family == Family::spaceball ? 5 : 1);
    state.raw[static_cast<std::size_t>(i)] =
        static_cast<std::int16_t>(scale * std::sin(2 * std::numbers::pi * at / period + i));
  }
  return state;
}

struct Latencies {
  std::vector<double> first;   // the first changed report
  std::vector<double> second;  // the other one, when both changed
  int wrong = 0;               // a changed report whose values were not the packet's
  int missing = 0;             // a changed packet with no report for a changed half
};

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1))];
}

bool measure(std::string_view model, Cycles duration, Latencies& latencies) {
  SimulatedBridge bridge;
  bridge.connect_device(model);
  const EnumeratedDevice device = bridge.enumerate();
  if (!device.ok() || !bridge.wait_until_device_ready(kReadyWithin)) {
    std::fprintf(stderr, "%s: the bridge did not come up with the device\n",
                 std::string(model).c_str());
    return false;
  }
  const Family family = bridge.serial().device()->family();
  UsbHost& usb = bridge.usb();
  usb.stop_polling();
  std::vector<InputReport> reports;
  const Cycles start = bridge.board().now();
  const Cycles end = start + duration;
  Cycles next_state = start;
  while (bridge.board().now() < end + kDrain) {
    if (bridge.board().now() >= next_state && bridge.board().now() < end) {
      bridge.serial().set_state(moving_state(family, bridge.board().now()));
      next_state += kStateStep;
    }
    if (!bridge.board().step()) {
      std::fprintf(stderr, "%s: %s\n", std::string(model).c_str(),
                   bridge.board().stop_reason().c_str());
      return false;
    }
    InputReport report;
    if (usb.poll_now(device.in_endpoint, &report) == Outcome::ok) reports.push_back(report);
  }

  const ExpectedReports expected =
      expected_reports(family, bridge.serial().device_output(),
                       bridge.serial().device_output_times(), default_bridge_settings());
  for (std::size_t k = 1; k < expected.motion.size(); ++k) {
    const ExpectedMotion& packet = expected.motion[k];
    if (packet.at < start || packet.at >= end) continue;
    const auto& before = expected.motion[k - 1].hid;
    const bool translation = !std::equal(before.begin(), before.begin() + 3, packet.hid.begin());
    const bool rotation = !std::equal(before.begin() + 3, before.end(), packet.hid.begin() + 3);
    if (!translation && !rotation) continue;
    std::vector<const InputReport*> changed;
    for (const InputReport& report : reports) {
      if (report.readable_at < packet.at) continue;
      if ((report.bytes[0] == kTranslationReportId && translation) ||
          (report.bytes[0] == kRotationReportId && rotation)) {
        if (std::find_if(changed.begin(), changed.end(), [&](const InputReport* r) {
              return r->bytes[0] == report.bytes[0];
            }) == changed.end()) {
          changed.push_back(&report);
        }
      }
      if (changed.size() == static_cast<std::size_t>(translation + rotation)) break;
    }
    if (changed.size() != static_cast<std::size_t>(translation + rotation)) {
      if (++latencies.missing <= 5) {
        std::fprintf(stderr, "%s: the packet that ended at %.1f us has no report for its %s\n",
                     std::string(model).c_str(), to_microseconds(packet.at - start),
                     changed.empty() ? "change" : "second changed half");
      }
      if (changed.empty()) continue;
    }
    for (const InputReport* report : changed) {
      std::int16_t axes[kAxisCount] = {};
      decode_axis_report(report->bytes.data(), report->bytes.size(), axes);
      const int first = report->bytes[0] == kTranslationReportId ? 0 : 3;
      if (!std::equal(axes + first, axes + first + 3, packet.hid.begin() + first)) {
        ++latencies.wrong;
      }
    }
    latencies.first.push_back(to_microseconds(changed[0]->readable_at - packet.at));
    if (changed.size() == 2) {
      latencies.second.push_back(to_microseconds(changed[1]->readable_at - packet.at));
    }
  }
  return !latencies.first.empty();
}

}  // namespace
}  // namespace ballmouse::sim

int main(int argc, char** argv) {
  using namespace ballmouse::sim;
  Cycles duration = milliseconds(20000);
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--seconds" && i + 1 < argc) {
      duration = milliseconds(static_cast<std::uint64_t>(std::atoi(argv[++i])) * 1000);
    } else {
      models.push_back(argument);
    }
  }
  if (models.empty()) models.assign(std::begin(kAllModels), std::end(kAllModels));

  std::printf("CR stop bit to the first changed report readable (us, simulated, 16 MHz)\n");
  std::printf("%-16s %8s %8s %8s %8s   %s\n", "model", "packets", "min", "median", "max",
              "second report median/max");
  bool within_limit = true;
  for (const std::string& model : models) {
    Latencies latencies;
    if (!measure(model, duration, latencies)) return 2;
    const double worst = percentile(latencies.first, 1.0);
    std::printf("%-16s %8zu %8.1f %8.1f %8.1f", model.c_str(), latencies.first.size(),
                percentile(latencies.first, 0.0), percentile(latencies.first, 0.5), worst);
    if (!latencies.second.empty()) {
      std::printf("   %.1f / %.1f", percentile(latencies.second, 0.5),
                  percentile(latencies.second, 1.0));
    }
    if (latencies.wrong) std::printf("   (%d reports with other values)", latencies.wrong);
    if (latencies.missing) std::printf("   (%d packets without a report)", latencies.missing);
    std::printf("\n");
    within_limit &= worst <= kLimitMicroseconds && latencies.wrong == 0 && latencies.missing == 0;
  }
  return within_limit ? 0 : 1;
}
