// `ballmouse serve --serial PORT [--personality NAME] [--config FILE] [--uhid PATH]`: the serial
// ball on PORT as the bridge's HID device, created through Linux uhid (host/serve/server.h).
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.h"
#include "commands.h"
#include "host/serve/server.h"
#include "host/serve/settings_file.h"
#include "stop_signal.h"

namespace ballmouse {

namespace {

struct ServeCommandOptions {
  serve::ServeOptions serve;
  std::string personality;
  std::string config;
};

int run_serve(ServeCommandOptions& options) {
  if (options.personality == "spacemouse-pro")
    options.serve.personality = Personality::spacemouse_pro;
  if (options.personality == "generic") options.serve.personality = Personality::generic;
  options.serve.settings_path = options.config.empty()
                                    ? serve::default_settings_path(options.serve.port)
                                    : std::filesystem::path(options.config);
  if (options.serve.settings_path.empty()) {
    std::cerr << "ballmouse serve: neither XDG_CONFIG_HOME nor HOME is set: give the settings "
                 "file with --config FILE\n";
    return kExitFailure;
  }
  install_stop_handlers();
  return serve::serve(options.serve, [] { return stop_requested(); });
}

}  // namespace

void add_serve_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ServeCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "serve",
      "Make a serial 6-DOF device a HID device, as the ballmouse bridge presents it, through "
      "/dev/uhid");
  command->add_option("--serial", options->serve.port, "The device's serial port")->required();
  command
      ->add_option("--personality", options->personality,
                   "The HID identity (default: the settings file's, at first spacemouse-pro); "
                   "saved in the settings file")
      ->transform(one_of({"spacemouse-pro", "generic"}));
  command->add_option("--config", options->config,
                      "Settings file (default: $XDG_CONFIG_HOME/ballmouse/serve-PORT.conf or "
                      "~/.config/ballmouse/serve-PORT.conf, PORT the port's file name)");
  command->add_option("--uhid", options->serve.uhid_path, "The uhid device node")
      ->capture_default_str();
  command->callback([options, &exit_code] { exit_code = run_serve(*options); });
}

}  // namespace ballmouse
