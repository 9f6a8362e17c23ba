// `ballmouse record --out FILE [--hid PATH | --serial PORT | --spacenav | --replay FILE]`: writes
// what a 6-DOF device sends to a recording (host/input/recording.h), as the source delivers it,
// before any input mapping; `ballmouse monitor --replay FILE` plays it back with its timing.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "host/input/open_source.h"
#include "host/input/recording.h"
#include "source_options.h"
#include "stop_signal.h"

namespace ballmouse {

namespace {

constexpr std::chrono::milliseconds kWaitSlice{100};

struct RecordOptions {
  input::SourceChoice choice;
  std::string out;
  std::optional<double> duration;
};

int run_record(const RecordOptions& options) {
  std::unique_ptr<input::Source> source;
  try {
    source = input::open_source(options.choice);
  } catch (const std::invalid_argument& error) {
    std::cerr << "ballmouse record: " << error.what() << '\n';
    return 2;
  } catch (const std::runtime_error& error) {
    std::cerr << "ballmouse record: " << error.what() << '\n';
    return 1;
  }
  std::ofstream file(options.out, std::ios::trunc);
  if (!file) {
    std::cerr << "ballmouse record: cannot write " << options.out << '\n';
    return 1;
  }
  if (!input::names_a_source(options.choice)) {
    std::cerr << "ballmouse record: no source named, so reading " << source->describe()
              << "; choose with --hid PATH, --serial PORT, --spacenav or --replay FILE\n";
  }
  std::cerr << "ballmouse record: recording " << source->describe() << " to " << options.out
            << "; stop with Ctrl-C\n";

  install_stop_handlers();
  const auto start = input::Clock::now();
  const std::optional<input::Clock::time_point> deadline = stop_deadline(start, options.duration);
  std::size_t written = 0;
  std::vector<input::InputEvent> events;
  bool more = true;
  while (more && !stop_requested() && (!deadline || input::Clock::now() < *deadline)) {
    events.clear();
    more = source->wait(events, kWaitSlice);
    for (const input::InputEvent& event : events) {
      input::write_recorded_event(file, event, start);
      ++written;
    }
    if (!file) {
      std::cerr << "ballmouse record: cannot write " << options.out << '\n';
      return 1;
    }
  }
  const double seconds = std::chrono::duration<double>(input::Clock::now() - start).count();
  std::cerr << "ballmouse record: " << written << " events in " << static_cast<int>(seconds + 0.5)
            << " s written to " << options.out << '\n';
  return 0;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RecordOptions>();
  CLI::App* command = app.add_subcommand(
      "record", "Record what a 6-DOF device sends, for `ballmouse monitor --replay`");
  command->add_option("--out", options->out, "The recording to write (replaced if it exists)")
      ->required();
  add_source_options(*command, options->choice);
  command->add_option("--duration", options->duration, "Stop after this many seconds")
      ->check(CLI::PositiveNumber);
  command->callback([options, &exit_code] { exit_code = run_record(*options); });
}

}  // namespace ballmouse
