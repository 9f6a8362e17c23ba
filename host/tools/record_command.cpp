// `ballmouse record --out FILE [--hid PATH | --serial PORT | --spacenav | --replay FILE]`: writes
// what a 6-DOF device sends to a recording (host/input/recording.h), as the source delivers it,
// before any input mapping; `ballmouse monitor --replay FILE` plays it back with its timing.
// Errors go to stderr, not into the recording. The file is written beside FILE and takes its
// place when the recording ends, so a run that never reached a device leaves FILE as it was.
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.h"
#include "commands.h"
#include "device_watch.h"
#include "host/common/atomic_file.h"
#include "host/input/open_source.h"
#include "host/input/recording.h"
#include "host/input/source_options.h"
#include "stop_signal.h"

namespace ballmouse {

namespace {

constexpr const char* kName = "ballmouse record: ";
constexpr std::chrono::milliseconds kWaitSlice{100};

struct RecordOptions {
  input::SourceChoice choice;
  std::string out;
  std::optional<double> duration;
};

int run_record(const RecordOptions& options) {
  ReplacementFile file(options.out);
  if (!file.error().empty()) {
    std::cerr << kName << file.error() << '\n';
    return kExitFailure;
  }
  std::unique_ptr<input::Source> source;
  try {
    source = input::open_source(options.choice);
  } catch (const std::invalid_argument& error) {
    std::cerr << kName << error.what() << '\n';
    return kExitUsage;
  } catch (const std::runtime_error& error) {
    std::cerr << kName << error.what() << '\n';
    return kExitFailure;
  }
  if (!input::names_a_source(options.choice)) {
    std::cerr << kName << "no source named, so reading " << source->describe()
              << "; choose with --hid PATH, --serial PORT, --spacenav or --replay FILE\n";
  }
  std::cerr << kName << "recording " << source->describe() << " to " << options.out
            << "; stop with Ctrl-C\n";

  install_stop_handlers();
  const auto start = input::Clock::now();
  const std::optional<input::Clock::time_point> deadline = stop_deadline(start, options.duration);
  DeviceWatch watch(kName);
  std::size_t written = 0;
  std::vector<input::InputEvent> events;
  bool more = true;
  while (more && !stop_requested() && (!deadline || input::Clock::now() < *deadline)) {
    events.clear();
    more = source->wait(events, kWaitSlice);
    for (const input::InputEvent& event : events) {
      if (!watch.take(event)) continue;
      if (!file.write(input::recorded_event_line(event, start))) {
        std::cerr << kName << file.error() << '\n';
        return kExitFailure;
      }
      ++written;
    }
  }
  const double seconds = std::chrono::duration<double>(input::Clock::now() - start).count();
  if (!watch.device_seen()) {
    std::cerr << kName << watch.nothing_seen(*source, seconds) << "; " << options.out
              << " is left as it was\n";
    return kExitFailure;
  }
  if (const std::string error = file.commit(); !error.empty()) {
    std::cerr << kName << error << '\n';
    return kExitFailure;
  }
  std::cerr << kName << written << " events in " << static_cast<int>(seconds + 0.5)
            << " s written to " << options.out << '\n';
  return kExitSuccess;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RecordOptions>();
  CLI::App* command = app.add_subcommand(
      "record", "Record what a 6-DOF device sends, for `ballmouse monitor --replay`");
  command->add_option("--out", options->out, "The recording to write (replaced when it ends)")
      ->required();
  input::add_source_options(*command, options->choice);
  command->add_option("--duration", options->duration, "Stop after this many seconds")
      ->check(positive_seconds());
  command->callback([options, &exit_code] { exit_code = run_record(*options); });
}

}  // namespace ballmouse
