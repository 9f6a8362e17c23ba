// `ballmouse emulate --model NAME [--script FILE] [--link PATH]`: a virtual serial 6-DOF device
// on a new pseudo-terminal, for spacenavd, inputattach, our host or any serial program.
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "host/emulator/runner.h"
#include "stop_signal.h"

namespace ballmouse {

namespace {

struct EmulateOptions {
  std::string model;
  std::string script;
  std::string link;
  std::string record;
  std::string offline;
  std::optional<double> duration;
};

std::vector<emulator::ScriptStep> load_script(const std::string& path, Family family) {
  if (path.empty()) return {};
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read script " + path);
  return emulator::parse_script(file, family);
}

// The devices whose data format is the compressed one by default: ask for it, as a host
// would that knows the unit (serial-protocols.md 2.4).
bool prefers_compressed(const std::string& model) {
  return model == "magellan-turbo" || model == "spaceball5000";
}

int run_offline(const EmulateOptions& options, emulator::Device& device, emulator::Player& player) {
  const emulator::Micros duration =
      options.duration ? static_cast<emulator::Micros>(*options.duration * emulator::kSecond)
                       : player.end() + 2 * emulator::kSecond;
  const std::string bytes =
      emulator::run_with_virtual_host(device, player, duration, prefers_compressed(options.model));
  if (options.offline == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return 0;
  }
  std::ofstream out(options.offline, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) {
    std::cerr << "ballmouse emulate: cannot write " << options.offline << '\n';
    return 1;
  }
  return 0;
}

int run_emulate(const EmulateOptions& options) {
  auto device = emulator::make_device(options.model);
  if (!device) {
    std::cerr << "ballmouse emulate: unknown model " << options.model << '\n';
    return 2;
  }
  emulator::Player player(*device, load_script(options.script, device->family()));
  if (!options.offline.empty()) return run_offline(options, *device, player);

  std::ofstream record;
  if (!options.record.empty()) {
    record.open(options.record, std::ios::binary | std::ios::trunc);
    if (!record) {
      std::cerr << "ballmouse emulate: cannot write " << options.record << '\n';
      return 1;
    }
  }
  emulator::PtyLink pty;
  if (!options.link.empty()) pty.link_at(options.link);
  std::cout << pty.slave_path() << std::endl;
  std::cerr << "ballmouse emulate: " << options.model << " on " << pty.slave_path()
            << (options.link.empty() ? "" : " (linked at " + options.link + ")")
            << (options.script.empty() ? ", generated motion" : ", script " + options.script)
            << "; stop with Ctrl-C\n";

  install_stop_handlers();
  emulator::PtyRunOptions run_options;
  if (options.duration) {
    run_options.duration = static_cast<emulator::Micros>(*options.duration * emulator::kSecond);
  }
  run_options.device_bytes = record.is_open() ? &record : nullptr;
  run_options.should_stop = stop_requested;
  emulator::run_on_pty(*device, player, pty, run_options);
  return 0;
}

}  // namespace

void add_emulate_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EmulateOptions>();
  CLI::App* command = app.add_subcommand(
      "emulate", "Run a virtual serial 6-DOF device on a new pseudo-terminal and print its path");
  command->add_option("--model", options->model, "Device to emulate")
      ->required()
      ->check(CLI::IsMember(
          {"4000flx", "3003", "2003", "magellan", "magellan-turbo", "spaceball5000", "spaceorb"}));
  command
      ->add_option("--script", options->script,
                   "JSON-lines script of motion and buttons (default: a generated tour)")
      ->check(CLI::ExistingFile);
  command->add_option("--link", options->link, "Make this path a symlink to the pty");
  command->add_option("--duration", options->duration, "Stop after this many seconds")
      ->check(CLI::PositiveNumber);
  command->add_option("--record", options->record, "Also write every byte the device sends here");
  command->add_option("--offline", options->offline,
                      "No pty: run in simulated time against a virtual host that initialises "
                      "the device, and write the device's bytes to this file (- for stdout)");
  command->callback([options, &exit_code] { exit_code = run_emulate(*options); });
}

}  // namespace ballmouse
