// `ballmouse monitor [--hid PATH | --serial PORT | --spacenav | --replay FILE] [--json]`: what a
// 6-DOF device sends, live: a bar per axis and the buttons on a terminal, or JSON lines in the
// schema of `ballmouse decode` with "t" in front, exactly the lines of a recording
// (host/input/recording.h). Motion goes through the user's input mapping
// (host/input/mapping_file.h) unless --raw. Errors go to stderr (on a terminal, into the view).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.h"
#include "commands.h"
#include "device_watch.h"
#include "host/input/mapped_source.h"
#include "host/input/mapping_file.h"
#include "host/input/open_source.h"
#include "host/input/recording.h"
#include "host/input/source_options.h"
#include "monitor_view.h"
#include "stop_signal.h"

namespace ballmouse {

namespace {

using input::InputEvent;

constexpr const char* kName = "ballmouse monitor: ";
constexpr std::chrono::milliseconds kWaitSlice{100};

struct MonitorOptions {
  input::SourceChoice choice;
  bool json = false;
  bool raw = false;
  std::string mapping_file;
  bool print_mapping = false;
  std::optional<double> duration;
};

// For a pipe or a file without --json: a header naming the columns of the motion rows, then
// one plain line per event.
void print_header() {
  std::printf("#%8s %-7s %6s %6s %6s %6s %6s %6s\n", "t", "event", "tx", "ty", "tz", "rx", "ry",
              "rz");
}

void print_line(const InputEvent& event, input::Clock::time_point start) {
  const double seconds = std::chrono::duration<double>(event.time - start).count();
  std::printf("%9.3f ", seconds < 0 ? 0.0 : seconds);
  switch (event.kind) {
    case InputEvent::Kind::motion:
      std::printf("motion  %6d %6d %6d %6d %6d %6d\n", event.axes[0], event.axes[1], event.axes[2],
                  event.axes[3], event.axes[4], event.axes[5]);
      break;
    case InputEvent::Kind::buttons:
      // The held buttons' numbers, "none" when all are released.
      std::printf("buttons");
      for (const int number : event.buttons)
        std::printf(" %d", number);
      std::printf(event.buttons.none() ? " none\n" : "\n");
      break;
    case InputEvent::Kind::connected:
      std::printf("connected: %s (%s)\n", event.device.c_str(), event.message.c_str());
      break;
    case InputEvent::Kind::disconnected:
      std::printf("disconnected: %s (%s)\n", event.device.c_str(), event.message.c_str());
      break;
    case InputEvent::Kind::error:  // DeviceWatch reports these on stderr: they never get here
      break;
  }
  std::fflush(stdout);
}

input::InputMapping mapping_for(const MonitorOptions& options) {
  if (options.raw) return {};
  if (!options.mapping_file.empty()) return input::load_mapping(options.mapping_file);
  return input::load_user_mapping();
}

int run_monitor(const MonitorOptions& options) {
  input::InputMapping mapping;
  std::unique_ptr<input::Source> source;
  try {
    mapping = mapping_for(options);
    if (options.print_mapping) {
      std::cout << input::mapping_to_json(mapping).dump(2) << '\n';
      return kExitSuccess;
    }
    source = input::open_source(options.choice);
  } catch (const std::invalid_argument& error) {
    std::cerr << kName << error.what() << '\n';
    return kExitUsage;
  } catch (const std::runtime_error& error) {
    std::cerr << kName << error.what() << '\n';
    return kExitFailure;
  }
  if (!options.raw) source = std::make_unique<input::MappedSource>(std::move(source), mapping);
  if (!input::names_a_source(options.choice)) {
    std::cerr << kName << "no source named, so reading " << source->describe()
              << "; choose with --hid PATH, --serial PORT, --spacenav or --replay FILE\n";
  }

  install_stop_handlers();
  const auto start = input::Clock::now();
  const std::optional<input::Clock::time_point> deadline = stop_deadline(start, options.duration);
  const bool live_view = !options.json && isatty(STDOUT_FILENO);
  MonitorView view(std::cout);
  if (!options.json && !live_view) std::printf("source: %s\n", source->describe().c_str());
  if (!options.json && !live_view) print_header();

  DeviceWatch watch(kName, /*report_errors=*/!live_view);
  std::vector<InputEvent> events;
  bool more = true;
  while (more && !stop_requested() && (!deadline || input::Clock::now() < *deadline)) {
    events.clear();
    more = source->wait(events, kWaitSlice);
    for (const InputEvent& event : events) {
      const bool data = watch.take(event);
      if (live_view) {
        view.show(event);
      } else if (!data) {
        continue;
      } else if (options.json) {
        std::cout << input::recorded_event_line(event, start);
      } else {
        print_line(event, start);
      }
    }
    if (options.json) std::cout.flush();
    if (live_view) {
      view.set_source(source->describe());
      view.draw();
    }
  }
  if (live_view) view.finish();
  if (more && deadline && !watch.device_seen()) {
    const double seconds = std::chrono::duration<double>(input::Clock::now() - start).count();
    std::cerr << kName << watch.nothing_seen(*source, seconds) << '\n';
    return kExitFailure;
  }
  return kExitSuccess;
}

}  // namespace

void add_monitor_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<MonitorOptions>();
  CLI::App* command = app.add_subcommand(
      "monitor",
      "Show what a 6-DOF device sends, live (default: the first HID 6-DOF device, "
      "else spacenavd)");
  input::add_source_options(*command, options->choice);
  command->add_flag("--json", options->json,
                    "Print each event as a JSON line in the schema of `ballmouse decode`, with "
                    "\"t\" (seconds since the start) in front: a recording");
  CLI::Option* raw =
      command->add_flag("--raw", options->raw, "Show the motion without the input mapping");
  command
      ->add_option("--mapping", options->mapping_file,
                   "Input mapping file (default: $XDG_CONFIG_HOME/ballmouse/input.json or "
                   "~/.config/ballmouse/input.json, when there is one)")
      ->check(CLI::ExistingFile)
      ->excludes(raw);
  command->add_flag("--print-mapping", options->print_mapping,
                    "Print the input mapping in effect as JSON (a starting point for the file) "
                    "and exit");
  command
      ->add_option("--duration", options->duration,
                   "Stop after this many seconds; exit 1 when no device connected by then")
      ->check(positive_seconds());
  command->callback([options, &exit_code] { exit_code = run_monitor(*options); });
}

}  // namespace ballmouse
