// `ballmouse emulate --model NAME [--script FILE] [--link PATH] [--out FILE] [--offline]`: a
// virtual serial 6-DOF device on a new pseudo-terminal, for spacenavd, inputattach, our host or
// any serial program; or, --offline, a whole session in simulated time written as bytes.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.h"
#include "commands.h"
#include "host/common/atomic_file.h"
#include "host/emulator/device.h"
#include "host/emulator/runner.h"
#include "stop_signal.h"

namespace ballmouse {

namespace {

constexpr const char* kName = "ballmouse emulate: ";

struct EmulateOptions {
  std::string model;
  std::string script;
  std::string link;
  std::string out;  // every byte the device sends
  bool offline = false;
  std::string offline_out;  // `--offline FILE`, the older spelling of `--offline --out FILE`
  std::optional<double> duration;
};

// Throws ScriptError naming the file.
std::vector<emulator::ScriptStep> load_script(const std::string& path, Family family) {
  if (path.empty()) return {};
  std::ifstream file(path);
  if (!file) throw emulator::ScriptError(path + ": cannot read: " + std::strerror(errno));
  try {
    return emulator::parse_script(file, family);
  } catch (const emulator::ScriptError& error) {
    throw emulator::ScriptError(path + ":" + error.what());
  }
}

std::optional<emulator::Micros> duration_of(const EmulateOptions& options) {
  if (!options.duration) return std::nullopt;
  return static_cast<emulator::Micros>(*options.duration * emulator::kSecond);
}

int run_offline(const EmulateOptions& options, emulator::Device& device, emulator::Player& player) {
  const std::string bytes = emulator::run_with_virtual_host(
      device, player, duration_of(options), emulator::prefers_compressed(options.model));
  const std::string& path = options.out.empty() ? options.offline_out : options.out;
  if (path.empty() || path == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return std::cout.flush() ? kExitSuccess : kExitFailure;
  }
  const std::string error = write_file_atomically(path, bytes);
  if (!error.empty()) {
    std::cerr << kName << error << '\n';
    return kExitFailure;
  }
  return kExitSuccess;
}

int run_emulate(const EmulateOptions& options) {
  if (!options.out.empty() && !options.offline_out.empty()) {
    std::cerr << kName << "name the file once: --offline --out FILE\n";
    return kExitUsage;
  }
  auto device = emulator::make_device(options.model);
  std::vector<emulator::ScriptStep> script;
  try {
    script = load_script(options.script, device->family());
  } catch (const emulator::ScriptError& error) {
    std::cerr << kName << error.what() << '\n';
    return kExitFailure;
  }
  emulator::Player player(*device, std::move(script));
  if (options.offline) return run_offline(options, *device, player);

  std::ofstream record;
  if (!options.out.empty()) {
    record.open(options.out, std::ios::binary | std::ios::trunc);
    if (!record) {
      std::cerr << kName << "cannot write " << options.out << ": " << std::strerror(errno) << '\n';
      return kExitFailure;
    }
  }
  emulator::PtyLink pty;
  if (!options.link.empty()) pty.link_at(options.link);
  std::cout << pty.slave_path() << std::endl;
  std::cerr << kName << options.model << " on " << pty.slave_path()
            << (options.link.empty() ? "" : " (linked at " + options.link + ")")
            << (options.script.empty() ? ", generated motion" : ", script " + options.script)
            << "; stop with Ctrl-C\n";

  install_stop_handlers();
  emulator::PtyRunOptions run_options;
  if (options.duration) {
    run_options.duration = duration_of(options);
  }
  run_options.device_bytes = record.is_open() ? &record : nullptr;
  run_options.should_stop = stop_requested;
  emulator::run_on_pty(*device, player, pty, run_options);
  return kExitSuccess;
}

}  // namespace

void add_emulate_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EmulateOptions>();
  CLI::App* command = app.add_subcommand(
      "emulate", "Run a virtual serial 6-DOF device on a new pseudo-terminal and print its path");
  command->add_option("--model", options->model, "Device to emulate (any case)")
      ->required()
      ->transform(one_of(emulator::device_short_names()));
  command
      ->add_option("--script", options->script,
                   "JSON-lines script of motion and buttons (default: a generated tour)")
      ->check(CLI::ExistingFile);
  command->add_option("--link", options->link, "Make this path a symlink to the pty");
  command
      ->add_option("--duration", options->duration,
                   "Stop after this many seconds (default: run until stopped; --offline: one "
                   "whole session)")
      ->check(positive_seconds());
  command->add_option(
      "--out,--record", options->out,
      "Write every byte the device sends to this file (with --offline: - for standard output, "
      "the default)");
  CLI::Option* offline =
      command
          ->add_option("--offline", options->offline_out,
                       "No pty: run a whole session in simulated time against a virtual host "
                       "that probes, identifies and initialises the device, and write the "
                       "device's bytes to --out (--offline FILE: to FILE)")
          ->expected(0, 1)
          ->type_name("[FILE]");
  command->callback([options, offline, &exit_code] {
    options->offline = offline->count() > 0;
    exit_code = run_emulate(*options);
  });
}

}  // namespace ballmouse
